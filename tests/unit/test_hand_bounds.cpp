// handBounds (hand/HandBounds.h): the box the window's "hand" camera frames, checked against the
// built-in robot's link poses and GRC corners computed here.
#include "TestSupport.h"
#include "hand/HandBounds.h"
#include "io/HandFile.h"
#include "io/UrdfLoader.h"
#include "model/Kinematics.h"
#include "util/Error.h"

#include <gtest/gtest.h>

using namespace graspbox;

namespace
{
const std::string kDir = test::resources() + "/robots/graspbox_arm_hand/";
} // namespace

TEST(HandBounds, HoldsThePalmTheFingersAndTheStylesGrcButNotTheArm)
{
  const RobotModel robot = loadUrdf(kDir + "arm_hand.urdf");
  const HandDescription hand = loadHandFile(kDir + "hand.yaml", robot);
  const GraspStyle* style = hand.style(221);
  ASSERT_NE(style, nullptr);
  const Eigen::VectorXd q = applyPosture(robot, robot.neutral(), style->referencePosture);
  const std::vector<Eigen::Isometry3d> poses = forwardKinematics(robot, q);
  const Eigen::AlignedBox3d box = handBounds(robot, hand, q);
  ASSERT_FALSE(box.isEmpty());
  // The palm's and every contact link's origin are inside, the arm's links are not.
  EXPECT_TRUE(box.contains(poses[hand.palmLinkIndex].translation()));
  for (const FingerDescription& f : hand.fingers)
    for (int l : f.contactLinkIndices)
      EXPECT_TRUE(box.contains(poses[l].translation())) << robot.link(l).name;
  EXPECT_FALSE(box.contains(poses[robot.rootLink()].translation()));
  EXPECT_FALSE(box.contains(poses[hand.arm.baseLinkIndex].translation()));
  // A hand-sized box: well under half a metre across.
  EXPECT_LT(box.diagonal().norm(), 0.5);
  EXPECT_GT(box.diagonal().norm(), 0.05);
  // With the style its GRC's corners, placed on the palm here, and everything before.
  const Eigen::AlignedBox3d withGrc = handBounds(robot, hand, q, style);
  EXPECT_TRUE(withGrc.contains(box));
  const Eigen::Isometry3d grc = poses[hand.palmLinkIndex] * style->grc.pose();
  const Eigen::Vector3d h = 0.5 * style->grc.edges;
  for (double x : { -h.x(), h.x() })
    for (double y : { -h.y(), h.y() })
      for (double z : { -h.z(), h.z() })
      {
        const Eigen::Vector3d corner = grc * Eigen::Vector3d(x, y, z);
        EXPECT_LE(withGrc.exteriorDistance(corner), 1e-12);
      }
  // A wrong joint vector is refused.
  EXPECT_THROW(handBounds(robot, hand, Eigen::VectorXd::Zero(3)), InvalidArgument);
  HandDescription unresolved;
  EXPECT_THROW(handBounds(robot, unresolved, q), InvalidArgument);
}
