#include "hand/HandBounds.h"

#include "model/Kinematics.h"
#include "util/Error.h"

namespace graspbox
{

namespace
{

void addGeometry(Eigen::AlignedBox3d& box, const Geometry& g, const Eigen::Isometry3d& link)
{
  const Eigen::Isometry3d T = link * g.origin;
  if (g.kind == Geometry::Kind::Mesh)
  {
    if (g.mesh)
      for (const Eigen::Vector3d& v : g.mesh->vertices)
        box.extend(T * v);
    return;
  }
  for (const Eigen::Vector3d& v : g.toMesh().vertices)
    box.extend(T * v);
}

} // namespace

Eigen::AlignedBox3d handBounds(const RobotModel& robot, const HandDescription& hand,
  const Eigen::VectorXd& q, const GraspStyle* style)
{
  if (hand.palmLinkIndex < 0 || hand.palmLinkIndex >= static_cast<int>(robot.links().size()))
    throw InvalidArgument("handBounds: the hand description is not resolved against the robot");
  const std::vector<Eigen::Isometry3d> poses = forwardKinematics(robot, q);
  Eigen::AlignedBox3d box;
  for (int l : hand.handLinks(robot))
  {
    const Link& link = robot.link(l);
    for (const Geometry& g : link.visuals.empty() ? link.collisions : link.visuals)
      addGeometry(box, g, poses[l]);
  }
  if (style)
  {
    const Eigen::Isometry3d grc = poses[hand.palmLinkIndex] * style->grc.pose();
    for (int corner = 0; corner < 8; ++corner)
    {
      const Eigen::Vector3d sign(corner & 1 ? 1.0 : -1.0, corner & 2 ? 1.0 : -1.0,
        corner & 4 ? 1.0 : -1.0);
      box.extend(grc * (0.5 * sign.cwiseProduct(style->grc.edges)));
    }
  }
  return box;
}

} // namespace graspbox
