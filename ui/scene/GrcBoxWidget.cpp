#include "scene/GrcBoxWidget.h"

#include "scene/BoxFrame.h"

#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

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
  vtkSmartPointer<vtkBoxWidget2> widget = vtkSmartPointer<vtkBoxWidget2>::New();
  vtkSmartPointer<vtkBoxRepresentation> rep = vtkSmartPointer<vtkBoxRepresentation>::New();
  vtkSmartPointer<vtkCallbackCommand> observer = vtkSmartPointer<vtkCallbackCommand>::New();
  Callback callback;
  bool attached = false;
  bool enabled = false;
  bool interacting = false;

  Impl()
  {
    rep->SetPlaceFactor(1.0);
    const double b[6] = { -kUnit / 2, kUnit / 2, -kUnit / 2, kUnit / 2, -kUnit / 2, kUnit / 2 };
    rep->PlaceWidget(const_cast<double*>(b));
    rep->GetOutlineProperty()->SetColor(0.95, 0.55, 0.05);
    rep->GetOutlineProperty()->SetLineWidth(1.5);
    rep->GetSelectedOutlineProperty()->SetColor(1.0, 0.8, 0.2);
    rep->GetHandleProperty()->SetColor(0.95, 0.55, 0.05);
    rep->GetSelectedHandleProperty()->SetColor(1.0, 0.2, 0.1);
    rep->GetFaceProperty()->SetOpacity(0.0);
    rep->SetHandleSize(12.0);
    widget->SetRepresentation(rep);
    observer->SetClientData(this);
    observer->SetCallback(
      [](vtkObject*, unsigned long event, void* client, void*)
      {
        auto* self = static_cast<Impl*>(client);
        if (event == vtkCommand::StartInteractionEvent)
          self->interacting = true;
        else if (event == vtkCommand::EndInteractionEvent)
          self->interacting = false;
        if (event == vtkCommand::InteractionEvent && self->callback)
          self->callback(self->pose(), self->edges());
      });
    widget->AddObserver(vtkCommand::StartInteractionEvent, observer);
    widget->AddObserver(vtkCommand::InteractionEvent, observer);
    widget->AddObserver(vtkCommand::EndInteractionEvent, observer);
  }

  Eigen::Isometry3d pose() const
  {
    return boxFrame(*rep).pose;
  }

  Eigen::Vector3d edges() const
  {
    return boxFrame(*rep).edges;
  }

  void setBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& edges)
  {
    setBoxFrame(*rep, pose, edges / kUnit);
  }
};

GrcBoxWidget::GrcBoxWidget()
  : d_(std::make_unique<Impl>())
{
}

GrcBoxWidget::~GrcBoxWidget()
{
  if (d_->attached)
    d_->widget->SetEnabled(0);
}

void GrcBoxWidget::attach(vtkRenderWindowInteractor* interactor, vtkRenderer* renderer)
{
  d_->widget->SetInteractor(interactor);
  d_->widget->SetCurrentRenderer(renderer);
  d_->widget->SetDefaultRenderer(renderer);
  d_->rep->SetRenderer(renderer);
  d_->attached = interactor != nullptr;
  if (d_->enabled && d_->attached)
    d_->widget->SetEnabled(1);
}

void GrcBoxWidget::setEnabled(bool enabled)
{
  d_->enabled = enabled;
  if (d_->attached)
    d_->widget->SetEnabled(enabled ? 1 : 0);
}

bool GrcBoxWidget::enabled() const
{
  return d_->enabled;
}

void GrcBoxWidget::setBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& edges)
{
  d_->setBox(pose, edges);
}

Eigen::Isometry3d GrcBoxWidget::pose() const
{
  return d_->pose();
}

Eigen::Vector3d GrcBoxWidget::edges() const
{
  return d_->edges();
}

void GrcBoxWidget::setCallback(Callback callback)
{
  d_->callback = std::move(callback);
}

bool GrcBoxWidget::interacting() const
{
  return d_->interacting;
}

void GrcBoxWidget::interact(const Eigen::Isometry3d& pose, const Eigen::Vector3d& edges)
{
  d_->widget->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
  d_->setBox(pose, edges);
  d_->widget->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  d_->widget->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
}

} // namespace graspbox::ui
