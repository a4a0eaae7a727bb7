#include "scene/ObjectMoveWidget.h"

#include "scene/InteractiveBox.h"

namespace graspbox::ui
{

namespace
{
constexpr double kMargin = 0.001; // m on every side of the object's bounds
} // namespace

struct ObjectMoveWidget::Impl
{
  InteractiveBox box{ 1.0 }; // a unit cube, scaled to the bounds when placed
  Callback started, moved, ended;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d edges = Eigen::Vector3d::Constant(2 * kMargin);

  Impl()
  {
    box.makeRigid();
    box.setColour(Eigen::Vector3d(0.95, 0.75, 0.2));
    box.setListener(
      [this](InteractiveBox::Phase phase)
      {
        const Callback& call = phase == InteractiveBox::Phase::Start ? started
          : phase == InteractiveBox::Phase::End                      ? ended
                                                                     : moved;
        if (call)
          call(objectPose());
      });
  }

  /// The box's centre frame for object pose T, and back.
  Eigen::Isometry3d boxPose(const Eigen::Isometry3d& T) const
  {
    return T * Eigen::Translation3d(center);
  }
  Eigen::Isometry3d objectPose() const
  {
    return box.pose() * Eigen::Translation3d(-center);
  }
};

ObjectMoveWidget::ObjectMoveWidget()
  : d_(std::make_unique<Impl>())
{
}

ObjectMoveWidget::~ObjectMoveWidget() = default;

void ObjectMoveWidget::attach(vtkRenderWindowInteractor* interactor, vtkRenderer* renderer)
{
  d_->box.attach(interactor, renderer);
}

void ObjectMoveWidget::setEnabled(bool enabled)
{
  d_->box.setEnabled(enabled);
}

bool ObjectMoveWidget::enabled() const
{
  return d_->box.enabled();
}

void ObjectMoveWidget::setMesh(const Mesh& mesh)
{
  Eigen::AlignedBox3d bounds;
  for (const Eigen::Vector3d& v : mesh.vertices)
    bounds.extend(v);
  if (bounds.isEmpty())
    bounds.extend(Eigen::Vector3d::Zero());
  d_->center = bounds.center();
  d_->edges = bounds.sizes() + Eigen::Vector3d::Constant(2 * kMargin);
}

void ObjectMoveWidget::setObjectPose(const Eigen::Isometry3d& objectPose)
{
  d_->box.place(d_->boxPose(objectPose), d_->edges);
}

Eigen::Isometry3d ObjectMoveWidget::objectPose() const
{
  return d_->objectPose();
}

const Eigen::Vector3d& ObjectMoveWidget::boxCenter() const
{
  return d_->center;
}

const Eigen::Vector3d& ObjectMoveWidget::boxEdges() const
{
  return d_->edges;
}

void ObjectMoveWidget::setCallbacks(Callback started, Callback moved, Callback ended)
{
  d_->started = std::move(started);
  d_->moved = std::move(moved);
  d_->ended = std::move(ended);
}

bool ObjectMoveWidget::interacting() const
{
  return d_->box.interacting();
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
  d_->box.raise(InteractiveBox::Phase::Start);
}

void ObjectMoveWidget::interactTo(const Eigen::Isometry3d& objectPose)
{
  d_->box.place(d_->boxPose(objectPose), d_->edges);
  d_->box.raise(InteractiveBox::Phase::Move);
}

void ObjectMoveWidget::endInteraction()
{
  d_->box.raise(InteractiveBox::Phase::End);
}

} // namespace graspbox::ui
