#pragma once
// Algorithm 1 for one grasp style on its best OCP: the nominal palm poses (Fig. 5), then palm
// samples (search/PalmSampler) in candidate order, fingers closed to contact
// (search/FingerPlacer), the whole robot's collision check, the ellipsoid test (eq. 3) and the
// final test (eq. 4-5), within the style's share of the search's budgets.
#include "collision/CollisionWorld.h"
#include "search/GraspSearch.h"
#include "search/SearchTracer.h"

namespace graspbox
{

/// The part of the search's budgets one style may use.
struct StyleShare
{
  int samples = 0;         ///< palm samples
  double deadlineMs = 0.0; ///< since the search started
};

/// The closure parameters the search tests a style's grasps with: the request's, with the style's
/// contact model and gamma (the request's when it names them, else the hand file's) and the hand
/// file's closure defaults for every field the request did not set on purpose. Mass, centre of
/// mass and rho are left for the caller.
ClosureParameters styleClosureParameters(
  const HandDescription& hand, const GraspStyle& style, const SearchRequest& request);

class StyleSearch
{
public:
  /// `res` must hold the OCPs, centre of mass and rho of the object (searchGrasp's first stages);
  /// `collision` the object with its convex pieces. Every stage queries it through the search's
  /// own CollisionWorld (the robot's state of the moment).
  StyleSearch(const SearchProblem& problem, std::shared_ptr<const CollisionModel> collision,
    const SearchRequest& request, SearchTracer& tracer, SearchClock::time_point start);

  /// The style's nominal palm poses (Fig. 5), appended to res.palmCandidates; the attempt says
  /// how many are usable (status NoPalmPose until sample() runs).
  StyleAttempt prepare(const StyleVerdict& verdict, Random& rng, SearchResult& res);

  /// Algorithm 1 over the attempt's usable candidates within `share`: appends grasps, rejections
  /// and stage times to `res` (res.samples counts on over the styles) and sets the attempt's
  /// status, samples and reason.
  void sample(StyleAttempt& attempt, const StyleShare& share, Random& rng, SearchResult& res);

private:
  struct Sampling; // the per-style state of the sampling loop
  /// Nominal candidates of the style appended to res.palmCandidates; returns the usable count.
  int placeCandidates(
    const GraspStyle& style, int ocpIndex, bool atEnd, Random& rng, SearchResult& res);
  SearchStatus samplingLoop(
    Sampling& s, StyleAttempt& a, const StyleShare& share, Random& rng, SearchResult& res);
  /// One palm sample from candidate `ci`; true when it gave a grasp.
  bool trySample(Sampling& s, int ci, const Eigen::Vector3d& half, Random& rng, SearchResult& res);
  bool collisionFree(Sampling& s, const Eigen::VectorXd& q, const std::vector<Contact>& contacts,
    const Eigen::Vector3d& dpp, EventSite site, SearchResult& res);
  /// The ellipsoid test then the final test; true when the grasp passes.
  bool closureHolds(Sampling& s, const Eigen::VectorXd& q, const std::vector<Contact>& contacts,
    const Eigen::Vector3d& dpp, EventSite site, ClosureReport& closure, SearchResult& res);

  const SearchProblem& problem_;
  CollisionWorld world_;
  const SearchRequest& request_;
  SearchTracer& tracer_;
  SearchClock::time_point start_;
};

} // namespace graspbox
