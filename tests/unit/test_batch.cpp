// The batch: its lines are the plans planGrasp gives for each (object, seed) on a workspace of
// their own (computed here one by one, independently of the runner), the same bytes on 1 and on
// 3 threads, written in job order; a rerun resumes; a cut last line is dropped; a file that is not
// JSON lines, or an object that cannot be loaded, gives a clear message.
#include "BoundedRequests.h"
#include "batch/BatchRunner.h"
#include "io/BatchFile.h"
#include "util/Error.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

using namespace graspbox;
namespace fs = std::filesystem;

namespace
{

std::string objectFile(const std::string& name)
{
  return test::resources() + "/objects/" + name;
}

BatchRequest request(int threads)
{
  BatchRequest r;
  r.objects = { objectFile("vase.object.yaml"), objectFile("cellular_phone.object.yaml"),
    "/no/such/object.stl" };
  r.seeds = { 1, 2 };
  r.plan = test::testPlanRequest();
  r.plan.search.maxSamples = 30;
  r.threads = threads;
  return r;
}

std::string readFile(const fs::path& p)
{
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const std::string& text)
{
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    out.push_back(l);
  return out;
}

struct TempDir
{
  fs::path path = fs::temp_directory_path() / ("graspbox_batch_" + std::to_string(::getpid()));
  TempDir()
  {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir()
  {
    fs::remove_all(path);
  }
};

std::string runInto(const fs::path& file, const BatchRequest& r)
{
  BatchFile out(file.string());
  runBatch(r, out);
  return readFile(file);
}

} // namespace

TEST(Batch, LinesArePlanGraspsPlansInJobOrder)
{
  setenv("GRASPBOX_DATA_DIR", test::resources().c_str(), 1);
  TempDir dir;
  const BatchRequest r = request(1);
  const std::vector<std::string> got = lines(runInto(dir.path / "one.jsonl", r));
  ASSERT_EQ(got.size(), 6u);
  std::size_t i = 0;
  for (const std::string& object : r.objects)
  {
    for (std::uint64_t seed : r.seeds)
    {
      const nlohmann::json line = nlohmann::json::parse(got[i++]);
      EXPECT_EQ(line.at("object"), object);
      EXPECT_EQ(line.at("seed"), seed);
      if (object.find("no/such") != std::string::npos)
      {
        EXPECT_EQ(line.at("error"), object + ": no such file");
        continue;
      }
      WorkspaceRequest wr;
      wr.objectFile = object;
      const Workspace ws = loadWorkspace(wr);
      PlanRequest pr = r.plan;
      pr.search.seed = seed;
      EXPECT_EQ(line.at("plan"),
        nlohmann::json::parse(planResultToJson(ws, test::planGraspBounded(ws, pr), false)))
        << object << " seed " << seed;
    }
  }
}

TEST(Batch, ThreeThreadsWriteTheSameBytesAsOne)
{
  setenv("GRASPBOX_DATA_DIR", test::resources().c_str(), 1);
  TempDir dir;
  const std::string one = runInto(dir.path / "one.jsonl", request(1));
  const std::string three = runInto(dir.path / "three.jsonl", request(3));
  EXPECT_EQ(three, one);
  EXPECT_NE(lines(one)[0], lines(one)[1]); // the seeds' plans differ
}

TEST(Batch, ProgressCountsEveryPlanDoneOnceWithItsFoundTotal)
{
  setenv("GRASPBOX_DATA_DIR", test::resources().c_str(), 1);
  TempDir dir;
  BatchRequest r = request(2);
  std::vector<BatchProgress> seen;
  r.progress = [&](const BatchProgress& p) { seen.push_back(p); }; // one call at a time
  const std::string text = runInto(dir.path / "p.jsonl", r);
  const std::vector<std::string> written = lines(text);
  ASSERT_EQ(written.size(), 6u); // 3 objects x 2 seeds
  ASSERT_EQ(seen.size(), 6u);
  int found = 0;
  for (const std::string& l : written)
    found += l.find("\"found\":true") != std::string::npos;
  for (std::size_t k = 0; k < seen.size(); ++k)
  {
    EXPECT_EQ(seen[k].done, static_cast<int>(k) + 1);
    EXPECT_EQ(seen[k].total, 6);
    EXPECT_LE(seen[k].found, seen[k].done);
    if (k > 0)
      EXPECT_GE(seen[k].elapsedS, seen[k - 1].elapsedS);
  }
  EXPECT_EQ(seen.back().found, found);
  EXPECT_GT(found, 0);
}

TEST(Batch, ARerunSkipsWhatIsWrittenAndDropsACutLine)
{
  setenv("GRASPBOX_DATA_DIR", test::resources().c_str(), 1);
  TempDir dir;
  const std::string full = runInto(dir.path / "full.jsonl", request(2));
  const std::vector<std::string> all = lines(full);
  // A batch killed while writing its fourth line: three whole lines and half of one.
  const fs::path resumed = dir.path / "resumed.jsonl";
  {
    std::ofstream o(resumed, std::ios::binary);
    o << all[0] << "\n" << all[1] << "\n" << all[2] << "\n" << all[3].substr(0, 40);
  }
  BatchFile out(resumed.string());
  EXPECT_EQ(out.resumedLines(), 3);
  EXPECT_TRUE(out.written(request(2).objects[0], 2));
  EXPECT_FALSE(out.written(request(2).objects[1], 2));
  const BatchRunResult run = runBatch(request(2), out);
  EXPECT_EQ(run.skipped, 3);
  EXPECT_EQ(run.planned, 3);
  EXPECT_EQ(readFile(resumed), full);
  // And nothing is left to do.
  EXPECT_EQ(runBatch(request(2), out).planned, 0);
  const std::vector<BatchObjectSummary> s = out.summary(request(2).objects);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].plans, 2);
  EXPECT_EQ(s[2].plans, 0);
  EXPECT_EQ(s[2].errors, 2);
}

TEST(Batch, AFileThatIsNotJsonLinesIsRefusedNamingTheLine)
{
  TempDir dir;
  const fs::path bad = dir.path / "notes.jsonl";
  std::ofstream(bad) << "{\"object\": \"a.stl\", \"seed\": 1, \"error\": \"x\"}\nhello\n";
  try
  {
    BatchFile f(bad.string());
    FAIL() << "accepted";
  }
  catch (const LoadError& e)
  {
    EXPECT_EQ(e.file(), bad.string());
    EXPECT_NE(std::string(e.what()).find("line 2 is not a batch line"), std::string::npos)
      << e.what();
  }
  std::ofstream(bad) << "{\"seed\": 1}\n";
  EXPECT_THROW(BatchFile{ bad.string() }, LoadError);
  EXPECT_THROW(BatchFile{ dir.path.string() }, Error); // a folder
  // The refused file is left as it was.
  EXPECT_EQ(readFile(bad), "{\"seed\": 1}\n");
}

TEST(Batch, BadRequestsAreRefused)
{
  TempDir dir;
  BatchFile out((dir.path / "x.jsonl").string());
  BatchRequest r = request(1);
  r.threads = 0;
  EXPECT_THROW(runBatch(r, out), InvalidArgument);
  r = request(1);
  r.seeds.clear();
  EXPECT_THROW(runBatch(r, out), InvalidArgument);
  r = request(1);
  r.objects.clear();
  EXPECT_THROW(runBatch(r, out), InvalidArgument);
}
