#pragma once
// The object's transform widget in the 3-D view: a box around the object's bounds
// (RigidBoxWidget: vtkBoxWidget2 with scaling and face moves off) that the user drags to move the
// object (the centre handle, or anywhere with the middle button) and turns (drag a face). VTK
// only, no Qt: the callbacks are given the object frame's world pose the box stands for; the
// window's glue records one edit per drag.
#include "geometry/Mesh.h"
#include "scene/RigidBoxWidget.h"

#include <vector>

namespace graspbox::ui
{

class ObjectMoveWidget : public RigidBoxWidget
{
public:
  /// A widget not attached to any window yet, disabled, around an empty box.
  ObjectMoveWidget();

  /// The object's mesh (object frame): the box is its bounds, 1 mm larger on every side so it
  /// stays visible around the surface.
  void setMesh(const Mesh& mesh);
  /// Places the box around the object at world pose `objectPose` without calling the callbacks.
  void setObjectPose(const Eigen::Isometry3d& objectPose);
  /// The object pose the widget stands for now (rotation orthonormalised).
  Eigen::Isometry3d objectPose() const;
  /// The box's centre in the object frame, and its edges (m).
  const Eigen::Vector3d& boxCenter() const
  {
    return center_;
  }
  const Eigen::Vector3d& boxEdges() const
  {
    return edges_;
  }
  /// Moves the object as a user's drag would: a start, a move to each object pose in turn, an end,
  /// through the widget's own interaction events (the path a mouse drag takes).
  void interact(const std::vector<Eigen::Isometry3d>& objectPoses);
  /// The same one step at a time (a frame can be drawn between the moves): the start, one move, the
  /// end.
  void beginInteraction();
  void interactTo(const Eigen::Isometry3d& objectPose);
  void endInteraction();

protected:
  Eigen::Isometry3d reportedPose() const override
  {
    return objectPose();
  }

private:
  Eigen::Vector3d center_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d edges_;
};

} // namespace graspbox::ui
