#include "model/RobotFingerprint.h"

#include <cstring>
#include <string>

namespace graspbox
{

namespace
{

class Fnv
{
public:
  void bytes(const void* data, std::size_t n)
  {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i)
      h_ = (h_ ^ p[i]) * 1099511628211ull;
  }
  void number(double v)
  {
    if (v == 0.0)
      v = 0.0; // -0 and +0 alike
    bytes(&v, sizeof v);
  }
  void integer(long long v)
  {
    bytes(&v, sizeof v);
  }
  void text(const std::string& s)
  {
    integer(static_cast<long long>(s.size()));
    bytes(s.data(), s.size());
  }
  void pose(const Eigen::Isometry3d& T)
  {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j)
        number(T.matrix()(i, j));
  }
  std::uint64_t value() const
  {
    return h_;
  }

private:
  std::uint64_t h_ = 1469598103934665603ull;
};

void geometry(Fnv& f, const Geometry& g)
{
  f.integer(static_cast<int>(g.kind));
  f.pose(g.origin);
  for (int i = 0; i < 3; ++i)
    f.number(g.size[i]);
  f.number(g.radius);
  f.number(g.length);
  if (g.mesh)
  {
    f.integer(static_cast<long long>(g.mesh->vertices.size()));
    for (const Eigen::Vector3d& v : g.mesh->vertices)
      for (int i = 0; i < 3; ++i)
        f.number(v[i]);
    for (const Eigen::Vector3i& t : g.mesh->triangles)
      for (int i = 0; i < 3; ++i)
        f.integer(t[i]);
  }
}

} // namespace

std::uint64_t robotFingerprint(const RobotModel& robot)
{
  Fnv f;
  f.integer(static_cast<long long>(robot.links().size()));
  for (const Link& l : robot.links())
  {
    f.text(l.name);
    f.integer(static_cast<long long>(l.collisions.size()));
    for (const Geometry& g : l.collisions)
      geometry(f, g);
  }
  f.integer(static_cast<long long>(robot.joints().size()));
  for (const Joint& j : robot.joints())
  {
    f.text(j.name);
    f.integer(static_cast<int>(j.type));
    f.integer(j.parentLink);
    f.integer(j.childLink);
    f.pose(j.origin);
    for (int i = 0; i < 3; ++i)
      f.number(j.axis[i]);
    f.number(j.lower);
    f.number(j.upper);
    f.integer(j.mimicJoint);
    f.number(j.mimicMultiplier);
    f.number(j.mimicOffset);
  }
  return f.value();
}

} // namespace graspbox
