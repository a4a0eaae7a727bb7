#pragma once
// The frame of a vtkBoxRepresentation's hexahedron, read and written in Eigen terms: shared by the
// 3-D view's box widgets (the GRC editor's box, the palm target). VTK only, no Qt.
#include <Eigen/Core>
#include <Eigen/Geometry>

class vtkBoxRepresentation;

namespace graspbox::ui
{

struct BoxFrame
{
  /// World pose of the box's centre, its axes along the box's edges (orthonormalised: the widget
  /// keeps the box rectangular up to rounding).
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d edges = Eigen::Vector3d::Zero(); ///< edge lengths along those axes (m)
};

/// The box `rep` shows now.
BoxFrame boxFrame(vtkBoxRepresentation& rep);

/// Moves the box `rep` was placed as (centred at the origin, axis aligned) to `pose`, its edges
/// scaled by `scale` along its own axes, through the representation's transform.
void setBoxFrame(vtkBoxRepresentation& rep, const Eigen::Isometry3d& pose,
  const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

} // namespace graspbox::ui
