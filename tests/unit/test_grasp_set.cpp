// Grasp sets read for inspection: a plan document gives one row per grasp (best first), a batch
// file one per grasp of each line, one per plan without a grasp and one per failed object; a row's
// grasp is the plan's (posture, style, contacts); a one-line batch file is a batch file, not a
// plan.
#include "BoundedRequests.h"
#include "io/BatchFile.h"
#include "io/GraspSet.h"
#include "planner/GraspPlanner.h"
#include "util/Error.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

using namespace graspbox;
namespace fs = std::filesystem;

namespace
{
fs::path scratch(const std::string& name)
{
  const fs::path d = fs::temp_directory_path() / ("graspbox_grasp_set_" + std::to_string(getpid()));
  fs::create_directories(d);
  return d / name;
}
} // namespace

TEST(GraspSet, PlanDocumentsAndBatchFilesGiveTheirRows)
{
  const Workspace ws = test::defaultWorkspace();
  PlanRequest req = test::testPlanRequest();
  req.search.maxSamples = 40;
  req.search.count = 2;
  const PlanResult plan = test::planGraspBounded(ws, req);
  ASSERT_TRUE(plan.search.found());
  const std::string json = planResultToJson(ws, plan, false);
  const fs::path planFile = scratch("plan.json");
  std::ofstream(planFile) << json;
  const std::vector<GraspSetRow> rows = loadGraspSet(planFile.string());
  ASSERT_EQ(rows.size(), plan.search.grasps.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    const Grasp& g = plan.search.grasps[i];
    EXPECT_TRUE(rows[i].found);
    EXPECT_EQ(rows[i].rank, static_cast<int>(i));
    EXPECT_EQ(rows[i].style, g.styleId);
    EXPECT_DOUBLE_EQ(rows[i].epsilon, g.closure.epsilon);
    EXPECT_DOUBLE_EQ(rows[i].rho, plan.search.rho);
    const Grasp back = graspOfRow(rows[i], planContextOf(ws), planFile.string());
    EXPECT_EQ(back.styleId, g.styleId);
    EXPECT_LT((back.q - g.q).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_EQ(back.contacts.size(), g.contacts.size());
  }
  const fs::path batch = scratch("set.jsonl");
  fs::remove(batch);
  {
    BatchFile f(batch.string());
    f.appendPlan("/x/vase.stl", 7, json);
  }
  // One line: a batch file, not a plan document.
  std::vector<GraspSetRow> one = loadGraspSet(batch.string());
  ASSERT_EQ(one.size(), rows.size());
  EXPECT_EQ(one[0].object, "/x/vase.stl");
  EXPECT_EQ(one[0].seed, 7u);
  {
    BatchFile f(batch.string());
    f.appendError("/x/gone.stl", 1, "/x/gone.stl: no such file");
  }
  const std::vector<GraspSetRow> all = loadGraspSet(batch.string());
  ASSERT_EQ(all.size(), rows.size() + 1);
  EXPECT_FALSE(all.back().found);
  EXPECT_EQ(all.back().why, "/x/gone.stl: no such file");
  EXPECT_THROW(graspOfRow(all.back(), planContextOf(ws), batch.string()), LoadError);
  std::ofstream(batch, std::ios::app) << "{\"object\": 1}\n";
  try
  {
    loadGraspSet(batch.string());
    FAIL() << "accepted";
  }
  catch (const LoadError& e)
  {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadGraspSet(scratch("none.json").string()), LoadError);
  fs::remove_all(batch.parent_path());
}
