#include "hand/HandBounds.h"

#include "model/Kinematics.h"
#include "util/Error.h"

namespace graspbox
{

Eigen::AlignedBox3d handBounds(const RobotModel& robot, const HandDescription& hand,
  const Eigen::VectorXd& q, const GraspStyle* style)
{
  if (hand.palmLinkIndex < 0 || hand.palmLinkIndex >= static_cast<int>(robot.links().size()))
    throw InvalidArgument("handBounds: the hand description is not resolved against the robot");
  const std::vector<Eigen::Isometry3d> poses = forwardKinematics(robot, q);
  Eigen::AlignedBox3d box;
  auto add = [&box](const Mesh& m, const Eigen::Isometry3d& T)
  {
    if (!m.empty())
      box.extend(m.transformed(T).bounds());
  };
  for (int l : hand.handLinks(robot))
  {
    const Link& link = robot.link(l);
    for (const Geometry& g : link.visuals.empty() ? link.collisions : link.visuals)
      add(g.toMesh(), poses[l] * g.origin);
  }
  if (style)
    add(makeBox(style->grc.edges), poses[hand.palmLinkIndex] * style->grc.pose());
  return box;
}

} // namespace graspbox
