#pragma once
// The trace of one grasp search: every step of Algorithm 1 as an event, for the GUI's search
// stepper and for `graspbox-cli plan --trace FILE.json`. Tracing is opt-in (a null trace pointer
// costs one branch per step).
#include "closure/Contact.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace graspbox
{

enum class SearchStage
{
  Style,      ///< style selection (eq. 1)
  PalmPose,   ///< a nominal palm candidate (face, rotation) and its arm IK
  PalmSample, ///< a sampled Δp_p and its arm IK
  Finger,     ///< a sampled Δp_i, the finger IK and the closing of the finger
  Collision,  ///< the whole robot against itself, the environment and the object
  Ellipsoid,  ///< the quick test n - f >= δ_f (eq. 3)
  FinalTest,  ///< force closure / holding on the wrench hull W̃ (eq. 4-5)
  Found       ///< a grasp passed every test
};
const char* stageName(SearchStage stage);

struct SearchEvent
{
  SearchStage stage = SearchStage::Style;
  bool ok = false;
  std::string reason;                              ///< why it failed (or a short note when ok)
  int style = 0;                                   ///< the style searched (Kapandji id)
  int sample = -1;                                 ///< palm sample index (-1 before sampling)
  int candidate = -1;                              ///< nominal palm candidate index
  int finger = -1;                                 ///< style finger index, for Finger events
  Eigen::Vector3d delta = Eigen::Vector3d::Zero(); ///< Δp_p (PalmSample) or Δp_i (Finger), m
  Eigen::VectorXd q;             ///< robot posture after this step (empty when not meaningful)
  std::vector<Contact> contacts; ///< contacts found so far in this sample
  double value = 0.0;            ///< n - f for Ellipsoid, epsilon for FinalTest/Found
  double timeMs = 0.0;           ///< since the search started
};

using SearchTrace = std::vector<SearchEvent>;

} // namespace graspbox
