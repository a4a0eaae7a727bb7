#pragma once
// The outer draw of Algorithm 1: a palm offset Δp_p within the room the OCP has inside the GRC,
// the arm IK of the palm pose it gives, and for enveloping styles the palm brought onto the object
// along the approach d_r (the palm contact of Sec. III-A).
#include "search/GraspSearch.h"

#include <optional>
#include <string>
#include <vector>

namespace graspbox
{

struct PalmSample
{
  bool ok = false;
  std::string reason;                                  ///< why not, when !ok
  Eigen::Vector3d deltaPalm = Eigen::Vector3d::Zero(); ///< Δp_p, GRC frame, m
  Eigen::Isometry3d palmPose = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q;                  ///< the arm at palmPose, hand as at the candidate
  std::optional<Contact> palmContact; ///< enveloping styles with SearchRequest::palmContact
};

class PalmSampler
{
public:
  PalmSampler(const RobotModel& robot, const HandDescription& hand, const GraspStyle& style,
    CollisionWorld& world, const SearchRequest& request);

  /// Half ranges of Δp_p per GRC axis at `candidate`: the room the OCP (world frame axes `ocpAxes`,
  /// edges e_o) has inside the GRC, but no more than a quarter of the OCP's own extent (so the palm
  /// stays over the middle of its region and does not slide onto the neighbouring ones), and at
  /// least SearchRequest::minPalmRange.
  Eigen::Vector3d offsetRange(const PalmCandidate& candidate, const Eigen::Matrix3d& ocpAxes,
    const Eigen::Vector3d& ocpEdges) const;

  /// Draws Δp_p in [-half, half] and solves the arm IK from the candidate's posture. `timing.ikMs`
  /// gets the time of the IK and of the palm's approach.
  PalmSample sample(
    const PalmCandidate& candidate, const Eigen::Vector3d& half, Random& rng, StageTimes& timing);

  bool usesPalmContact() const
  {
    return usePalm_;
  }

private:
  /// Moves the palm along d_r until it is within the contact tolerance of the object.
  bool bringPalmOnto(PalmSample& s, const Eigen::Matrix3d& grcAxes, Random& rng);

  const RobotModel& robot_;
  const HandDescription& hand_;
  const GraspStyle& style_;
  CollisionWorld& world_;
  const SearchRequest& request_;
  std::vector<int> armVariables_;
  Eigen::Isometry3d grcToPalm_;
  bool usePalm_;
};

} // namespace graspbox
