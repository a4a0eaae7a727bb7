// The self-collision filter kept on disk (collision/SelfCollisionCache.h): the pairs read back are
// the pairs computed, a file that does not fit is ignored, and caching can be turned off.
#include "TestSupport.h"
#include "collision/SelfCollisionCache.h"
#include "collision/SelfCollisionFilter.h"
#include "io/UrdfLoader.h"
#include "model/RobotFingerprint.h"
#include "util/Random.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

using namespace graspbox;
namespace fs = std::filesystem;

TEST(SelfCollisionCache, ReadsBackWhatItComputedAndIgnoresAFileThatDoesNotFit)
{
  const fs::path dir = fs::temp_directory_path() / "graspbox-cache-test";
  fs::remove_all(dir);
  setenv("GRASPBOX_CACHE_DIR", dir.c_str(), 1);
  unsetenv("GRASPBOX_NO_CACHE");
  const RobotModel robot = loadUrdf(test::resources() + "/robots/graspbox_arm_hand/arm_hand.urdf");
  Random rng(5);
  const auto computed = computeAlwaysIgnoredPairs(robot, rng, 50);
  const auto first = cachedAlwaysIgnoredPairs(robot, 5, 50);
  EXPECT_EQ(first, computed);
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir / "self-collision"))
    files.push_back(e.path());
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(cachedAlwaysIgnoredPairs(robot, 5, 50), computed); // from the file
  // A file naming a link the robot lacks is not trusted: recomputed and rewritten.
  std::ofstream(files[0]) << "graspbox-self-collision 2\nno_such_link palm\n";
  EXPECT_EQ(cachedAlwaysIgnoredPairs(robot, 5, 50), computed);
  std::ifstream in(files[0]);
  std::string header, line;
  std::getline(in, header);
  std::getline(in, line);
  EXPECT_EQ(header, "graspbox-self-collision 2");
  EXPECT_EQ(line.find("no_such_link"), std::string::npos);
  // Another seed is another entry; caching off writes nothing.
  cachedAlwaysIgnoredPairs(robot, 6, 50);
  EXPECT_EQ(
    std::distance(fs::directory_iterator(dir / "self-collision"), fs::directory_iterator()), 2);
  setenv("GRASPBOX_NO_CACHE", "1", 1);
  EXPECT_EQ(selfCollisionCacheDir(), "");
  Random rng7(7);
  EXPECT_EQ(cachedAlwaysIgnoredPairs(robot, 7, 50), computeAlwaysIgnoredPairs(robot, rng7, 50));
  EXPECT_EQ(
    std::distance(fs::directory_iterator(dir / "self-collision"), fs::directory_iterator()), 2);
  unsetenv("GRASPBOX_NO_CACHE");
  unsetenv("GRASPBOX_CACHE_DIR");
  fs::remove_all(dir);
}

TEST(SelfCollisionCache, TheFingerprintChangesWithTheRobotAndOnlyThen)
{
  const std::string file = test::resources() + "/robots/graspbox_arm_hand/arm_hand.urdf";
  const RobotModel a = loadUrdf(file), b = loadUrdf(file);
  EXPECT_EQ(robotFingerprint(a), robotFingerprint(b));
  std::vector<Link> links = a.links();
  std::vector<Joint> joints = a.joints();
  for (Link& l : links)
  {
    l.parentJoint = -1;
    l.childJoints.clear();
  }
  for (Joint& j : joints)
    j.variable = -1;
  joints[3].upper -= 0.01; // one limit
  const RobotModel c(a.name(), links, joints);
  EXPECT_NE(robotFingerprint(a), robotFingerprint(c));
}
