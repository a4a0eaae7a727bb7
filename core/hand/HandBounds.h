#pragma once
// The world-frame box around a hand, for framing a view of it (the window's "hand" camera).
#include "hand/HandDescription.h"
#include "model/RobotModel.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace graspbox
{

/// The axis-aligned world box around the hand at posture q (RobotModel::dof() entries): every
/// visual geometry (the collision geometry where a link has no visual) of the palm and of each
/// link a finger joint moves (HandDescription::handLinks), primitives by their tessellations'
/// vertices; and with `style` the 8 corners of its GRC placed on the palm at q. Empty when
/// neither has any geometry. Throws InvalidArgument on a bad q or an unresolved hand.
Eigen::AlignedBox3d handBounds(const RobotModel& robot, const HandDescription& hand,
  const Eigen::VectorXd& q, const GraspStyle* style = nullptr);

} // namespace graspbox
