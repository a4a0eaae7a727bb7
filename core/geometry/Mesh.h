#pragma once
// A triangle mesh in metres, and the solid properties the planner needs of it.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace graspbox
{

struct Mesh
{
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i>
    triangles; ///< indices into vertices, counter-clockwise seen from outside

  bool empty() const
  {
    return triangles.empty();
  }
  std::size_t triangleCount() const
  {
    return triangles.size();
  }
  /// Applies x -> T x to every vertex.
  void transform(const Eigen::Isometry3d& T);
  Mesh transformed(const Eigen::Isometry3d& T) const;
  /// Scales each axis (a URDF mesh's scale attribute). Negative determinants flip the winding back.
  void scale(const Eigen::Vector3d& s);
  /// Appends another mesh (indices offset).
  void append(const Mesh& other);
  /// Axis-aligned bounds; throws GeometryError when empty.
  Eigen::AlignedBox3d bounds() const;
  /// Every vertex coordinate finite.
  bool allFinite() const;
};

/// Properties of a closed surface. Volume and centre of mass are those of the enclosed solid
/// (divergence theorem over signed tetrahedra), not of the surface.
struct MassProperties
{
  double area = 0.0;   ///< m^2
  double volume = 0.0; ///< m^3, > 0 for an outward-wound closed mesh
  Eigen::Vector3d centerOfMass = Eigen::Vector3d::Zero();    ///< of the uniform solid
  Eigen::Vector3d surfaceCentroid = Eigen::Vector3d::Zero(); ///< area-weighted
  bool closed = false; ///< every edge shared by exactly two triangles
};

/// Area of the surface alone; never throws (0 for an empty mesh).
double surfaceArea(const Mesh& mesh);
/// True when every undirected edge is used by exactly two triangles.
bool isClosed(const Mesh& mesh);
/// True when the mesh bounds a convex solid: closed, and no vertex more than tolerance x the
/// bounds' diagonal outside the plane of any (non-degenerate) triangle, the triangles wound
/// outward. Meshes of more than maxWork (triangles x vertices) tests are reported not convex
/// rather than tested (the test is quadratic); it stops at the first vertex outside.
bool isConvex(const Mesh& mesh, double tolerance = 1e-6, double maxWork = 2e7);
/// Affine dimension of the vertex set: 0 (a point), 1 (collinear), 2 (coplanar), 3 (solid); -1 when
/// there are no vertices. tolerance is relative to the bounds' diagonal (absolute for a point).
int affineDimension(const Mesh& mesh, double tolerance = 1e-9);
/// Throws GeometryError (naming `what`) when the mesh cannot bound a solid: empty, non-finite, or
/// all points collinear or coplanar.
void requireSolid(const Mesh& mesh, const char* what = "mesh");
/// requireSolid, then the properties. A mesh wound inward gets its volume's sign flipped.
MassProperties computeMassProperties(const Mesh& mesh);

/// Primitives, centred at the origin, outward wound, closed.
Mesh makeBox(const Eigen::Vector3d& size);
Mesh makeCylinder(double radius, double length, int segments = 32); ///< axis z
Mesh makeSphere(double radius, int rings = 16, int segments = 32);
/// Surface of revolution about z of a profile (r(z) > 0 samples, z increasing), capped at both
/// ends.
Mesh makeRevolution(const std::vector<Eigen::Vector2d>& profileRZ, int segments = 48);

} // namespace graspbox
