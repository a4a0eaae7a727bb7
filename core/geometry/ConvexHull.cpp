// Convex hull through libqhull_r (reentrant C API). qh_new_qhull catches qhull's own errors with
// setjmp and returns a non-zero exit code; the messages go to an in-memory stream.
#include "geometry/ConvexHull.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <unordered_map>

extern "C"
{
#include <libqhull_r/qhull_ra.h>
}

#include "util/Error.h"

namespace graspbox
{

namespace
{

/// Owns a qhull instance and its error stream; frees both on every path.
class QhullRun
{
public:
  QhullRun()
  {
    errStream_ = open_memstream(&errText_, &errSize_);
    qh_zero(&qh_, errStream_);
  }
  ~QhullRun()
  {
    qh_freeqhull(&qh_, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(&qh_, &curlong, &totlong);
    if (errStream_)
      std::fclose(errStream_);
    std::free(errText_);
  }
  QhullRun(const QhullRun&) = delete;
  QhullRun& operator=(const QhullRun&) = delete;

  int run(std::vector<double>& coords, int n)
  {
    char options[] = "qhull Qt";
    return qh_new_qhull(
      &qh_, 3, n, coords.data(), False, options, nullptr, errStream_ ? errStream_ : stderr);
  }
  std::string message()
  {
    if (!errStream_)
      return "";
    std::fflush(errStream_);
    std::string s = errText_ ? std::string(errText_, errSize_) : std::string();
    const auto nl = s.find('\n');
    return nl == std::string::npos ? s : s.substr(0, nl);
  }
  qhT* qh()
  {
    return &qh_;
  }

private:
  qhT qh_;
  FILE* errStream_ = nullptr;
  char* errText_ = nullptr;
  std::size_t errSize_ = 0;
};

} // namespace

Mesh convexHull(const std::vector<Eigen::Vector3d>& points)
{
  if (points.size() < 4)
    throw GeometryError("convex hull: " + std::to_string(points.size()) +
      " points given; at least 4 are needed for a solid");
  Mesh cloud;
  cloud.vertices = points;
  if (!cloud.allFinite())
    throw GeometryError("convex hull: a point coordinate is not finite (NaN or infinity)");
  const int dim = affineDimension(cloud);
  if (dim < 3)
    throw GeometryError(std::string("convex hull: all points are ") +
      (dim == 2      ? "coplanar"
          : dim == 1 ? "collinear"
                     : "coincident") +
      "; a solid is needed");

  std::vector<double> coords;
  coords.reserve(points.size() * 3);
  for (const auto& p : points)
    coords.insert(coords.end(), { p.x(), p.y(), p.z() });

  QhullRun run;
  const int exitcode = run.run(coords, static_cast<int>(points.size()));
  if (exitcode != 0)
    throw GeometryError(
      "convex hull: qhull failed (code " + std::to_string(exitcode) + "): " + run.message());

  qhT* qh = run.qh();
  Mesh hull;
  std::unordered_map<int, int> index; // qhull point id -> hull vertex
  facetT* facet;
  vertexT *vertex, **vertexp;
  FORALLfacets
  {
    if (!facet->simplicial && qh_setsize(qh, facet->vertices) != 3)
      throw GeometryError("convex hull: qhull returned a non-triangular facet");
    int tri[3];
    int k = 0;
    FOREACHvertex_(facet->vertices)
    {
      if (k >= 3)
        break;
      const int id = qh_pointid(qh, vertex->point);
      auto it = index.find(id);
      if (it == index.end())
      {
        it = index.emplace(id, static_cast<int>(hull.vertices.size())).first;
        hull.vertices.push_back(points[static_cast<std::size_t>(id)]);
      }
      tri[k++] = it->second;
    }
    if (k != 3)
      throw GeometryError("convex hull: qhull returned a facet with fewer than 3 vertices");
    const Eigen::Vector3d& a = hull.vertices[tri[0]];
    const Eigen::Vector3d& b = hull.vertices[tri[1]];
    const Eigen::Vector3d& c = hull.vertices[tri[2]];
    const Eigen::Vector3d outward(facet->normal[0], facet->normal[1], facet->normal[2]);
    if ((b - a).cross(c - a).dot(outward) < 0.0)
      hull.triangles.emplace_back(tri[0], tri[2], tri[1]);
    else
      hull.triangles.emplace_back(tri[0], tri[1], tri[2]);
  }
  if (hull.triangles.size() < 4)
    throw GeometryError("convex hull: qhull returned fewer than 4 facets");
  return hull;
}

} // namespace graspbox
