// Replays every input kept in tests/fuzz/regressions/<target>/ (inputs the fuzzers once made
// crash, hang or run out of memory) through the same loader entry as the fuzz harness
// (tests/fuzz/FuzzTargets.h): each must be refused with a graspbox::Error, or load when its name
// has ".loads." in it. Anything else escaping aborts the test executable, as it aborts the fuzzer.
#include "../fuzz/FuzzTargets.h"
#include "TestSupport.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <string>
#include <vector>

namespace graspbox
{
namespace
{
namespace fs = std::filesystem;

fs::path regressionsDir()
{
  return fs::path(test::sourceDir()) / "tests/fuzz/regressions";
}

std::vector<fs::path> filesIn(const fs::path& dir)
{
  std::vector<fs::path> out;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file())
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string readBytes(const fs::path& file)
{
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(FuzzRegressions, EveryFolderNamesAFuzzTarget)
{
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(regressionsDir(), ec))
    EXPECT_TRUE(fuzz::targets().count(e.path().filename().string()))
      << e.path().filename() << " is not a target of tests/fuzz/FuzzTargets.h";
}

TEST(FuzzRegressions, EveryInputIsRefusedWithAnErrorOrLoadsAsItsNameSays)
{
  std::size_t replayed = 0;
  for (const auto& [name, entry] : fuzz::targets())
    for (const fs::path& file : filesIn(regressionsDir() / name))
    {
      // The entry returns true (loaded) or false (refused with a graspbox::Error) and aborts on
      // anything else. An input that must load says so in its name (docs/fuzzing.md).
      const std::string base = file.filename().string();
      const bool mustLoad = base.find(".loads.") != std::string::npos;
      EXPECT_EQ(entry(readBytes(file)), mustLoad)
        << name << "/" << base << (mustLoad ? " was refused" : " was not refused");
      ++replayed;
    }
  RecordProperty("replayed", static_cast<int>(replayed));
}

} // namespace
} // namespace graspbox
