#include "scene/ObjectMoveWidget.h"

#include "scene/InteractiveBox.h"
#include "scene/Palette.h"

namespace graspbox::ui
{

namespace
{
constexpr double kMargin = 0.001; // m on every side of the object's bounds
} // namespace

// A unit cube, scaled to the bounds when placed.
ObjectMoveWidget::ObjectMoveWidget()
  : RigidBoxWidget(1.0, palette::kObjectMover.vec())
  , edges_(Eigen::Vector3d::Constant(2 * kMargin))
{
}

void ObjectMoveWidget::setMesh(const Mesh& mesh)
{
  Eigen::AlignedBox3d bounds;
  for (const Eigen::Vector3d& v : mesh.vertices)
    bounds.extend(v);
  if (bounds.isEmpty())
    bounds.extend(Eigen::Vector3d::Zero());
  center_ = bounds.center();
  edges_ = bounds.sizes() + Eigen::Vector3d::Constant(2 * kMargin);
}

void ObjectMoveWidget::setObjectPose(const Eigen::Isometry3d& objectPose)
{
  box().place(objectPose * Eigen::Translation3d(center_), edges_);
}

Eigen::Isometry3d ObjectMoveWidget::objectPose() const
{
  return box().pose() * Eigen::Translation3d(-center_);
}

void ObjectMoveWidget::interact(const std::vector<Eigen::Isometry3d>& objectPoses)
{
  beginInteraction();
  for (const Eigen::Isometry3d& p : objectPoses)
    interactTo(p);
  endInteraction();
}

void ObjectMoveWidget::beginInteraction()
{
  box().raise(InteractiveBox::Phase::Start);
}

void ObjectMoveWidget::interactTo(const Eigen::Isometry3d& objectPose)
{
  setObjectPose(objectPose);
  box().raise(InteractiveBox::Phase::Move);
}

void ObjectMoveWidget::endInteraction()
{
  box().raise(InteractiveBox::Phase::End);
}

} // namespace graspbox::ui
