#include "scene/PalmTargetWidget.h"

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

struct PalmTargetWidget::Impl
{
  vtkSmartPointer<vtkBoxWidget2> widget = vtkSmartPointer<vtkBoxWidget2>::New();
  vtkSmartPointer<vtkBoxRepresentation> rep = vtkSmartPointer<vtkBoxRepresentation>::New();
  vtkSmartPointer<vtkCallbackCommand> observer = vtkSmartPointer<vtkCallbackCommand>::New();
  Callback started, moved, ended;
  bool attached = false;
  bool enabled = false;
  bool interacting = false;
  bool unreachable = false;

  explicit Impl(double size)
  {
    rep->SetPlaceFactor(1.0);
    const double b[6] = { -size / 2, size / 2, -size / 2, size / 2, -size / 2, size / 2 };
    rep->PlaceWidget(const_cast<double*>(b));
    rep->GetOutlineProperty()->SetLineWidth(2.0);
    rep->GetFaceProperty()->SetOpacity(0.25);
    rep->GetSelectedFaceProperty()->SetOpacity(0.4);
    rep->SetHandleSize(6.0);
    colour();
    widget->SetRepresentation(rep);
    widget->SetScalingEnabled(0);
    widget->SetMoveFacesEnabled(0);
    widget->SetTranslationEnabled(1);
    widget->SetRotationEnabled(1);
    observer->SetClientData(this);
    observer->SetCallback(
      [](vtkObject*, unsigned long event, void* client, void*)
      {
        auto* self = static_cast<Impl*>(client);
        if (event == vtkCommand::StartInteractionEvent)
        {
          self->interacting = true;
          if (self->started)
            self->started(self->pose());
        }
        else if (event == vtkCommand::InteractionEvent)
        {
          if (self->moved)
            self->moved(self->pose());
        }
        else if (event == vtkCommand::EndInteractionEvent)
        {
          self->interacting = false;
          if (self->ended)
            self->ended(self->pose());
        }
      });
    widget->AddObserver(vtkCommand::StartInteractionEvent, observer);
    widget->AddObserver(vtkCommand::InteractionEvent, observer);
    widget->AddObserver(vtkCommand::EndInteractionEvent, observer);
  }

  void colour()
  {
    const double normal[3] = { 0.1, 0.75, 0.85 }, red[3] = { 0.9, 0.1, 0.1 };
    const double* c = unreachable ? red : normal;
    rep->GetOutlineProperty()->SetColor(c[0], c[1], c[2]);
    rep->GetSelectedOutlineProperty()->SetColor(c[0], c[1], c[2]);
    rep->GetFaceProperty()->SetColor(c[0], c[1], c[2]);
    rep->GetSelectedFaceProperty()->SetColor(c[0], c[1], c[2]);
    rep->GetHandleProperty()->SetColor(c[0], c[1], c[2]);
  }

  Eigen::Isometry3d pose() const
  {
    return boxFrame(*rep).pose;
  }

  void setPose(const Eigen::Isometry3d& pose)
  {
    setBoxFrame(*rep, pose);
  }
};

PalmTargetWidget::PalmTargetWidget(double size)
  : d_(std::make_unique<Impl>(size))
{
}

PalmTargetWidget::~PalmTargetWidget()
{
  if (d_->attached)
    d_->widget->SetEnabled(0);
}

void PalmTargetWidget::attach(vtkRenderWindowInteractor* interactor, vtkRenderer* renderer)
{
  d_->widget->SetInteractor(interactor);
  d_->widget->SetCurrentRenderer(renderer);
  d_->widget->SetDefaultRenderer(renderer);
  d_->rep->SetRenderer(renderer);
  d_->attached = interactor != nullptr;
  if (d_->enabled && d_->attached)
    d_->widget->SetEnabled(1);
}

void PalmTargetWidget::setEnabled(bool enabled)
{
  d_->enabled = enabled;
  if (d_->attached)
    d_->widget->SetEnabled(enabled ? 1 : 0);
}

bool PalmTargetWidget::enabled() const
{
  return d_->enabled;
}

void PalmTargetWidget::setPose(const Eigen::Isometry3d& pose)
{
  d_->setPose(pose);
}

Eigen::Isometry3d PalmTargetWidget::pose() const
{
  return d_->pose();
}

void PalmTargetWidget::setUnreachable(bool unreachable)
{
  if (unreachable == d_->unreachable)
    return;
  d_->unreachable = unreachable;
  d_->colour();
}

bool PalmTargetWidget::unreachable() const
{
  return d_->unreachable;
}

void PalmTargetWidget::setCallbacks(Callback started, Callback moved, Callback ended)
{
  d_->started = std::move(started);
  d_->moved = std::move(moved);
  d_->ended = std::move(ended);
}

bool PalmTargetWidget::interacting() const
{
  return d_->interacting;
}

void PalmTargetWidget::interact(const std::vector<Eigen::Isometry3d>& poses)
{
  d_->widget->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
  for (const Eigen::Isometry3d& p : poses)
  {
    d_->setPose(p);
    d_->widget->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  }
  d_->widget->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
}

} // namespace graspbox::ui
