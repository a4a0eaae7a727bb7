#include "scene/GrcBoxWidget.h"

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
#include <vtkSmartPointer.h>
#include <vtkTransform.h>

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

  /// Corner 0 (-x,-y,-z), 1 (+x), 3 (+y), 4 (+z) and the centre (point 14) of the hexahedron.
  void corners(Eigen::Vector3d& p0, Eigen::Vector3d& ex, Eigen::Vector3d& ey, Eigen::Vector3d& ez,
    Eigen::Vector3d& centre) const
  {
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    rep->GetPolyData(poly);
    vtkPoints* pts = poly->GetPoints();
    double a[3];
    auto at = [&](int i)
    {
      pts->GetPoint(i, a);
      return Eigen::Vector3d(a[0], a[1], a[2]);
    };
    p0 = at(0);
    ex = at(1) - p0;
    ey = at(3) - p0;
    ez = at(4) - p0;
    centre = at(14);
  }

  Eigen::Isometry3d pose() const
  {
    Eigen::Vector3d p0, ex, ey, ez, c;
    corners(p0, ex, ey, ez, c);
    Eigen::Matrix3d R;
    R.col(0) = ex.normalized();
    R.col(1) = ey.normalized();
    R.col(2) = ez.normalized();
    // The widget keeps the box rectangular; orthonormalise what rounding leaves.
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
    R = svd.matrixU() * svd.matrixV().transpose();
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = R;
    T.translation() = c;
    return T;
  }

  Eigen::Vector3d edges() const
  {
    Eigen::Vector3d p0, ex, ey, ez, c;
    corners(p0, ex, ey, ez, c);
    return Eigen::Vector3d(ex.norm(), ey.norm(), ez.norm());
  }

  void setBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& edges)
  {
    Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
    M.block<3, 3>(0, 0) = pose.linear() * (edges / kUnit).asDiagonal();
    M.block<3, 1>(0, 3) = pose.translation();
    auto m = vtkSmartPointer<vtkMatrix4x4>::New();
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        m->SetElement(r, c, M(r, c));
    auto t = vtkSmartPointer<vtkTransform>::New();
    t->SetMatrix(m);
    rep->SetTransform(t);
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
