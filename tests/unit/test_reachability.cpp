// The reachability map of a grasp style (planner/Reachability.h): every OCP's 24 nominal palm
// poses with the search's verdict. Checked against what holds independently of the code: the
// palm at an accepted pose is where forward kinematics of its posture puts it, an object moved
// 3 m away from an arm about 1 m long is out of reach for every pose that the GRC can contain, a
// face-touching OCP face is never approached, and the same seed gives the same map.
#include "BoundedRequests.h"
#include "TestSupport.h"
#include "model/Kinematics.h"
#include "planner/Reachability.h"
#include "search/GraspSearch.h"
#include "util/Error.h"

#include <gtest/gtest.h>

using namespace graspbox;
using graspbox::test::defaultWorkspace;

namespace
{
int count(const ReachabilityMap& m, PalmOutcome o)
{
  return m.counts[static_cast<int>(o)];
}
} // namespace

TEST(Reachability, EveryOcpFaceAndRotationWithAVerdictThatHolds)
{
  const Workspace ws = defaultWorkspace();
  const std::vector<ObjectConvexPolygon> ocps = objectOcps(*ws.object);
  int ok = 0, ik = 0, containment = 0;
  for (const GraspStyle& style : ws.hand->styles)
  {
    const ReachabilityMap map = reachability(ws, style.id, ws.initialPosture, 1);
    ASSERT_EQ(map.candidates.size(), 24 * ocps.size()) << style.id;
    int total = 0;
    for (int c : map.counts)
      total += c;
    EXPECT_EQ(total, static_cast<int>(map.candidates.size()));
    for (std::size_t i = 0; i < map.candidates.size(); ++i)
    {
      const PalmCandidate& c = map.candidates[i];
      // OCP by OCP, face by face, rotation by rotation.
      EXPECT_EQ(c.ocp, static_cast<int>(i / 24));
      EXPECT_EQ(c.face, static_cast<int>(i % 24) / 4);
      EXPECT_EQ(c.rotation, static_cast<int>(i % 4));
      EXPECT_EQ(c.styleId, style.id);
      const PalmOutcome o = palmOutcome(c);
      EXPECT_EQ(o == PalmOutcome::Ok, c.reason.empty()) << c.reason;
      if (o == PalmOutcome::Ok)
      {
        // The posture puts the palm on the nominal pose (forward kinematics, not the IK's word).
        const Eigen::Isometry3d palm = linkPose(*ws.robot, c.q, ws.hand->palmLinkIndex);
        EXPECT_LT((palm.translation() - c.palmPose.translation()).norm(), 1e-3) << style.id;
        EXPECT_LT(Eigen::AngleAxisd(palm.linear().transpose() * c.palmPose.linear()).angle(), 1e-2);
        ++ok;
      }
      ik += o == PalmOutcome::ArmIk;
      containment += o == PalmOutcome::Containment;
      // A face that touches another OCP is never approached, whatever the style.
      if (ocps[c.ocp].faceTouchesOther[c.face])
        EXPECT_EQ(o, PalmOutcome::TouchingFace);
    }
  }
  // The vase on the built-in scene has poses of every common kind.
  EXPECT_GT(ok, 0);
  EXPECT_GT(ik, 0);
  EXPECT_GT(containment, 0);
}

TEST(Reachability, AnObjectFarOutOfReachHasNoReachablePose)
{
  Workspace ws = defaultWorkspace();
  // A style that reaches the vase where the scene puts it.
  int styleId = -1;
  for (const GraspStyle& s : ws.hand->styles)
    if (styleId < 0 && count(reachability(ws, s.id, ws.initialPosture, 1), PalmOutcome::Ok) > 0)
      styleId = s.id;
  ASSERT_GE(styleId, 0);
  ws.object->pose.translation() += Eigen::Vector3d(3.0, 0.0, 0.0);
  const ReachabilityMap map = reachability(ws, styleId, ws.initialPosture, 1);
  EXPECT_EQ(count(map, PalmOutcome::Ok), 0);
  EXPECT_EQ(count(map, PalmOutcome::Collision), 0);
  for (const PalmCandidate& c : map.candidates)
    if (c.contains && palmOutcome(c) != PalmOutcome::TouchingFace)
      EXPECT_EQ(palmOutcome(c), PalmOutcome::ArmIk) << c.reason;
  EXPECT_GT(count(map, PalmOutcome::ArmIk), 0);
}

TEST(Reachability, TheSameSeedGivesTheSameMapAndBadRequestsAreClearErrors)
{
  const Workspace ws = defaultWorkspace();
  const int styleId = ws.hand->styles.front().id;
  const ReachabilityMap a = reachability(ws, styleId, ws.initialPosture, 7);
  const ReachabilityMap b = reachability(ws, styleId, ws.initialPosture, 7);
  ASSERT_EQ(a.candidates.size(), b.candidates.size());
  for (std::size_t i = 0; i < a.candidates.size(); ++i)
  {
    EXPECT_EQ(a.candidates[i].reason, b.candidates[i].reason);
    EXPECT_EQ(a.candidates[i].q, b.candidates[i].q);
  }
  EXPECT_THROW(reachability(ws, 99999, ws.initialPosture), InvalidArgument);
  EXPECT_THROW(reachability(ws, styleId, Eigen::VectorXd::Zero(2)), InvalidArgument);
  Workspace none = ws;
  none.object.reset();
  EXPECT_THROW(reachability(none, styleId, ws.initialPosture), InvalidArgument);
  EXPECT_STREQ(palmOutcomeName(PalmOutcome::ArmIk), "arm_ik");
}
