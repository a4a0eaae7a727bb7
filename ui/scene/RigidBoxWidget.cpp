#include "scene/RigidBoxWidget.h"

#include "scene/InteractiveBox.h"

namespace graspbox::ui
{

RigidBoxWidget::RigidBoxWidget(double placedEdge, const Eigen::Vector3d& rgb)
  : box_(std::make_unique<InteractiveBox>(placedEdge))
{
  box_->makeRigid();
  box_->setColour(rgb);
  box_->setListener(
    [this](InteractiveBox::Phase phase)
    {
      const Callback& call = phase == InteractiveBox::Phase::Start ? started_
        : phase == InteractiveBox::Phase::End                      ? ended_
                                                                   : moved_;
      if (call)
        call(reportedPose());
    });
}

RigidBoxWidget::~RigidBoxWidget() = default;

void RigidBoxWidget::attach(vtkRenderWindowInteractor* interactor, vtkRenderer* renderer)
{
  box_->attach(interactor, renderer);
}

void RigidBoxWidget::setEnabled(bool enabled)
{
  box_->setEnabled(enabled);
}

bool RigidBoxWidget::enabled() const
{
  return box_->enabled();
}

void RigidBoxWidget::setCallbacks(Callback started, Callback moved, Callback ended)
{
  started_ = std::move(started);
  moved_ = std::move(moved);
  ended_ = std::move(ended);
}

bool RigidBoxWidget::interacting() const
{
  return box_->interacting();
}

InteractiveBox& RigidBoxWidget::box()
{
  return *box_;
}

const InteractiveBox& RigidBoxWidget::box() const
{
  return *box_;
}

Eigen::Isometry3d RigidBoxWidget::reportedPose() const
{
  return box_->pose();
}

} // namespace graspbox::ui
