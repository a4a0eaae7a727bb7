// "Try on a box" (planner/StyleTrial.h): a style's fingers closed from its reference posture on a
// box of its GRC's size. Checked from outside: every contact lies on the box's surface, its normal
// is the inward normal of the face it lies on, the contact link is within the closing tolerance of
// the box, the fingers that do not touch say why, and a box far larger than the hand (the fingers
// cannot reach around it) holds nothing.
#include "BoundedRequests.h"
#include "TestSupport.h"
#include "model/Kinematics.h"
#include "planner/StyleTrial.h"
#include "util/Error.h"

#include <gtest/gtest.h>

using namespace graspbox;
using graspbox::test::defaultWorkspace;

TEST(StyleTrial, ContactsLieOnTheTestBoxWithItsInwardNormals)
{
  const Workspace ws = defaultWorkspace();
  int touched = 0, closed = 0;
  for (const GraspStyle& style : ws.hand->styles)
  {
    const StyleTrial t = tryStyleOnBox(ws.robot, *ws.hand, style.id, ws.initialPosture);
    ASSERT_EQ(t.fingers.size(), style.fingers.size());
    EXPECT_EQ(t.mass, style.m_max);
    EXPECT_EQ(t.boxEdges, style.grc.edges);
    // The box is the GRC on the palm in the reference posture.
    const Eigen::VectorXd ref = applyPosture(*ws.robot, ws.initialPosture, style.referencePosture);
    const Eigen::Isometry3d grc = linkPose(*ws.robot, ref, ws.hand->palmLinkIndex) * style.grc.pose();
    EXPECT_TRUE(t.boxPose.isApprox(grc, 1e-12));
    std::size_t k = 0;
    for (const StyleTrial::Finger& f : t.fingers)
    {
      EXPECT_EQ(f.touched, f.reason.empty()) << f.finger << ": " << f.reason;
      if (!f.touched)
        continue;
      ++touched;
      ASSERT_LT(k, t.contacts.size());
      const Contact& c = t.contacts[k++];
      EXPECT_EQ(ws.robot->link(c.link).name, f.link);
      const Eigen::Vector3d local = t.boxPose.inverse() * c.position;
      const Eigen::Vector3d half = 0.5 * t.boxEdges;
      // On the surface: inside the box, on a face (on an edge: two faces, either normal).
      bool onFace = false, normalOfAFace = false;
      for (int a = 0; a < 3; ++a)
      {
        EXPECT_LE(std::abs(local[a]), half[a] + 1e-9) << style.id << " " << f.finger;
        if (std::abs(std::abs(local[a]) - half[a]) > 1e-6)
          continue;
        onFace = true;
        const Eigen::Vector3d inward = -(local[a] > 0 ? 1.0 : -1.0) * t.boxPose.linear().col(a);
        normalOfAFace = normalOfAFace || c.normal.normalized().dot(inward) > 1 - 1e-6;
      }
      EXPECT_TRUE(onFace) << style.id << " " << f.finger << ": " << local.transpose();
      EXPECT_TRUE(normalOfAFace) << style.id << " " << f.finger << ": " << c.normal.transpose();
    }
    EXPECT_EQ(k, t.contacts.size());
    if (t.contacts.size() < 2)
      EXPECT_FALSE(t.closure.forceClosure);
    closed += t.closure.closed;
  }
  EXPECT_GT(touched, 0);
  std::printf("styles whose fingers hold their test box: %d of %zu\n", closed,
    ws.hand->styles.size());
}

TEST(StyleTrial, ABoxTooLargeForTheHandIsNotHeld)
{
  Workspace ws = defaultWorkspace();
  HandDescription hand = *ws.hand;
  GraspStyle& s = hand.styles.front();
  s.grc.edges = Eigen::Vector3d::Constant(2.0); // 2 m: the palm and fingers inside the box
  const StyleTrial t = tryStyleOnBox(ws.robot, hand, s.id, ws.initialPosture);
  EXPECT_FALSE(t.closure.closed);
  EXPECT_THROW(tryStyleOnBox(ws.robot, hand, 99999, ws.initialPosture), InvalidArgument);
  EXPECT_THROW(tryStyleOnBox(ws.robot, hand, s.id, Eigen::VectorXd::Zero(1)), InvalidArgument);
}
