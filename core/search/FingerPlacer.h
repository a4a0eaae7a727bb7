#pragma once
// The inner loop of Algorithm 1: per style finger, a fingertip offset Δp_i drawn in the palm
// frame, the finger IK to it, and the finger closed until a contact link touches the object
// (hand/FingerCloser.h), with the finger's other links clear of the object; up to
// SearchRequest::fingerTries draws per finger.
#include "search/GraspSearch.h"
#include "search/SearchTracer.h"

#include <string>
#include <vector>

namespace graspbox
{

struct FingerPlacement
{
  bool ok = false;
  Eigen::VectorXd q;                         ///< the posture with the fingers placed so far
  std::vector<Contact> contacts;             ///< one per placed finger, style order
  std::vector<Eigen::Vector3d> deltaFingers; ///< the Δp_i that placed them, palm frame
};

class FingerPlacer
{
public:
  /// `openPosture`: the style's open posture as a whole robot posture (the closing's fallback).
  FingerPlacer(const RobotModel& robot, const HandDescription& hand, const GraspStyle& style,
    CollisionWorld& world, const SearchRequest& request, Eigen::VectorXd openPosture);

  /// Places every finger of the style from posture `q` (arm at the palm sample). Stops at the
  /// first finger that no draw places. Events go to `tracer` at `site` (its finger filled in).
  FingerPlacement place(
    const Eigen::VectorXd& q, Random& rng, SearchTracer& tracer, EventSite site);

private:
  struct Finger
  {
    std::vector<int> variables;  ///< independent joints of the finger
    std::vector<int> otherLinks; ///< its links that must not touch the object
  };
  bool placeOne(int fi, const Eigen::Matrix3d& palmAxes, FingerPlacement& out, Random& rng,
    SearchTracer& tracer, EventSite site);
  /// The first of the finger's other links that hits the object, "" when none.
  std::string linkHittingObject(const Finger& finger) const;

  const RobotModel& robot_;
  const GraspStyle& style_;
  CollisionWorld& world_;
  const SearchRequest& request_;
  Eigen::VectorXd openPosture_;
  int palmLink_;
  std::vector<Finger> fingers_; ///< per style finger
};

} // namespace graspbox
