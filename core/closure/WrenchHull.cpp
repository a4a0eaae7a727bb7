#include "closure/WrenchHull.h"

#include "util/Error.h"
#include "util/Format.h"

#include <cstdio>
#include <cstdlib>
#include <libqhull_r/qhull_ra.h>
#include <sstream>
#include <vector>

namespace graspbox
{
namespace
{

// qhull's message stream, kept in memory so that nothing reaches stderr; its first lines become
// the reason of a failure.
class MessageBuffer
{
public:
  MessageBuffer()
  {
    file_ = open_memstream(&data_, &size_);
  }
  ~MessageBuffer()
  {
    if (file_)
      std::fclose(file_);
    std::free(data_);
  }
  MessageBuffer(const MessageBuffer&) = delete;
  MessageBuffer& operator=(const MessageBuffer&) = delete;
  FILE* file() const
  {
    return file_;
  }
  std::string firstLines(int count)
  {
    if (!file_)
      return "";
    std::fflush(file_);
    std::string text(data_ ? data_ : "", size_);
    std::istringstream in(text);
    std::string line, out;
    for (int i = 0; i < count && std::getline(in, line);)
    {
      if (line.find_first_not_of(" \t") == std::string::npos)
        continue;
      if (!out.empty())
        out += " ";
      out += line;
      ++i;
    }
    return out;
  }

private:
  FILE* file_ = nullptr;
  char* data_ = nullptr;
  std::size_t size_ = 0;
};

} // namespace

WrenchHullFacets computeWrenchHull(const WrenchMatrix& points, const std::string& options)
{
  WrenchHullFacets out;
  if (points.cols() < 7)
  {
    out.reason = "qhull: fewer than 7 points in 6-D";
    return out;
  }
  if (!points.allFinite())
  {
    out.reason = "qhull: non-finite wrench";
    return out;
  }
  std::vector<coordT> coords(points.data(), points.data() + points.size());
  MessageBuffer messages;
  FILE* err = messages.file() ? messages.file() : stderr;
  qhT qhStorage;
  qhT* qh = &qhStorage;
  qh_zero(qh, err);
  std::string command = options.empty() ? "qhull" : "qhull " + options;
  const int exitcode = qh_new_qhull(
    qh, 6, static_cast<int>(points.cols()), coords.data(), False, command.data(), nullptr, err);
  if (exitcode == 0)
  {
    std::vector<facetT*> facets;
    facetT* facet;
    FORALLfacets
    {
      if (!facet->normal)
        continue;
      facets.push_back(facet);
    }
    out.normals.resize(6, static_cast<Eigen::Index>(facets.size()));
    out.offsets.resize(static_cast<Eigen::Index>(facets.size()));
    for (std::size_t f = 0; f < facets.size(); ++f)
    {
      for (int d = 0; d < 6; ++d)
        out.normals(d, static_cast<Eigen::Index>(f)) = facets[f]->normal[d];
      out.offsets[static_cast<Eigen::Index>(f)] = facets[f]->offset;
    }
    out.vertices = qh->num_vertices;
    out.ok = true;
  }
  else
  {
    const std::string text = messages.firstLines(2);
    out.reason = "qhull error " + std::to_string(exitcode) + (text.empty() ? "" : ": " + text);
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return out;
}

UnionHullResult unionHullTest(const WrenchMatrix& primitives, double tolerance)
{
  UnionHullResult r;
  r.reason = flatWrenchSetReason(primitives);
  if (!r.reason.empty())
    return r;
  const WrenchHullFacets hull = computeWrenchHull(primitives);
  if (!hull.ok)
  {
    r.reason = "not force closure: " + hull.reason;
    return r;
  }
  r.facets = static_cast<int>(hull.offsets.size());
  // Origin inside <=> every offset < 0; its distance to facet f is -offset_f.
  const double minDistance = hull.offsets.size() ? (-hull.offsets).minCoeff() : 0.0;
  if (minDistance > tolerance)
  {
    r.forceClosure = true;
    r.epsilon = minDistance;
  }
  else
  {
    r.reason = "not force closure: the origin is not strictly inside the hull of the primitive "
               "wrenches (signed distance " +
      formatNumber(minDistance, 6) + ")";
  }
  return r;
}

WrenchMatrix combinationWrenches(const WrenchMatrix& W, int k, std::size_t maxPoints)
{
  if (k < 1 || W.cols() == 0 || W.cols() % k != 0)
    throw InvalidArgument("combination hull: primitive wrench count is not a multiple of k");
  const Eigen::Index n = W.cols() / k;
  std::size_t count = 1;
  for (Eigen::Index i = 0; i < n; ++i)
  {
    if (count > maxPoints / static_cast<std::size_t>(k + 1) + 1)
      throw InvalidArgument("combination hull: more than " + std::to_string(maxPoints) + " points");
    count *= static_cast<std::size_t>(k + 1);
  }
  if (count > maxPoints)
    throw InvalidArgument(
      "combination hull: " + std::to_string(count) + " points > " + std::to_string(maxPoints));
  WrenchMatrix points(6, static_cast<Eigen::Index>(count));
  // Mixed-radix counter: digit i in 0..k, 0 = no force at contact i, d = edge d-1.
  std::vector<int> digit(static_cast<std::size_t>(n), 0);
  for (std::size_t p = 0; p < count; ++p)
  {
    Wrench w = Wrench::Zero();
    for (Eigen::Index i = 0; i < n; ++i)
    {
      const int d = digit[static_cast<std::size_t>(i)];
      if (d > 0)
        w += W.col(i * k + d - 1);
    }
    points.col(static_cast<Eigen::Index>(p)) = w;
    for (Eigen::Index i = 0; i < n; ++i)
    {
      int& d = digit[static_cast<std::size_t>(i)];
      if (++d <= k)
        break;
      d = 0;
    }
  }
  return points;
}

CombinationHullResult combinationHullTest(const WrenchMatrix& W, int k, double f_max,
  const Wrench& target, std::size_t maxPoints, double tolerance)
{
  if (!(f_max > 0.0))
    throw InvalidArgument("combination hull: f_max must be > 0");
  CombinationHullResult r;
  WrenchMatrix points;
  try
  {
    points = combinationWrenches(W, k, maxPoints);
  }
  catch (const InvalidArgument& e)
  {
    r.reason = std::string("combination hull not evaluated: ") + e.what();
    return r;
  }
  r.points = static_cast<std::size_t>(points.cols());
  const int rank = wrenchRank(W);
  if (rank < 6)
  {
    r.evaluated = true;
    r.reason =
      "the contacts' wrench set is flat (rank " + std::to_string(rank) + " of 6): no interior";
    return r;
  }
  const WrenchHullFacets hull = computeWrenchHull(points);
  if (!hull.ok)
  {
    r.reason = "combination hull not evaluated: " + hull.reason;
    return r;
  }
  r.evaluated = true;
  r.facets = static_cast<int>(hull.offsets.size());
  const Wrench t = target / f_max;
  // distance of t inside facet f: -(normal_f . t + offset_f)
  r.margin = (-(hull.normals.transpose() * t + hull.offsets)).minCoeff();
  if (r.margin > tolerance)
  {
    r.holds = true;
  }
  else
  {
    r.reason = r.margin < -tolerance
      ? "holding wrench outside the combination hull (distance " + formatNumber(-r.margin, 6) + ")"
      : "holding wrench on the boundary of the combination hull";
  }
  return r;
}

} // namespace graspbox
