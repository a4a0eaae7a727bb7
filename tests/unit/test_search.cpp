// The grasp search (Algorithm 1) on the built-in scene and on small cases built in code.
#include "BoundedRequests.h"
#include "TestSupport.h"
#include "closure/ClosureTest.h"
#include "collision/CollisionWorld.h"
#include "geometry/ObjectSplitter.h"
#include "hand/StyleSelection.h"
#include "model/Kinematics.h"
#include "planner/GraspPlanner.h"
#include "planner/Workspace.h"
#include "util/Error.h"

#include <cmath>
#include <cstdlib>
#include <gtest/gtest.h>

using namespace graspbox;

using graspbox::test::defaultWorkspace;

TEST(NominalPalmPose, PalmClearsTheObjectAtTheNominalPose)
{
  const Workspace ws = defaultWorkspace();
  const PlanResult r = test::planWithSamples(ws, 1);
  ASSERT_FALSE(r.search.palmCandidates.empty());
  auto world = makeCollisionWorld(ws);
  for (const PalmCandidate& c : r.search.palmCandidates)
  {
    if (!c.ikSolved)
      continue;
    world->setJointValues(c.q);
    DistanceRequest dr;
    dr.useConvexPieces = false;
    const DistanceResult d = world->linkObjectDistance(ws.hand->palmLinkIndex, dr);
    std::cerr << "face " << c.face << " rot " << c.rotation << " palm-object " << d.distance
              << "\n";
    EXPECT_GT(d.distance, 0.0);
  }
}

TEST(StyleSelection, PaperObjectsSelectThePapersStyles)
{
  // Sec. VI: vase region B (0.22, 0.067, 0.067) -> 229, cellular phone -> 221, shaver -> 229.
  const Workspace ws = defaultWorkspace();
  const std::pair<const char*, int> cases[] = { { "objects/vase.object.yaml", 229 },
    { "objects/cellular_phone.object.yaml", 221 }, { "objects/shaver.object.yaml", 229 } };
  for (const auto& [file, id] : cases)
  {
    WorkspaceRequest wr;
    wr.objectFile = test::resources() + "/" + file;
    const Workspace w = loadWorkspace(wr);
    const std::vector<ObjectConvexPolygon> ocps = w.object->splitPlanes.empty()
      ? splitAutomatically(w.object->mesh)
      : splitByPlanes(w.object->mesh, w.object->splitPlanes);
    const StyleSelection sel = selectStyle(*w.hand, ocps, w.object->mass);
    ASSERT_GE(sel.selected, 0) << file;
    EXPECT_EQ(sel.verdicts[sel.selected].styleId, id) << file;
    EXPECT_EQ(sel.verdicts.size(), w.hand->styles.size());
    for (const StyleVerdict& v : sel.verdicts)
      EXPECT_FALSE(v.reason.empty()) << file << " style " << v.styleId;
  }
}

TEST(StyleSelection, FingertipStyleComparesOnlyItsApproachFace)
{
  const Workspace ws = defaultWorkspace();
  const GraspStyle& s221 = *ws.hand->style(221); // e_r (0.3, 0.06, 0.03), d_r normal to (0.3, 0.06)
  ObjectConvexPolygon thin;
  thin.e_o = Eigen::Vector3d(0.2, 0.05, 0.04); // thicker than the GRC's 0.03 depth: still fits
  const StyleFit f = fitStyle(s221, thin, 0);
  ASSERT_EQ(f.b.size(), 2);
  EXPECT_NEAR(f.b[0], 0.1, 1e-12);
  EXPECT_NEAR(f.b[1], 0.01, 1e-12);
  EXPECT_TRUE(f.fits);
  const GraspStyle& s228 = *ws.hand->style(228); // enveloping: all three, (0.3, 0.1, 0.03)
  const StyleFit g = fitStyle(s228, thin, 0);
  ASSERT_EQ(g.b.size(), 3);
  EXPECT_NEAR(g.b[2], 0.03 - 0.04, 1e-12);
  EXPECT_FALSE(g.fits);
}

TEST(StyleSelection, HeavyObjectRejectsEveryStyleByMass)
{
  const Workspace ws = defaultWorkspace();
  ObjectConvexPolygon small;
  small.e_o = Eigen::Vector3d(0.05, 0.02, 0.01);
  const StyleSelection sel = selectStyle(*ws.hand, { small }, 100.0);
  EXPECT_EQ(sel.selected, -1);
  for (const StyleVerdict& v : sel.verdicts)
    EXPECT_NE(v.reason.find("m_max"), std::string::npos) << v.reason;
  EXPECT_THROW(selectStyle(*ws.hand, { small }, 0.0), InvalidArgument);
  EXPECT_THROW(selectStyle(*ws.hand, { small }, 0.1, 999), InvalidArgument);
}

TEST(StyleSelection, WhenNoStyleFitsAFingertipStyleHoldsTheEndOfADeepOcp)
{
  // The floating Allegro's styles (resources/robots/allegro/allegro_floating.hand.yaml): 229
  // enveloping (0.10, 0.30, 0.12); 221 approach face (0.25, 0.09), m_max 1 kg; 213 approach face
  // (0.25, 0.10), m_max 0.5 kg. The YCB cracker box, 0.214 x 0.164 x 0.072 m and 0.411 kg, fits
  // none by eq. (1): 229's middle edge 0.12 < 0.164, the approach faces' 0.09 and 0.10 < 0.164.
  WorkspaceRequest wr;
  wr.sceneFile = test::resources() + "/scenes/allegro_floating.scene.yaml";
  wr.noEnvironment = true;
  wr.buildModels = false;
  const Workspace ws = loadWorkspace(wr);
  ObjectConvexPolygon box;
  box.e_o = Eigen::Vector3d(0.072, 0.214, 0.164); // any order: the rule sorts
  const StyleSelection sel = selectStyle(*ws.hand, { box }, 0.411);
  ASSERT_GE(sel.selected, 0);
  // By hand: 221, b = (0.25 - 0.164, 0.09 - 0.072) = (0.086, 0.018), ||b|| = 0.08786;
  //          213, b = (0.25 - 0.164, 0.10 - 0.072) = (0.086, 0.028), ||b|| = 0.09044.
  const StyleVerdict& best = sel.verdicts[sel.selected];
  EXPECT_EQ(best.styleId, 221);
  EXPECT_TRUE(best.atEnd);
  EXPECT_NEAR(best.score, std::hypot(0.086, 0.018), 1e-12);
  ASSERT_EQ(sel.ranking.size(), 2u);
  const StyleVerdict& second = sel.verdicts[sel.ranking[1]];
  EXPECT_EQ(second.styleId, 213);
  EXPECT_NEAR(second.score, std::hypot(0.086, 0.028), 1e-12);
  for (const StyleVerdict& v : sel.verdicts)
    if (v.styleId == 229)
    {
      EXPECT_FALSE(v.kept);
      EXPECT_FALSE(v.atEnd);
      EXPECT_EQ(v.rejection, StyleVerdict::Rejection::NoFit);
    }
  // A heavier box (0.7 kg) leaves 213 out by m_max, the end rule does not bring it back.
  const StyleSelection heavy = selectStyle(*ws.hand, { box }, 0.7);
  ASSERT_EQ(heavy.ranking.size(), 1u);
  EXPECT_EQ(heavy.verdicts[heavy.ranking[0]].styleId, 221);
  // One more OCP that 221 holds by eq. (1): the paper's rule keeps styles, the end rule is not
  // used.
  ObjectConvexPolygon small;
  small.e_o = Eigen::Vector3d(0.05, 0.04, 0.03);
  const StyleSelection paper = selectStyle(*ws.hand, { box, small }, 0.411);
  ASSERT_GE(paper.selected, 0);
  for (const StyleVerdict& v : paper.verdicts)
    EXPECT_FALSE(v.atEnd) << v.styleId;
  EXPECT_EQ(paper.verdicts[paper.selected].bestOcp, 1);
  EXPECT_THROW(fitStyleAtEnd(*ws.hand->style(229), box, 0), InvalidArgument);
}

TEST(GraspSearch, SameSeedGivesByteIdenticalJson)
{
  const Workspace ws = defaultWorkspace();
  PlanRequest req = test::testPlanRequest();
  req.search.seed = 7;
  req.search.maxSamples = 20;
  const std::string a = planResultToJson(ws, test::planGraspBounded(ws, req), false);
  const std::string b = planResultToJson(ws, test::planGraspBounded(ws, req), false);
  EXPECT_EQ(a, b);
  req.search.seed = 8;
  const std::string c = planResultToJson(ws, test::planGraspBounded(ws, req), false);
  EXPECT_NE(a, c); // the samples differ
}

TEST(GraspSearch, TracingDoesNotChangeTheResult)
{
  const Workspace ws = defaultWorkspace();
  PlanRequest req = test::testPlanRequest();
  req.search.maxSamples = 15;
  const std::string plain = planResultToJson(ws, test::planGraspBounded(ws, req), false);
  req.trace = true;
  const PlanResult traced = test::planGraspBounded(ws, req);
  EXPECT_EQ(plain, planResultToJson(ws, traced, false));
  ASSERT_FALSE(traced.trace.empty());
  EXPECT_EQ(traced.trace.front().stage, SearchStage::Style);
  int samples = 0;
  for (const SearchEvent& e : traced.trace)
    if (e.stage == SearchStage::PalmSample)
      ++samples;
  EXPECT_EQ(samples, traced.search.samples);
}

TEST(GraspSearch, FingerContactsLieOnTheRealSurfaceWithinTolerance)
{
  const Workspace ws = defaultWorkspace();
  PlanRequest req = test::testPlanRequest();
  req.search.maxSamples = 30;
  req.trace = true;
  const PlanResult r = test::planGraspBounded(ws, req);
  auto world = makeCollisionWorld(ws);
  int checked = 0;
  for (const SearchEvent& e : r.trace)
  {
    if (e.stage != SearchStage::Finger || !e.ok)
      continue;
    // value: the exact-mesh distance of the contact link at the contact.
    EXPECT_GT(e.value, 0.0);
    EXPECT_LE(e.value, req.search.contactTolerance + 1e-12);
    // The contact point is on the object's mesh: its distance to the nearest triangle is ~0,
    // checked independently by brute force over every triangle's plane and bounds.
    const Eigen::Vector3d p = ws.object->pose.inverse() * e.contacts.back().position;
    double best = 1e9;
    for (const auto& t : ws.object->mesh.triangles)
    {
      const Eigen::Vector3d a = ws.object->mesh.vertices[t[0]], b = ws.object->mesh.vertices[t[1]],
                            c = ws.object->mesh.vertices[t[2]];
      const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
      const double dPlane = std::abs(n.dot(p - a));
      const Eigen::Vector3d proj = p - n * n.dot(p - a);
      const auto inside = [&](const Eigen::Vector3d& u, const Eigen::Vector3d& v)
      { return n.dot((v - u).cross(proj - u)) >= -1e-9; };
      if (inside(a, b) && inside(b, c) && inside(c, a))
        best = std::min(best, dPlane);
      for (const auto* v : { &a, &b, &c })
        best = std::min(best, (p - *v).norm());
    }
    EXPECT_LT(best, 1e-6);
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

// The paper's results (Sec. VI, Fig. 10-11): the 0.5 kg vase and the shaving machine get style 229,
// the cellular phone 221; each final posture passes the ellipsoid test (eq. 3) and the final test
// (eq. 4-5), is collision free apart from its contact links, and every contact lies on the real
// mesh within the contact tolerance.
struct PaperCase
{
  const char* object; // file in resources/objects
  int style;
  bool palmContact; // enveloping styles take the palm as a contact
};

class PaperResult : public ::testing::TestWithParam<PaperCase>
{
};

/// The built-in scene with one of the paper's objects (resources/objects) in place of the vase.
Workspace paperWorkspace(const PaperCase& pc)
{
  return test::builtInSceneWith(pc.object);
}

TEST_P(PaperResult, FinalPosturePassesBothTestsCollisionFreeOnTheSurface)
{
  const PaperCase pc = GetParam();
  const Workspace ws = paperWorkspace(pc);
  PlanRequest req = test::testPlanRequest();
  req.search.seed = 1;
  // The paper's pipeline: one style, the best of eq. (1), and the ellipsoid test (eq. 3) gating
  // before the final test.
  req.search.prefilter = SearchRequest::Prefilter::Ellipsoid;
  req.search.styleOrder = SearchRequest::StyleOrder::Best;
  const PlanResult r = test::planGraspBounded(ws, req);
  ASSERT_TRUE(r.search.found()) << statusName(r.search.status);
  EXPECT_EQ(r.search.styleId, pc.style);
  const Grasp& g = r.search.grasps.front();
  EXPECT_EQ(g.styleId, pc.style);
  EXPECT_TRUE(g.closure.ellipsoid.ok);
  EXPECT_GE(g.closure.ellipsoid.value, req.search.closure.delta_f);
  EXPECT_TRUE(g.closure.forceClosure);
  EXPECT_TRUE(g.closure.holds);
  EXPECT_GT(g.closure.epsilon, 0.0);
  // Independently re-evaluated from the reported contacts with the same parameters.
  ClosureParameters p = req.search.closure;
  p.mass = ws.object->mass;
  p.centerOfMass = r.search.centerOfMass;
  p.rho = r.search.rho;
  const ClosureReport again = evaluateClosure(g.contacts, p);
  EXPECT_TRUE(again.forceClosure && again.holds);
  EXPECT_NEAR(again.epsilon, g.closure.epsilon, 1e-12);
  // Collision free apart from the contact links touching the object, checked in a fresh world.
  auto world = makeCollisionWorld(ws);
  world->setJointValues(g.q);
  CollisionCheckRequest creq;
  for (const Contact& c : g.contacts)
    creq.objectExcludedLinks.push_back(c.link);
  const CollisionReport rep = world->checkRobot(creq);
  EXPECT_FALSE(rep.inCollision) << (rep.pairs.empty()
      ? ""
      : rep.pairs[0].first + " - " + rep.pairs[0].second);
  // Every contact link is within the contact tolerance of the real mesh, not inside it.
  DistanceRequest exact;
  exact.useConvexPieces = false;
  for (const Contact& c : g.contacts)
  {
    const DistanceResult d = world->linkObjectDistance(c.link, exact);
    EXPECT_GT(d.distance, 0.0) << ws.robot->link(c.link).name;
    EXPECT_LE(d.distance, req.search.contactTolerance + 1e-9) << ws.robot->link(c.link).name;
    EXPECT_LT((d.pointOnObject - c.position).norm(), 1e-9);
  }
  // Within the joint limits; one contact per style finger, plus the palm for enveloping styles.
  EXPECT_TRUE(ws.robot->withinLimits(g.q));
  bool palm = false;
  for (const Contact& c : g.contacts)
    palm |= c.link == ws.hand->palmLinkIndex;
  EXPECT_EQ(palm, pc.palmContact);
  EXPECT_EQ(
    g.contacts.size(), ws.hand->style(pc.style)->fingers.size() + (pc.palmContact ? 1u : 0u));
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperResult,
  ::testing::Values(PaperCase{ "vase.object.yaml", 229, true },
    PaperCase{ "cellular_phone.object.yaml", 221, false },
    PaperCase{ "shaver.object.yaml", 229, true }),
  [](const ::testing::TestParamInfo<PaperCase>& info)
  {
    std::string name = info.param.object;
    name = name.substr(0, name.find('.'));
    return name;
  });

TEST_P(PaperResult, TheDefaultPipelineFindsAGraspTheExactTestAccepts)
{
  // By default eq. 3 does not gate (docs/search.md): the grasp found must pass the exact final
  // test, re-checked here by the qhull union hull, the reference method.
  const PaperCase pc = GetParam();
  const Workspace ws = paperWorkspace(pc);
  PlanRequest req = test::testPlanRequest();
  req.search.seed = 1;
  const PlanResult r = test::planGraspBounded(ws, req);
  ASSERT_TRUE(r.search.found()) << statusName(r.search.status);
  EXPECT_EQ(r.search.styleId, pc.style);
  const Grasp& g = r.search.grasps.front();
  EXPECT_TRUE(g.closure.forceClosure && g.closure.holds);
  ClosureParameters p = req.search.closure;
  p.mass = ws.object->mass;
  p.centerOfMass = r.search.centerOfMass;
  p.rho = r.search.rho;
  p.forceClosureTest = ClosureParameters::ForceClosureTest::UnionHull;
  const ClosureReport hull = evaluateClosure(g.contacts, p);
  EXPECT_TRUE(hull.forceClosure && hull.holds);
  EXPECT_NEAR(hull.epsilon, g.closure.epsilon, 1e-9 + 1e-6 * hull.epsilon);
}

TEST(GraspSearch, WithoutThePalmContactTheFingertipsAloneDoNotPassTheEllipsoidTest)
{
  // The reason the palm takes part in the enveloping styles (docs/search.md), in the paper's
  // pipeline (eq. 3 gating).
  const Workspace ws = defaultWorkspace();
  PlanRequest req = test::testPlanRequest();
  req.search.prefilter = SearchRequest::Prefilter::Ellipsoid;
  req.search.palmContact = false;
  req.search.maxSamples = 40;
  const PlanResult r = test::planGraspBounded(ws, req);
  EXPECT_FALSE(r.search.found());
  EXPECT_GT(r.search.rejections.ellipsoid, 0);
}
