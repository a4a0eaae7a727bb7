#pragma once
// An interactive box in the 3-D view for editing a GRC (vtkBoxWidget2 with a vtkBoxRepresentation):
// drag the box to move it, its face handles to resize it along one axis, with the middle/right
// button to rotate or scale it. VTK only, no Qt: the window's glue converts between the world
// frame used here and the palm frame the GRC lives in.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <functional>
#include <memory>

class vtkRenderer;
class vtkRenderWindowInteractor;

namespace graspbox::ui
{

class GrcBoxWidget
{
public:
  /// Called with the box's world pose (centre, axes) and edge lengths (m) while the user drags it.
  using Callback = std::function<void(const Eigen::Isometry3d& pose, const Eigen::Vector3d& edges)>;

  /// A widget not attached to any window yet, disabled.
  GrcBoxWidget();
  /// Disables the widget (removing it from its window).
  ~GrcBoxWidget();
  GrcBoxWidget(const GrcBoxWidget&) = delete;
  GrcBoxWidget& operator=(const GrcBoxWidget&) = delete;

  /// Connects the widget to the interactor and renderer of a window (before enabling it).
  void attach(vtkRenderWindowInteractor* interactor, vtkRenderer* renderer);
  /// Shows (and makes interactive) or hides the widget; no-op before attach().
  void setEnabled(bool enabled);
  bool enabled() const;
  /// Places the box at world `pose` with `edges` (m, each > 0), without calling the callback.
  void setBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& edges);
  /// The box as it is now: world pose of its centre frame (rotation orthonormalised) and edges.
  Eigen::Isometry3d pose() const;
  Eigen::Vector3d edges() const;
  /// The function told about the user's changes.
  void setCallback(Callback callback);
  /// True while the user drags the widget.
  bool interacting() const;
  /// Told when a drag starts (true) and ends (false).
  void setDragCallback(std::function<void(bool dragging)> callback);
  /// Moves the box as a user's drag would: places it and reports it through the widget's own
  /// interaction events (start, interaction, end), so the same path as a mouse drag runs.
  void interact(const Eigen::Isometry3d& pose, const Eigen::Vector3d& edges);

private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

} // namespace graspbox::ui
