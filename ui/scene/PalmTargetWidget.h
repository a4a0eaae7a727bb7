#pragma once
// The interactive palm target of the posture editor: a small box at the palm frame
// (vtkBoxWidget2 with scaling and face moves off) that the user drags to move (the centre handle,
// or anywhere with the middle button) and turns (drag a face). VTK only, no Qt: the window's glue
// solves the arm's IK for the dragged pose. Drawn in orange, in red while the IK cannot reach the
// target.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <functional>
#include <memory>
#include <vector>

class vtkRenderer;
class vtkRenderWindowInteractor;

namespace graspbox::ui
{

class PalmTargetWidget
{
public:
  /// Called with the target's world pose: when a drag starts, while it moves, when it ends.
  using Callback = std::function<void(const Eigen::Isometry3d& pose)>;

  /// A widget not attached to any window yet, disabled; `size` is the box's edge (m).
  explicit PalmTargetWidget(double size = 0.07);
  /// Disables the widget (removing it from its window).
  ~PalmTargetWidget();
  PalmTargetWidget(const PalmTargetWidget&) = delete;
  PalmTargetWidget& operator=(const PalmTargetWidget&) = delete;

  /// Connects the widget to the interactor and renderer of a window (before enabling it).
  void attach(vtkRenderWindowInteractor* interactor, vtkRenderer* renderer);
  /// Shows (and makes interactive) or hides the widget; no-op for the window before attach().
  void setEnabled(bool enabled);
  bool enabled() const;
  /// Places the target at world `pose` without calling the callbacks.
  void setPose(const Eigen::Isometry3d& pose);
  /// The target's world pose now (rotation orthonormalised).
  Eigen::Isometry3d pose() const;
  /// Red (the IK failed for this target) or the normal colour.
  void setUnreachable(bool unreachable);
  bool unreachable() const;
  /// The functions told about a drag's start, its moves and its end.
  void setCallbacks(Callback started, Callback moved, Callback ended);
  /// True while the user drags the widget.
  bool interacting() const;
  /// Moves the target as a user's drag would: a start, a move to each pose in turn, an end, through
  /// the widget's own interaction events (the path a mouse drag takes).
  void interact(const std::vector<Eigen::Isometry3d>& poses);

private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

} // namespace graspbox::ui
