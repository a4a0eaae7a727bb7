#pragma once
// The interactive palm target of the posture editor: a small box at the palm frame
// (RigidBoxWidget: vtkBoxWidget2 with scaling and face moves off) that the user drags to move (the
// centre handle, or anywhere with the middle button) and turns (drag a face). VTK only, no Qt: the
// window's glue solves the arm's IK for the dragged pose. Drawn in cyan, in red while the IK cannot
// reach the target.
#include "scene/RigidBoxWidget.h"

#include <vector>

namespace graspbox::ui
{

class PalmTargetWidget : public RigidBoxWidget
{
public:
  /// A widget not attached to any window yet, disabled; `size` is the box's edge (m).
  explicit PalmTargetWidget(double size = 0.07);

  /// Places the target at world `pose` without calling the callbacks.
  void setPose(const Eigen::Isometry3d& pose);
  /// The target's world pose now (rotation orthonormalised).
  Eigen::Isometry3d pose() const;
  /// Red (the IK failed for this target) or the normal colour.
  void setUnreachable(bool unreachable);
  bool unreachable() const
  {
    return unreachable_;
  }
  /// Moves the target as a user's drag would: a start, a move to each pose in turn, an end, through
  /// the widget's own interaction events (the path a mouse drag takes).
  void interact(const std::vector<Eigen::Isometry3d>& poses);

private:
  bool unreachable_ = false;
};

} // namespace graspbox::ui
