#include "search/GraspSearch.h"

#include "collision/CollisionWorld.h"
#include "geometry/ConvexHull.h"
#include "geometry/ObjectSplitter.h"
#include "search/MissReport.h"
#include "search/SearchTracer.h"
#include "search/StyleSearch.h"
#include "util/Error.h"
#include "util/Log.h"

#include <algorithm>

namespace graspbox
{

namespace
{

void validate(const SearchProblem& problem, const SearchRequest& request)
{
  if (!problem.robot || !problem.hand || !problem.object || !problem.collision)
    throw InvalidArgument(
      "grasp search: robot, hand description, object and collision model are required");
  if (request.maxSamples < 1 || request.samplesPerCandidate < 1 || request.count < 1 ||
    request.fingerTries < 1)
    throw InvalidArgument("grasp search: sample budgets and count must be >= 1");
  if (!(request.contactTolerance > 0.0) || !(request.fingerOffsetRange >= 0.0))
    throw InvalidArgument("grasp search: contact tolerance must be > 0 and offset ranges >= 0");
  if (problem.start.size() != problem.robot->dof())
    throw InvalidArgument("grasp search: start posture has the wrong size");
  if (!(problem.object->mass > 0.0))
    throw InvalidArgument("grasp search: the object's mass must be > 0 kg");
  if (problem.collision->hasObject() && problem.ocps.empty())
    throw InvalidArgument(
      "grasp search: a collision model with the object needs the OCPs it was prepared with");
}

/// OCPs and the solid's centre of mass and radius rho (world frame).
void prepareObject(const SearchProblem& problem, SearchResult& res)
{
  StageTimer timer(res.timing.ocpMs);
  const ObjectModel& object = *problem.object;
  res.ocps = problem.ocps.empty() ? objectOcps(object) : problem.ocps;
  const Mesh worldMesh = object.mesh.transformed(object.pose);
  res.centerOfMass = computeMassProperties(worldMesh).centerOfMass;
  for (const auto& v : worldMesh.vertices)
    res.rho = std::max(res.rho, (v - res.centerOfMass).norm());
}

/// Style selection (eq. 1); returns the verdict indices to search, in order.
std::vector<int> selectStyles(
  const SearchProblem& problem, const SearchRequest& request, SearchResult& res)
{
  StageTimer timer(res.timing.styleMs);
  res.selection = selectStyle(*problem.hand, res.ocps, problem.object->mass, request.style);
  for (const StyleVerdict& v : res.selection.verdicts)
    if (!v.kept)
      ++res.rejections.style;
  if (res.selection.selected < 0)
    return {};
  if (request.style || request.styleOrder == SearchRequest::StyleOrder::Best)
    return { res.selection.selected };
  return res.selection.ranking;
}

/// The problem's collision model with the object, whose convex model serves the search's
/// distance queries: the convex hull of each OCP region's surface (the real mesh is used once a
/// finger reaches a hull). The problem's own when it holds the object already.
std::shared_ptr<const CollisionModel> modelWithObject(
  const SearchProblem& problem, const SearchRequest& request, SearchResult& res)
{
  if (problem.collision->hasObject())
    return problem.collision;
  StageTimer timer(res.timing.objectWorldMs);
  return searchCollisionModel(
    *problem.collision, *problem.object, res.ocps, request.useConvexPieces);
}

/// The generator of the k-th style searched: the seed's own for the first, so that its search is
/// the same as when it is searched alone.
Random styleGenerator(std::uint64_t seed, int k)
{
  return Random(k == 0 ? seed : seed ^ (0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(k)));
}

/// With `left` styles still to sample, the next gets an equal part of what is left of the budgets.
StyleShare shareOf(
  int left, const SearchRequest& request, const SearchResult& res, SearchClock::time_point start)
{
  StyleShare share;
  share.samples = (std::max(0, request.maxSamples - res.samples) + left - 1) / left;
  const double elapsed = msSince(start);
  share.deadlineMs = elapsed + std::max(0.0, request.timeBudgetMs - elapsed) / left;
  return share;
}

/// Enough grasps, the sample or time budget used up, or cancelled.
bool searchOver(
  const SearchRequest& request, const SearchResult& res, SearchClock::time_point start)
{
  const bool cancelled = std::any_of(
    res.attempts.begin(), res.attempts.end(), [](const StyleAttempt& a) { return a.cancelled; });
  return static_cast<int>(res.grasps.size()) >= request.count ||
    res.samples >= request.maxSamples || msSince(start) > request.timeBudgetMs || cancelled;
}

/// The search's status from its styles' (the first reason that applies: found, timeout, no palm
/// pose for every style, budget exhausted).
SearchStatus overallStatus(const SearchResult& res)
{
  if (!res.grasps.empty())
    return SearchStatus::Found;
  const auto any = [&](SearchStatus s)
  {
    return std::any_of(res.attempts.begin(), res.attempts.end(),
      [s](const StyleAttempt& a) { return a.status == s; });
  };
  if (any(SearchStatus::Timeout))
    return SearchStatus::Timeout;
  if (!any(SearchStatus::BudgetExhausted))
    return SearchStatus::NoPalmPose;
  return SearchStatus::BudgetExhausted;
}

} // namespace

const char* stageName(SearchStage stage)
{
  switch (stage)
  {
    case SearchStage::Style:
      return "style";
    case SearchStage::PalmPose:
      return "palm_pose";
    case SearchStage::PalmSample:
      return "palm_sample";
    case SearchStage::Finger:
      return "finger";
    case SearchStage::Collision:
      return "collision";
    case SearchStage::Ellipsoid:
      return "ellipsoid";
    case SearchStage::FinalTest:
      return "final_test";
    case SearchStage::Found:
      return "found";
  }
  return "?";
}

const char* statusName(SearchStatus status)
{
  switch (status)
  {
    case SearchStatus::Found:
      return "found";
    case SearchStatus::NoStyle:
      return "no_style";
    case SearchStatus::NoPalmPose:
      return "no_palm_pose";
    case SearchStatus::BudgetExhausted:
      return "budget_exhausted";
    case SearchStatus::Timeout:
      return "timeout";
  }
  return "?";
}

int approachableFaces(const std::vector<ObjectConvexPolygon>& ocps)
{
  int n = 0;
  for (const ObjectConvexPolygon& o : ocps)
    for (bool touching : o.faceTouchesOther)
      n += touching ? 0 : 1;
  return n;
}

std::vector<ObjectConvexPolygon> objectOcps(const ObjectModel& object)
{
  if (!object.splitPlanes.empty())
    return splitByPlanes(object.mesh, object.splitPlanes);
  std::vector<ObjectConvexPolygon> split = splitAutomatically(object.mesh);
  // Pieces that touch each other on most faces leave the palm less to approach than the whole
  // object's one box with its six faces: keep the box then.
  if (split.size() > 1 && approachableFaces(split) < 6)
  {
    log::info("automatic split of " +
      (object.name.empty() ? std::string("the object") : object.name) + " into " +
      std::to_string(split.size()) + " OCPs leaves " + std::to_string(approachableFaces(split)) +
      " approachable faces, fewer than one box's 6: "
      "one OCP is used");
    return { computeOcp(object.mesh) };
  }
  return split;
}

namespace
{
/// Whether the hulls of objectConvexPieces enclose the whole mesh: one hull per OCP (none left
/// out as flat) and the OCPs' triangles covering every triangle of the mesh.
bool piecesEncloseMesh(
  const ObjectModel& object, const std::vector<ObjectConvexPolygon>& ocps, std::size_t pieces)
{
  if (pieces != ocps.size())
    return false;
  std::vector<char> covered(object.mesh.triangles.size(), 0);
  for (const ObjectConvexPolygon& o : ocps)
    for (int t : o.triangles)
      covered[t] = 1;
  return std::all_of(covered.begin(), covered.end(), [](char c) { return c != 0; });
}
} // namespace

std::shared_ptr<CollisionModel> searchCollisionModel(const CollisionModel& robotModel,
  const ObjectModel& object, const std::vector<ObjectConvexPolygon>& ocps, bool useConvexPieces)
{
  auto model = std::make_shared<CollisionModel>(robotModel);
  const std::vector<Mesh> pieces =
    useConvexPieces ? objectConvexPieces(object, ocps) : std::vector<Mesh>{};
  model->setObject(
    object.mesh, pieces, object.pose, piecesEncloseMesh(object, ocps, pieces.size()));
  return model;
}

std::vector<Mesh> objectConvexPieces(
  const ObjectModel& object, const std::vector<ObjectConvexPolygon>& ocps)
{
  std::vector<Mesh> pieces;
  for (const ObjectConvexPolygon& o : ocps)
  {
    // Each vertex of the region once (a mesh vertex is shared by about six triangles): the same
    // hull from a sixth of the points.
    std::vector<Eigen::Vector3d> pts;
    std::vector<char> seen(object.mesh.vertices.size(), 0);
    for (int t : o.triangles)
      for (int i = 0; i < 3; ++i)
      {
        const int v = object.mesh.triangles[t][i];
        if (!seen[v])
        {
          seen[v] = 1;
          pts.push_back(object.mesh.vertices[v]);
        }
      }
    try
    {
      pieces.push_back(convexHull(pts));
    }
    catch (const Error& e)
    {
      log::info(std::string("convex piece skipped: ") + e.what());
    }
  }
  return pieces;
}

SearchResult searchGrasp(const SearchProblem& problem, const SearchRequest& request)
{
  const SearchClock::time_point t0 = SearchClock::now();
  validate(problem, request);
  SearchResult res;
  res.ellipsoidPrefilter =
    request.prefilter == SearchRequest::Prefilter::Ellipsoid && !request.finalTestEveryCandidate;
  SearchTracer tracer(request.trace, t0);
  Random rng(request.seed);
  prepareObject(problem, res);
  const std::vector<int> order = selectStyles(problem, request, res);
  if (order.empty())
  {
    res.status = SearchStatus::NoStyle;
    tracer.emit(SearchStage::Style, false, "no grasp style fits the object");
    res.reason = whyNoGrasp(res);
    res.timing.totalMs = msSince(t0);
    return res;
  }
  res.styleId = res.selection.verdicts[order.front()].styleId;
  const std::shared_ptr<const CollisionModel> collision = modelWithObject(problem, request, res);
  // The distance BVHs of the hand and the object, built on a second core while the first style's
  // palm poses are solved (a cold plan's largest single cost; nothing else changes).
  collision->prebuildDistanceGeometry(problem.hand->handLinks(*problem.robot));
  StyleSearch search(problem, collision, request, tracer, t0);
  const int n = static_cast<int>(order.size());
  std::vector<Random> rngs;
  // Each style in turn, its palm poses computed when it is reached.
  for (int k = 0; k < n && !searchOver(request, res, t0); ++k)
  {
    rngs.push_back(styleGenerator(request.seed, k));
    res.attempts.push_back(search.prepare(res.selection.verdicts[order[k]], rngs[k], res));
    if (res.attempts[k].usableCandidates > 0)
      search.sample(res.attempts[k], shareOf(n - k, request, res, t0), rngs[k], res);
  }
  // What is left goes back to the styles their share cut short.
  int cut = static_cast<int>(std::count_if(
    res.attempts.begin(), res.attempts.end(), [](const StyleAttempt& a) { return a.cutByShare; }));
  for (std::size_t k = 0; k < res.attempts.size() && !searchOver(request, res, t0); ++k)
    if (res.attempts[k].cutByShare)
      search.sample(res.attempts[k], shareOf(cut--, request, res, t0), rngs[k], res);
  std::stable_sort(res.grasps.begin(), res.grasps.end(),
    [](const Grasp& a, const Grasp& b) { return a.closure.epsilon > b.closure.epsilon; });
  if (!res.grasps.empty())
    res.styleId = res.grasps.front().styleId;
  res.status = overallStatus(res);
  res.reason = whyNoGrasp(res);
  res.timing.totalMs = msSince(t0);
  return res;
}

} // namespace graspbox
