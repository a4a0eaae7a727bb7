#include "scene/GrcBoxWidget.h"

#include "scene/InteractiveBox.h"
#include "scene/Palette.h"

#include <vtkBoxRepresentation.h>
#include <vtkProperty.h>

namespace graspbox::ui
{

namespace
{
/// The representation is placed once as a cube of this edge at the origin; every box is a
/// transform of it.
constexpr double kUnit = 0.1;
} // namespace

struct GrcBoxWidget::Impl
{
  InteractiveBox box{ kUnit };
  Callback callback;
  std::function<void(bool)> dragCallback;

  Impl()
  {
    vtkBoxRepresentation& rep = box.representation();
    rep.GetOutlineProperty()->SetColor(palette::kGrc.vec().data());
    rep.GetOutlineProperty()->SetLineWidth(1.5);
    rep.GetSelectedOutlineProperty()->SetColor(palette::kGrcSelectedOutline.vec().data());
    rep.GetHandleProperty()->SetColor(palette::kGrc.vec().data());
    rep.GetSelectedHandleProperty()->SetColor(palette::kGrcSelectedHandle.vec().data());
    rep.GetFaceProperty()->SetOpacity(0.0);
    rep.SetHandleSize(12.0);
    box.setListener(
      [this](InteractiveBox::Phase phase)
      {
        if (phase == InteractiveBox::Phase::Move && callback)
          callback(box.pose(), box.edges());
        else if (phase != InteractiveBox::Phase::Move && dragCallback)
          dragCallback(phase == InteractiveBox::Phase::Start);
      });
  }
};

GrcBoxWidget::GrcBoxWidget()
  : d_(std::make_unique<Impl>())
{
}

GrcBoxWidget::~GrcBoxWidget() = default;

void GrcBoxWidget::setDragCallback(std::function<void(bool dragging)> callback)
{
  d_->dragCallback = std::move(callback);
}

void GrcBoxWidget::attach(vtkRenderWindowInteractor* interactor, vtkRenderer* renderer)
{
  d_->box.attach(interactor, renderer);
}

void GrcBoxWidget::setEnabled(bool enabled)
{
  d_->box.setEnabled(enabled);
}

bool GrcBoxWidget::enabled() const
{
  return d_->box.enabled();
}

void GrcBoxWidget::setBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& edges)
{
  d_->box.place(pose, edges / kUnit);
}

Eigen::Isometry3d GrcBoxWidget::pose() const
{
  return d_->box.pose();
}

Eigen::Vector3d GrcBoxWidget::edges() const
{
  return d_->box.edges();
}

void GrcBoxWidget::setCallback(Callback callback)
{
  d_->callback = std::move(callback);
}

bool GrcBoxWidget::interacting() const
{
  return d_->box.interacting();
}

void GrcBoxWidget::interact(const Eigen::Isometry3d& pose, const Eigen::Vector3d& edges)
{
  d_->box.raise(InteractiveBox::Phase::Start);
  setBox(pose, edges);
  d_->box.raise(InteractiveBox::Phase::Move);
  d_->box.raise(InteractiveBox::Phase::End);
}

} // namespace graspbox::ui
