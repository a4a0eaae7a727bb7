#pragma once
// Splitting an object's surface into regions, one OCP each (paper Sec. III-A, Fig. 4): by hand-made
// planes as in the paper, or automatically by a recursive minimum-volume box decomposition in the
// spirit of Huebner, Ruthotto & Kragic (ICRA 2008). Rules in docs/geometry.md.
#include "geometry/Mesh.h"
#include "geometry/ObjectConvexPolygon.h"
#include "geometry/ObjectModel.h"

#include <vector>

namespace graspbox
{

/// Parameters of splitAutomatically (defaults documented in docs/geometry.md).
struct SplitOptions
{
  /// A cut is accepted when the two halves' box volumes sum to at most acceptRatio x the parent's.
  double acceptRatio = 0.85;
  int maxRegions = 8; ///< stop when this many regions exist
  int maxDepth = 4;   ///< cuts along any one branch of the recursion
  /// Each half must keep at least this fraction of the whole surface's area, and minTriangles.
  double minAreaFraction = 0.02;
  int minTriangles = 4;
  /// Cut positions tried per axis, twice: evenly over the region, then around the best one.
  int candidates = 32;
};

/// Assigns every triangle to the cell of the planes' arrangement its centroid lies in (a centroid
/// on a plane, within 1e-9 of the mesh's size, goes to the side its triangle's normal points away
/// from, so a cap lying in the cut stays with the solid it closes). One OCP per non-empty cell,
/// ordered by the cell's side code (bit k set: positive side of plane k), region = position in the
/// result; faceTouchesOther marked by the touching rule. No planes: one OCP of the whole mesh.
/// Throws InvalidArgument for a zero or non-finite plane normal, GeometryError for an empty mesh or
/// a cell whose triangles have zero area.
std::vector<ObjectConvexPolygon> splitByPlanes(
  const Mesh& mesh, const std::vector<SplitPlane>& planes);

/// Recursive splitting: the region with the largest box is cut by a plane perpendicular to one of
/// its OCP axes at the best of the candidate positions (the smallest sum of the two halves' OCP
/// volumes); the cut is kept when it passes SplitOptions, else the region is final. Regions are
/// reported in spatial recursion order (the lower side of each cut first) with faceTouchesOther
/// marked. When `cuts` is given it receives the accepted planes (normal . x = offset, the lower
/// side being normal . centroid < offset). Throws GeometryError for an empty or zero-area mesh,
/// InvalidArgument for options out of range.
std::vector<ObjectConvexPolygon> splitAutomatically(const Mesh& mesh,
  const SplitOptions& options = SplitOptions(), std::vector<SplitPlane>* cuts = nullptr);

/// Sets faceTouchesOther of every OCP: face f of OCP a touches when the slab just outside it
/// (depth 1e-3 x the mesh's bounds diagonal, the face shrunk by 5 % of each edge) overlaps the box
/// of another OCP b. `meshDiagonal` is that diagonal in metres.
void markTouchingFaces(std::vector<ObjectConvexPolygon>& ocps, double meshDiagonal);

} // namespace graspbox
