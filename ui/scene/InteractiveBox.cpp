#include "scene/InteractiveBox.h"

#include <Eigen/SVD>
#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkMatrix4x4.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTransform.h>

namespace graspbox::ui
{

namespace
{

// The hexahedron's corner 0 (-x,-y,-z), 1 (+x), 3 (+y), 4 (+z) and its centre (point 14).
struct Corners
{
  Eigen::Vector3d p0, ex, ey, ez, centre;
};

Corners corners(vtkBoxRepresentation& rep)
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  rep.GetPolyData(poly);
  vtkPoints* pts = poly->GetPoints();
  auto at = [pts](int i)
  {
    double a[3];
    pts->GetPoint(i, a);
    return Eigen::Vector3d(a[0], a[1], a[2]);
  };
  Corners c;
  c.p0 = at(0);
  c.ex = at(1) - c.p0;
  c.ey = at(3) - c.p0;
  c.ez = at(4) - c.p0;
  c.centre = at(14);
  return c;
}

} // namespace

InteractiveBox::InteractiveBox(double placedEdge)
  : widget_(vtkSmartPointer<vtkBoxWidget2>::New())
  , rep_(vtkSmartPointer<vtkBoxRepresentation>::New())
  , observer_(vtkSmartPointer<vtkCallbackCommand>::New())
{
  rep_->SetPlaceFactor(1.0);
  const double h = placedEdge / 2;
  double b[6] = { -h, h, -h, h, -h, h };
  rep_->PlaceWidget(b);
  widget_->SetRepresentation(rep_);
  observer_->SetClientData(this);
  observer_->SetCallback(
    [](vtkObject*, unsigned long event, void* client, void*)
    {
      auto* self = static_cast<InteractiveBox*>(client);
      Phase phase = Phase::Move;
      if (event == vtkCommand::StartInteractionEvent)
      {
        self->interacting_ = true;
        phase = Phase::Start;
      }
      else if (event == vtkCommand::EndInteractionEvent)
      {
        self->interacting_ = false;
        phase = Phase::End;
      }
      if (self->listener_)
        self->listener_(phase);
    });
  widget_->AddObserver(vtkCommand::StartInteractionEvent, observer_);
  widget_->AddObserver(vtkCommand::InteractionEvent, observer_);
  widget_->AddObserver(vtkCommand::EndInteractionEvent, observer_);
}

InteractiveBox::~InteractiveBox()
{
  if (attached_)
    widget_->SetEnabled(0);
}

vtkBoxWidget2& InteractiveBox::widget()
{
  return *widget_;
}

vtkBoxRepresentation& InteractiveBox::representation()
{
  return *rep_;
}

void InteractiveBox::attach(vtkRenderWindowInteractor* interactor, vtkRenderer* renderer)
{
  widget_->SetInteractor(interactor);
  widget_->SetCurrentRenderer(renderer);
  widget_->SetDefaultRenderer(renderer);
  rep_->SetRenderer(renderer);
  attached_ = interactor != nullptr;
  if (enabled_ && attached_)
    widget_->SetEnabled(1);
}

void InteractiveBox::setEnabled(bool enabled)
{
  enabled_ = enabled;
  if (attached_)
    widget_->SetEnabled(enabled ? 1 : 0);
}

bool InteractiveBox::enabled() const
{
  return enabled_;
}

bool InteractiveBox::interacting() const
{
  return interacting_;
}

void InteractiveBox::setListener(Listener listener)
{
  listener_ = std::move(listener);
}

void InteractiveBox::raise(Phase phase)
{
  const unsigned long event = phase == Phase::Start ? vtkCommand::StartInteractionEvent
    : phase == Phase::End                           ? vtkCommand::EndInteractionEvent
                                                    : vtkCommand::InteractionEvent;
  widget_->InvokeEvent(event, nullptr);
}

Eigen::Isometry3d InteractiveBox::pose() const
{
  const Corners c = corners(*rep_);
  Eigen::Matrix3d R;
  R.col(0) = c.ex.normalized();
  R.col(1) = c.ey.normalized();
  R.col(2) = c.ez.normalized();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = svd.matrixU() * svd.matrixV().transpose();
  T.translation() = c.centre;
  return T;
}

Eigen::Vector3d InteractiveBox::edges() const
{
  const Corners c = corners(*rep_);
  return Eigen::Vector3d(c.ex.norm(), c.ey.norm(), c.ez.norm());
}

void InteractiveBox::place(const Eigen::Isometry3d& pose, const Eigen::Vector3d& scale)
{
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.block<3, 3>(0, 0) = pose.linear() * scale.asDiagonal();
  M.block<3, 1>(0, 3) = pose.translation();
  auto m = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      m->SetElement(r, c, M(r, c));
  auto t = vtkSmartPointer<vtkTransform>::New();
  t->SetMatrix(m);
  rep_->SetTransform(t);
}

void InteractiveBox::makeRigid()
{
  rep_->GetOutlineProperty()->SetLineWidth(2.0);
  rep_->GetFaceProperty()->SetOpacity(0.25);
  rep_->GetSelectedFaceProperty()->SetOpacity(0.4);
  rep_->SetHandleSize(6.0);
  widget_->SetScalingEnabled(0);
  widget_->SetMoveFacesEnabled(0);
  widget_->SetTranslationEnabled(1);
  widget_->SetRotationEnabled(1);
}

void InteractiveBox::setColour(const Eigen::Vector3d& c)
{
  for (vtkProperty* p : { rep_->GetOutlineProperty(), rep_->GetSelectedOutlineProperty(),
         rep_->GetFaceProperty(), rep_->GetSelectedFaceProperty(), rep_->GetHandleProperty() })
    p->SetColor(c.x(), c.y(), c.z());
}

} // namespace graspbox::ui
