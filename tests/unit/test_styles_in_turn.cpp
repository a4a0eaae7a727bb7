// Styles in turn (SearchRequest::StyleOrder::InTurn, docs/search.md): every style kept by eq. (1)
// is searched, best first, each with its share of the budgets; the paper's single style (Best)
// stays selectable. The hands are the built-in one with one style changed in code.
#include "BoundedRequests.h"
#include "TestSupport.h"
#include "closure/ClosureTest.h"
#include "planner/GraspPlanner.h"
#include "search/MissReport.h"
#include "planner/Workspace.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <memory>
#include <nlohmann/json.hpp>

using namespace graspbox;

namespace
{

/// The built-in scene with the paper's cellular phone: eq. (1) keeps 221, 228 and 229, 221 best.
Workspace phoneWorkspace()
{
  return test::builtInSceneWith("cellular_phone.object.yaml");
}

GraspStyle& styleOf(HandDescription& hand, int id)
{
  for (GraspStyle& s : hand.styles)
    if (s.id == id)
      return s;
  throw std::runtime_error("no style " + std::to_string(id));
}

/// The workspace with a copy of its hand changed by `edit`.
template<class Edit>
Workspace withHand(Workspace ws, Edit edit)
{
  auto hand = std::make_shared<HandDescription>(*ws.hand);
  edit(*hand);
  ws.hand = hand;
  return ws;
}

PlanRequest request(SearchRequest::StyleOrder order)
{
  PlanRequest r = test::testPlanRequest();
  r.search.styleOrder = order;
  // The paper's palm poses only: on this phone 228 and 229 then have none, which the cases use.
  r.search.palmCandidates = SearchRequest::PalmCandidates::Paper;
  return r;
}

} // namespace

TEST(StylesInTurn, TheNextStyleIsSearchedWhenTheBestHasNoReachablePalmPose)
{
  // Style 221's GRC moved 3 m in front of the palm: its edges, so eq. (1) and its rank, are
  // unchanged, but no palm pose that puts it on the phone is within the arm's reach. Style 900 is
  // the original 221 with 5 % longer GRC edges: kept, ranked after 221 (more slack), reachable.
  // (228 and 229 have no usable palm pose on this phone.)
  const Workspace ws = withHand(phoneWorkspace(),
    [](HandDescription& h)
    {
      GraspStyle copy = styleOf(h, 221);
      copy.id = 900;
      copy.grc.edges *= 1.05;
      h.styles.push_back(copy);
      styleOf(h, 221).grc.position += 3.0 * Eigen::Vector3d::UnitX();
    });
  const PlanResult best = test::planGraspBounded(ws, request(SearchRequest::StyleOrder::Best));
  ASSERT_EQ(best.search.selection.verdicts[best.search.selection.selected].styleId, 221);
  EXPECT_FALSE(best.search.found());
  EXPECT_EQ(best.search.status, SearchStatus::NoPalmPose);
  ASSERT_EQ(best.search.attempts.size(), 1u);
  // Its reason names the style whose palm poses all failed.
  EXPECT_EQ(best.search.reason.rfind("style 221: ", 0), 0u) << best.search.reason;

  const PlanResult turn = test::planGraspBounded(ws, request(SearchRequest::StyleOrder::InTurn));
  std::string tried;
  for (const StyleAttempt& a : turn.search.attempts)
    tried += " " + std::to_string(a.styleId) + ": " + a.reason + ";";
  ASSERT_TRUE(turn.search.found()) << turn.search.reason << " (tried" << tried << ")";
  EXPECT_EQ(turn.search.reason, ""); // found: nothing to explain
  ASSERT_GE(turn.search.attempts.size(), 2u);
  EXPECT_EQ(turn.search.attempts[0].styleId, 221);
  EXPECT_EQ(turn.search.attempts[0].status, SearchStatus::NoPalmPose);
  EXPECT_EQ(turn.search.attempts[0].usableCandidates, 0);
  EXPECT_EQ(turn.search.attempts[0].samples, 0);
  const Grasp& g = turn.search.grasps.front();
  EXPECT_EQ(g.styleId, 900);
  EXPECT_EQ(turn.search.styleId, g.styleId);
  // The order is eq. (1)'s ranking.
  const StyleSelection& sel = turn.search.selection;
  for (std::size_t k = 0; k < turn.search.attempts.size(); ++k)
    EXPECT_EQ(turn.search.attempts[k].styleId, sel.verdicts[sel.ranking[k]].styleId);
  // The grasp's candidate is one of its style's.
  EXPECT_EQ(turn.search.palmCandidates[g.candidate].styleId, g.styleId);
}

TEST(StylesInTurn, EachStyleWithAPalmPoseGetsAnEqualShareOfWhatIsLeft)
{
  // A second copy of style 221 (id 900, the same GRC and fingers, so the same score; the tie goes
  // to the lower id), in the paper's pipeline where 221 finds nothing in a few samples on this
  // phone. 228 and 229 have no usable palm pose here, so they take no share.
  const Workspace ws = withHand(phoneWorkspace(),
    [](HandDescription& h)
    {
      GraspStyle copy = styleOf(h, 221);
      copy.id = 900;
      copy.name = "copy of 221";
      h.styles.push_back(copy);
    });
  PlanRequest req = request(SearchRequest::StyleOrder::InTurn);
  req.search.prefilter = SearchRequest::Prefilter::Ellipsoid;
  req.search.maxSamples = 31;
  req.search.samplesPerCandidate = 3;
  const PlanResult r = test::planGraspBounded(ws, req);
  ASSERT_FALSE(r.search.found()) << "the case needs a search that finds nothing";
  const auto& at = r.search.attempts;
  ASSERT_EQ(at.size(), 4u);
  EXPECT_EQ(at[0].styleId, 221);
  EXPECT_EQ(at[1].styleId, 900);
  int sampled = 0;
  for (const StyleAttempt& a : at)
    sampled += a.usableCandidates > 0 ? 1 : 0;
  ASSERT_EQ(sampled, 2) << "221 and its copy are sampled, 228 and 229 have no palm pose";
  // By hand, the rule of docs/search.md: four styles to go, so 221 may draw ceil(31 / 4) = 8,
  // at most 3 per usable candidate; its copy ceil(left / 3); 228 and 229 draw nothing; what is
  // left then goes back to those their share cut short (a cap not reached), in order.
  const int U = at[0].usableCandidates, cap = 3 * U;
  ASSERT_EQ(at[1].usableCandidates, U);
  int left = 31;
  int budget[2], drawn[2];
  budget[0] = (left + 3) / 4;
  drawn[0] = std::min(budget[0], cap);
  left -= drawn[0];
  budget[1] = (left + 2) / 3;
  drawn[1] = std::min(budget[1], cap);
  left -= drawn[1];
  const bool cut[2] = { drawn[0] == budget[0] && drawn[0] < cap,
    drawn[1] == budget[1] && drawn[1] < cap };
  int m = (cut[0] ? 1 : 0) + (cut[1] ? 1 : 0);
  for (int k = 0; k < 2; ++k)
    if (cut[k] && left > 0)
    {
      const int share = (left + m - 1) / m--;
      budget[k] += share;
      const int more = std::min(share, cap - drawn[k]);
      drawn[k] += more;
      left -= more;
    }
  for (int k = 0; k < 2; ++k)
  {
    EXPECT_EQ(at[k].sampleBudget, budget[k]) << "style " << at[k].styleId;
    EXPECT_EQ(at[k].samples, drawn[k]) << "style " << at[k].styleId;
  }
  EXPECT_EQ(r.search.samples, drawn[0] + drawn[1]);
  EXPECT_EQ(at[2].samples + at[3].samples, 0);
}

TEST(StylesInTurn, TheFirstStyleSearchesAsItWouldAlone)
{
  // Style k draws from its own generator (the seed's for the first): on the phone, 221 finds its
  // grasp within its share, the very grasp of the paper's single-style search.
  const Workspace ws = phoneWorkspace();
  for (std::uint64_t seed = 1; seed <= 3; ++seed)
  {
    PlanRequest a = request(SearchRequest::StyleOrder::Best),
                b = request(SearchRequest::StyleOrder::InTurn);
    a.search.seed = b.search.seed = seed;
    const PlanResult alone = test::planGraspBounded(ws, a);
    const PlanResult turn = test::planGraspBounded(ws, b);
    ASSERT_TRUE(alone.search.found() && turn.search.found()) << "seed " << seed;
    const Grasp &ga = alone.search.grasps.front(), &gb = turn.search.grasps.front();
    EXPECT_EQ(gb.styleId, ga.styleId);
    EXPECT_EQ(gb.sample, ga.sample);
    EXPECT_EQ(gb.q, ga.q);
    EXPECT_TRUE(gb.palmPose.isApprox(ga.palmPose, 0.0));
  }
}

TEST(StylesInTurn, AForcedStyleIsTheOnlyOneSearchedAndTheJsonSaysWhatEachStyleDid)
{
  const Workspace ws = phoneWorkspace();
  PlanRequest req = request(SearchRequest::StyleOrder::InTurn);
  req.search.style = 228;
  const PlanResult forced = test::planGraspBounded(ws, req);
  ASSERT_EQ(forced.search.attempts.size(), 1u);
  EXPECT_EQ(forced.search.attempts[0].styleId, 228);

  const PlanResult turn = test::planGraspBounded(ws, request(SearchRequest::StyleOrder::InTurn));
  const nlohmann::json j = nlohmann::json::parse(planResultToJson(ws, turn, false));
  EXPECT_EQ(j.at("style_order"), "in_turn");
  int withOutcome = 0;
  for (const auto& s : j.at("styles"))
  {
    if (s.at("outcome").is_null())
      continue;
    ++withOutcome;
    const StyleAttempt& a = turn.search.attempts[s.at("outcome").at("order").get<int>()];
    EXPECT_EQ(s.at("id").get<int>(), a.styleId);
    EXPECT_EQ(s.at("outcome").at("status"), statusName(a.status));
    EXPECT_EQ(s.at("outcome").at("samples").get<int>(), a.samples);
    EXPECT_FALSE(s.at("outcome").at("reason").get<std::string>().empty());
  }
  EXPECT_EQ(withOutcome, static_cast<int>(turn.search.attempts.size()));
}

TEST(ClosureDefaults, AStylesHandFileValuesApplyUnlessTheRequestSetsThem)
{
  // Style 221 with its own mu, the hand with an f_max for every style (docs/hand-file.md).
  const Workspace ws = withHand(phoneWorkspace(),
    [](HandDescription& h)
    {
      styleOf(h, 221).closure.mu = 0.9;
      h.closure.fMax = 7.0;
    });
  PlanRequest req = request(SearchRequest::StyleOrder::Best);
  const PlanResult a = test::planGraspBounded(ws, req);
  ASSERT_TRUE(a.search.found());
  EXPECT_EQ(a.search.grasps.front().mu, 0.9);
  EXPECT_EQ(a.search.grasps.front().fMax, 7.0);
  EXPECT_EQ(a.search.grasps.front().k, ClosureParameters().k); // not set anywhere: the library's
  // The verdict is the one of those parameters, re-checked by qhull's union hull.
  ClosureParameters p;
  p.mu = 0.9;
  p.f_max = 7.0;
  p.mass = ws.object->mass;
  p.centerOfMass = a.search.centerOfMass;
  p.rho = a.search.rho;
  p.forceClosureTest = ClosureParameters::ForceClosureTest::UnionHull;
  const ClosureReport check = evaluateClosure(a.search.grasps.front().contacts, p);
  EXPECT_TRUE(check.closed);
  EXPECT_NEAR(check.epsilon, a.search.grasps.front().closure.epsilon, 1e-9);
  // A value the request sets on purpose wins.
  req.search.closure.mu = 0.6;
  req.search.closureGiven.mu = true;
  const PlanResult b = test::planGraspBounded(ws, req);
  ASSERT_TRUE(b.search.found());
  EXPECT_EQ(b.search.grasps.front().mu, 0.6);
  EXPECT_EQ(b.search.grasps.front().fMax, 7.0);
}

TEST(StylesInTurn, WithNoStyleKeptTheWhyNamesTheClosestGrcMissAndTheStylesTooWeak)
{
  // The built-in hand's m_max (hand.yaml): 213 and 214 0.3 kg, 217 0.2, 221 0.5, 228 1, 229 3.
  // The vase at 4 kg: every style is too weak and there is no GRC miss to name.
  WorkspaceRequest wr;
  wr.mass = 4.0;
  const Workspace heavy = loadWorkspace(wr);
  const PlanResult h = test::planGraspBounded(heavy, test::testPlanRequest());
  ASSERT_EQ(h.search.status, SearchStatus::NoStyle);
  // The result carries the sentence itself (SearchResult::reason), as the plan JSON's "why" does.
  EXPECT_EQ(h.search.reason,
    "no style fits: the object's mass exceeds the m_max of styles 213, 214, 217, 221, 228, 229");
  // The mustard bottle (0.603 kg) on the table: the four light styles too weak, and of the two
  // power styles 229's GRC comes closest (min b -0.0259 m against 228's -0.0277 m): named, not the
  // first style of the file.
  GRASPBOX_REQUIRE_SHARED(shared);
  wr.mass.reset();
  wr.objectFile = shared + "/models/objects/ycb/ycb/mustard_bottle.urdf";
  const Workspace ws = loadWorkspace(wr);
  const PlanResult r = test::planGraspBounded(ws, test::testPlanRequest());
  ASSERT_EQ(r.search.status, SearchStatus::NoStyle);
  const std::string why = r.search.reason;
  EXPECT_EQ(
    why.rfind(
      "no style fits: style 229 GRC does not contain any OCP (closest: OCP 0, min b = -0.02", 0),
    0u)
    << why;
  EXPECT_NE(why.find("; the object's mass exceeds the m_max of styles 213, 214, 217, 221"),
    std::string::npos)
    << why;
}
