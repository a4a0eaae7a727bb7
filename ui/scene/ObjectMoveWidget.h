#pragma once
// The object's transform widget in the 3-D view: a box around the object's bounds
// (vtkBoxWidget2 with scaling and face moves off) that the user drags to move the object (the
// centre handle, or anywhere with the middle button) and turns (drag a face). VTK only, no Qt: the
// window's glue turns the widget's pose into the object's and records one edit per drag.
#include "geometry/Mesh.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <functional>
#include <memory>
#include <vector>

class vtkRenderer;
class vtkRenderWindowInteractor;

namespace graspbox::ui
{

class ObjectMoveWidget
{
public:
  /// Called with the object frame's world pose the widget stands for: when a drag starts, while
  /// it moves, when it ends.
  using Callback = std::function<void(const Eigen::Isometry3d& objectPose)>;

  /// A widget not attached to any window yet, disabled, around an empty box.
  ObjectMoveWidget();
  /// Disables the widget (removing it from its window).
  ~ObjectMoveWidget();
  ObjectMoveWidget(const ObjectMoveWidget&) = delete;
  ObjectMoveWidget& operator=(const ObjectMoveWidget&) = delete;

  /// Connects the widget to the interactor and renderer of a window (before enabling it).
  void attach(vtkRenderWindowInteractor* interactor, vtkRenderer* renderer);
  /// Shows (and makes interactive) or hides the widget.
  void setEnabled(bool enabled);
  bool enabled() const;
  /// The object's mesh (object frame): the box is its bounds, 1 mm larger on every side so it
  /// stays visible around the surface.
  void setMesh(const Mesh& mesh);
  /// Places the box around the object at world pose `objectPose` without calling the callbacks.
  void setObjectPose(const Eigen::Isometry3d& objectPose);
  /// The object pose the widget stands for now (rotation orthonormalised).
  Eigen::Isometry3d objectPose() const;
  /// The box's centre frame in the object frame, and its edges (m).
  const Eigen::Vector3d& boxCenter() const;
  const Eigen::Vector3d& boxEdges() const;
  void setCallbacks(Callback started, Callback moved, Callback ended);
  /// True while the user drags the widget.
  bool interacting() const;
  /// Moves the object as a user's drag would: a start, a move to each object pose in turn, an end,
  /// through the widget's own interaction events (the path a mouse drag takes).
  void interact(const std::vector<Eigen::Isometry3d>& objectPoses);
  /// The same one step at a time (a frame can be drawn between the moves): the start, one move, the
  /// end.
  void beginInteraction();
  void interactTo(const Eigen::Isometry3d& objectPose);
  void endInteraction();

private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

} // namespace graspbox::ui
