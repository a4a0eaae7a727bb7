// Mesh operations, mass properties (divergence theorem over signed tetrahedra) and primitives.
#include "geometry/Mesh.h"

#include "util/Error.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

namespace graspbox
{

namespace
{

constexpr double kPi = 3.14159265358979323846;

bool validTriangle(const Mesh& m, const Eigen::Vector3i& t)
{
  const int n = static_cast<int>(m.vertices.size());
  return t[0] >= 0 && t[1] >= 0 && t[2] >= 0 && t[0] < n && t[1] < n && t[2] < n;
}

double boundsDiagonal(const Mesh& m)
{
  if (m.vertices.empty())
    return 0.0;
  Eigen::AlignedBox3d b;
  for (const auto& v : m.vertices)
    b.extend(v);
  return b.diagonal().norm();
}

} // namespace

void Mesh::transform(const Eigen::Isometry3d& T)
{
  for (auto& v : vertices)
    v = T * v;
}

Mesh Mesh::transformed(const Eigen::Isometry3d& T) const
{
  Mesh out = *this;
  out.transform(T);
  return out;
}

void Mesh::scale(const Eigen::Vector3d& s)
{
  for (auto& v : vertices)
    v = v.cwiseProduct(s);
  // A reflection (negative determinant) turns an outward winding inward: swap two corners back.
  if (s.prod() < 0.0)
    for (auto& t : triangles)
      std::swap(t[1], t[2]);
}

void Mesh::append(const Mesh& other)
{
  const int offset = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  triangles.reserve(triangles.size() + other.triangles.size());
  for (const auto& t : other.triangles)
    triangles.push_back(t + Eigen::Vector3i::Constant(offset));
}

Eigen::AlignedBox3d Mesh::bounds() const
{
  if (vertices.empty())
    throw GeometryError("mesh: bounds of an empty mesh");
  Eigen::AlignedBox3d b;
  for (const auto& v : vertices)
    b.extend(v);
  return b;
}

bool Mesh::allFinite() const
{
  for (const auto& v : vertices)
    if (!v.allFinite())
      return false;
  return true;
}

double surfaceArea(const Mesh& mesh)
{
  double area = 0.0;
  for (const auto& t : mesh.triangles)
  {
    if (!validTriangle(mesh, t))
      continue;
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d& b = mesh.vertices[t[1]];
    const Eigen::Vector3d& c = mesh.vertices[t[2]];
    const double ai = 0.5 * (b - a).cross(c - a).norm();
    if (std::isfinite(ai))
      area += ai;
  }
  return area;
}

bool isClosed(const Mesh& mesh)
{
  if (mesh.triangles.empty())
    return false;
  std::unordered_map<long long, int> uses;
  uses.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      long long i = t[k], j = t[(k + 1) % 3];
      if (i == j)
        return false; // a degenerate edge cannot be shared properly
      if (i > j)
        std::swap(i, j);
      ++uses[(i << 32) ^ (j & 0xffffffffLL)];
    }
  }
  for (const auto& [edge, count] : uses)
    if (count != 2)
      return false;
  return true;
}

bool isConvex(const Mesh& mesh, double tolerance, double maxWork)
{
  const double work =
    static_cast<double>(mesh.triangles.size()) * static_cast<double>(mesh.vertices.size());
  if (work > maxWork || !isClosed(mesh))
    return false;
  const double L = boundsDiagonal(mesh);
  if (!std::isfinite(L) || !(L > 0.0))
    return false;
  const double tol = tolerance * L;
  for (const auto& t : mesh.triangles)
  {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d n = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
    const double len = n.norm();
    if (!(len > 1e-12 * L * L))
      continue; // degenerate: no plane of its own
    const Eigen::Vector3d u = n / len;
    for (const auto& v : mesh.vertices)
      if (u.dot(v - a) > tol)
        return false;
  }
  return true;
}

int affineDimension(const Mesh& mesh, double tolerance)
{
  // Greedy: a far point, the farthest point from it (a line), the farthest from that line (a
  // plane), the farthest from that plane. Distances are compared with tolerance x the bounds'
  // diagonal, so the answer does not depend on the unit; a point set smaller than tolerance
  // (absolute, metres) is a point.
  const auto& V = mesh.vertices;
  if (V.empty())
    return -1;
  const double L = boundsDiagonal(mesh);
  if (!std::isfinite(L) || L <= tolerance)
    return 0;
  const double tol = tolerance * L;
  const Eigen::Vector3d p0 = V[0];
  Eigen::Vector3d p1 = p0;
  double best = -1.0;
  for (const auto& v : V)
    if ((v - p0).norm() > best)
    {
      best = (v - p0).norm();
      p1 = v;
    }
  // Restart from the far end for a longer, better-conditioned baseline.
  Eigen::Vector3d a = p1, b = p1;
  best = -1.0;
  for (const auto& v : V)
    if ((v - a).norm() > best)
    {
      best = (v - a).norm();
      b = v;
    }
  if (best <= tol)
    return 0;
  const Eigen::Vector3d u = (b - a) / best;
  Eigen::Vector3d c = a;
  best = -1.0;
  for (const auto& v : V)
  {
    const Eigen::Vector3d d = v - a;
    const double dist = (d - d.dot(u) * u).norm();
    if (dist > best)
    {
      best = dist;
      c = v;
    }
  }
  if (best <= tol)
    return 1;
  const Eigen::Vector3d n = u.cross(c - a).normalized();
  best = 0.0;
  for (const auto& v : V)
    best = std::max(best, std::abs(n.dot(v - a)));
  return best <= tol ? 2 : 3;
}

void requireSolid(const Mesh& mesh, const char* what)
{
  const std::string name = what ? what : "mesh";
  if (mesh.triangles.empty() || mesh.vertices.empty())
    throw GeometryError(name + ": the mesh is empty; a solid is needed");
  if (!mesh.allFinite())
    throw GeometryError(name + ": a vertex coordinate is not finite (NaN or infinity)");
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    if (!validTriangle(mesh, mesh.triangles[i]))
      throw GeometryError(name + ": triangle " + std::to_string(i) +
        " refers to a vertex that does not exist (" + std::to_string(mesh.vertices.size()) +
        " vertices)");
  switch (affineDimension(mesh))
  {
    case 0:
      throw GeometryError(name + ": all points coincide; a solid is needed");
    case 1:
      throw GeometryError(name + ": all points are collinear; a solid is needed");
    case 2:
      throw GeometryError(name + ": all points are coplanar; a solid is needed");
    default:
      break;
  }
}

MassProperties computeMassProperties(const Mesh& mesh)
{
  requireSolid(mesh, "mesh");
  MassProperties mp;
  // Signed tetrahedra from a reference point inside the bounds (less cancellation than the origin).
  const Eigen::Vector3d ref = mesh.bounds().center();
  double volume6 = 0.0;                             // 6 x signed volume
  Eigen::Vector3d moment = Eigen::Vector3d::Zero(); // 24 x first moment about ref
  Eigen::Vector3d areaMoment = Eigen::Vector3d::Zero();
  for (const auto& t : mesh.triangles)
  {
    const Eigen::Vector3d a = mesh.vertices[t[0]] - ref;
    const Eigen::Vector3d b = mesh.vertices[t[1]] - ref;
    const Eigen::Vector3d c = mesh.vertices[t[2]] - ref;
    const double v6 = a.dot(b.cross(c));
    volume6 += v6;
    moment += v6 * (a + b + c); // tetra (0,a,b,c): centroid (a+b+c)/4, volume v6/6
    const double area = 0.5 * (b - a).cross(c - a).norm();
    mp.area += area;
    areaMoment += area * (a + b + c) / 3.0;
  }
  mp.closed = isClosed(mesh);
  const double L = mesh.bounds().diagonal().norm();
  const double signedVolume = volume6 / 6.0;
  if (!(std::abs(signedVolume) > 1e-12 * L * L * L))
    throw GeometryError("mesh: the surface encloses no volume (open or self-cancelling); a solid "
                        "is needed");
  if (!(mp.area > 0.0))
    throw GeometryError("mesh: the surface has zero area; a solid is needed");
  mp.volume = std::abs(signedVolume); // an inward-wound mesh has a negative signed volume
  mp.centerOfMass = ref + moment / (4.0 * volume6);
  mp.surfaceCentroid = ref + areaMoment / mp.area;
  return mp;
}

Mesh makeBox(const Eigen::Vector3d& size)
{
  if (!size.allFinite() || (size.array() <= 0.0).any())
    throw InvalidArgument("makeBox: every edge length must be positive and finite");
  const Eigen::Vector3d h = 0.5 * size;
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(
      (i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  // Corner index bits: 1 = +x, 2 = +y, 4 = +z. Two triangles per face, counter-clockwise outside.
  const int faces[6][4] = {
    { 1, 3, 7, 5 }, // +x
    { 0, 4, 6, 2 }, // -x
    { 2, 6, 7, 3 }, // +y
    { 0, 1, 5, 4 }, // -y
    { 4, 5, 7, 6 }, // +z
    { 0, 2, 3, 1 }, // -z
  };
  for (const auto& f : faces)
  {
    m.triangles.emplace_back(f[0], f[1], f[2]);
    m.triangles.emplace_back(f[0], f[2], f[3]);
  }
  return m;
}

Mesh makeRevolution(const std::vector<Eigen::Vector2d>& profileRZ, int segments)
{
  if (segments < 3)
    throw InvalidArgument("makeRevolution: at least 3 segments are needed");
  if (profileRZ.size() < 2)
    throw InvalidArgument("makeRevolution: the profile needs at least 2 (r, z) samples");
  for (std::size_t i = 0; i < profileRZ.size(); ++i)
  {
    const Eigen::Vector2d& p = profileRZ[i];
    if (!p.allFinite() || p[0] <= 0.0)
      throw InvalidArgument(
        "makeRevolution: profile sample " + std::to_string(i) + " needs a finite radius > 0");
    if (i > 0)
    {
      const Eigen::Vector2d& q = profileRZ[i - 1];
      if (p[1] < q[1])
        throw InvalidArgument(
          "makeRevolution: profile z must not decrease (sample " + std::to_string(i) + ")");
      if (p == q)
        throw InvalidArgument("makeRevolution: profile samples " + std::to_string(i - 1) + " and " +
          std::to_string(i) + " coincide");
    }
  }
  if (!(profileRZ.back()[1] > profileRZ.front()[1]))
    throw InvalidArgument("makeRevolution: the profile must rise in z");

  const int rings = static_cast<int>(profileRZ.size());
  Mesh m;
  m.vertices.reserve(rings * segments + 2);
  for (const auto& p : profileRZ)
    for (int j = 0; j < segments; ++j)
    {
      const double phi = 2.0 * kPi * j / segments;
      m.vertices.emplace_back(p[0] * std::cos(phi), p[0] * std::sin(phi), p[1]);
    }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0.0, 0.0, profileRZ.front()[1]);
  const int top = bottom + 1;
  m.vertices.emplace_back(0.0, 0.0, profileRZ.back()[1]);

  auto idx = [segments](int ring, int j) { return ring * segments + (j % segments); };
  for (int k = 0; k + 1 < rings; ++k)
    for (int j = 0; j < segments; ++j)
    {
      const int a = idx(k, j), b = idx(k, j + 1), c = idx(k + 1, j + 1), d = idx(k + 1, j);
      m.triangles.emplace_back(a, b, c);
      m.triangles.emplace_back(a, c, d);
    }
  for (int j = 0; j < segments; ++j)
  {
    m.triangles.emplace_back(bottom, idx(0, j + 1), idx(0, j));
    m.triangles.emplace_back(top, idx(rings - 1, j), idx(rings - 1, j + 1));
  }
  return m;
}

Mesh makeCylinder(double radius, double length, int segments)
{
  if (!(radius > 0.0) || !(length > 0.0) || !std::isfinite(radius) || !std::isfinite(length))
    throw InvalidArgument("makeCylinder: radius and length must be positive and finite");
  return makeRevolution({ { radius, -0.5 * length }, { radius, 0.5 * length } }, segments);
}

Mesh makeSphere(double radius, int rings, int segments)
{
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw InvalidArgument("makeSphere: radius must be positive and finite");
  if (rings < 2 || segments < 3)
    throw InvalidArgument("makeSphere: at least 2 rings and 3 segments are needed");
  Mesh m;
  // Latitude circles k = 1..rings-1 at polar angle pi k / rings, then the poles.
  for (int k = 1; k < rings; ++k)
  {
    const double theta = kPi * k / rings;
    const double r = radius * std::sin(theta), z = radius * std::cos(theta);
    for (int j = 0; j < segments; ++j)
    {
      const double phi = 2.0 * kPi * j / segments;
      m.vertices.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
    }
  }
  const int north = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0.0, 0.0, radius);
  const int south = north + 1;
  m.vertices.emplace_back(0.0, 0.0, -radius);
  auto idx = [segments](int circle, int j) { return circle * segments + (j % segments); };
  const int circles = rings - 1;
  for (int j = 0; j < segments; ++j)
  {
    m.triangles.emplace_back(north, idx(0, j), idx(0, j + 1));
    m.triangles.emplace_back(south, idx(circles - 1, j + 1), idx(circles - 1, j));
  }
  // Circle k lies above circle k+1: a (lower, j), b (lower, j+1), c (upper, j+1), d (upper, j).
  for (int k = 0; k + 1 < circles; ++k)
    for (int j = 0; j < segments; ++j)
    {
      const int a = idx(k + 1, j), b = idx(k + 1, j + 1), c = idx(k, j + 1), d = idx(k, j);
      m.triangles.emplace_back(a, b, c);
      m.triangles.emplace_back(a, c, d);
    }
  return m;
}

} // namespace graspbox
