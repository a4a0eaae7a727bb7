#include "scene/BoxFrame.h"

#include <Eigen/SVD>
#include <vtkBoxRepresentation.h>
#include <vtkMatrix4x4.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTransform.h>

namespace graspbox::ui
{

BoxFrame boxFrame(vtkBoxRepresentation& rep)
{
  // The hexahedron's corner 0 (-x,-y,-z), 1 (+x), 3 (+y), 4 (+z) and its centre (point 14).
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  rep.GetPolyData(poly);
  vtkPoints* pts = poly->GetPoints();
  auto at = [pts](int i)
  {
    double a[3];
    pts->GetPoint(i, a);
    return Eigen::Vector3d(a[0], a[1], a[2]);
  };
  const Eigen::Vector3d p0 = at(0);
  const Eigen::Vector3d ex = at(1) - p0, ey = at(3) - p0, ez = at(4) - p0;
  Eigen::Matrix3d R;
  R.col(0) = ex.normalized();
  R.col(1) = ey.normalized();
  R.col(2) = ez.normalized();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  BoxFrame f;
  f.pose.linear() = svd.matrixU() * svd.matrixV().transpose();
  f.pose.translation() = at(14);
  f.edges = Eigen::Vector3d(ex.norm(), ey.norm(), ez.norm());
  return f;
}

void setBoxFrame(
  vtkBoxRepresentation& rep, const Eigen::Isometry3d& pose, const Eigen::Vector3d& scale)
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
  rep.SetTransform(t);
}

} // namespace graspbox::ui
