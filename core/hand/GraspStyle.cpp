#include "hand/GraspStyle.h"

#include "geometry/Rpy.h"
#include "util/Error.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace graspbox
{

const char* graspTypeName(GraspType type)
{
  return type == GraspType::Fingertip ? "fingertip" : "enveloping";
}

Eigen::Matrix3d GraspRectangularConvex::rotation() const
{
  return rotationFromRpy(rpy);
}

Eigen::Isometry3d GraspRectangularConvex::pose() const
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rotation();
  T.translation() = position;
  return T;
}

int GraspRectangularConvex::approachAxis() const
{
  for (int i = 0; i < 3; ++i)
  {
    bool axis = std::abs(std::abs(approach[i]) - 1.0) <= 1e-9;
    for (int k = 0; k < 3; ++k)
      if (k != i && std::abs(approach[k]) > 1e-9)
        axis = false;
    if (axis)
      return i;
  }
  throw InvalidArgument("GRC approach vector must be +-x, +-y or +-z of the GRC frame");
}

double GraspRectangularConvex::approachSign() const
{
  return approach[approachAxis()] > 0 ? 1.0 : -1.0;
}

Eigen::Vector3d GraspRectangularConvex::approachInPalm() const
{
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  d[approachAxis()] = approachSign();
  return rotation() * d;
}

Eigen::Vector3d GraspRectangularConvex::sortedEdges() const
{
  Eigen::Vector3d e = edges;
  std::sort(e.data(), e.data() + 3, std::greater<double>());
  return e;
}

Eigen::Vector2d GraspRectangularConvex::approachFaceEdges() const
{
  const int a = approachAxis();
  const double u = edges[(a + 1) % 3], v = edges[(a + 2) % 3];
  return Eigen::Vector2d(std::max(u, v), std::min(u, v));
}

double GraspRectangularConvex::distance(const Eigen::Vector3d& pointInPalm) const
{
  const Eigen::Vector3d local = rotation().transpose() * (pointInPalm - position);
  const Eigen::Vector3d outside = (local.cwiseAbs() - 0.5 * edges).cwiseMax(0.0);
  return outside.norm();
}

bool GraspRectangularConvex::contains(const Eigen::Vector3d& pointInPalm, double tolerance) const
{
  return distance(pointInPalm) <= tolerance;
}

void validateGrc(GraspRectangularConvex& grc, const std::string& what)
{
  if (!grc.position.allFinite() || !grc.rpy.allFinite() || !grc.edges.allFinite() ||
    !grc.approach.allFinite())
    throw InvalidArgument(what + ": GRC values must be finite");
  for (int i = 0; i < 3; ++i)
    if (!(grc.edges[i] > 0.0))
      throw InvalidArgument(what + ": GRC edges must be > 0 m");
  int axis = -1;
  try
  {
    axis = grc.approachAxis();
  }
  catch (const InvalidArgument&)
  {
    throw InvalidArgument(what + ": GRC approach must be an axis unit vector (+-x, +-y or +-z)");
  }
  const double sign = grc.approach[axis] > 0 ? 1.0 : -1.0;
  grc.approach = Eigen::Vector3d::Zero();
  grc.approach[axis] = sign;
}

const StyleFinger* GraspStyle::finger(const std::string& name) const
{
  for (const auto& f : fingers)
    if (f.finger == name)
      return &f;
  return nullptr;
}

bool operator==(const GraspRectangularConvex& a, const GraspRectangularConvex& b)
{
  return a.position == b.position && a.rpy == b.rpy && a.edges == b.edges &&
    a.approach == b.approach;
}

bool operator==(const StyleFinger& a, const StyleFinger& b)
{
  return a.finger == b.finger && a.contactLinks == b.contactLinks &&
    a.closingJoint == b.closingJoint && a.closingSign == b.closingSign;
}

bool operator==(const GraspStyle& a, const GraspStyle& b)
{
  return a.id == b.id && a.name == b.name && a.type == b.type && a.m_max == b.m_max &&
    a.grc == b.grc && a.fingers == b.fingers && a.referencePosture == b.referencePosture &&
    a.openPosture == b.openPosture && a.contactModel == b.contactModel &&
    a.torsionalFriction == b.torsionalFriction && a.closure == b.closure;
}

const char* contactModelName(ContactModel model)
{
  return model == ContactModel::SoftFinger ? "soft_finger" : "point";
}

} // namespace graspbox
