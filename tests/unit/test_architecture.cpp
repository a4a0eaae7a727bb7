// The layering rules of docs/CONTRIBUTING.md, checked from the #include lines of core/.
#include "TestSupport.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <regex>
#include <set>
#include <string>

namespace fs = std::filesystem;

namespace
{

const std::map<std::string, int>& layerRanks()
{
  static const std::map<std::string, int> ranks = { { "util", 0 }, { "geometry", 1 },
    { "model", 2 }, { "collision", 3 }, { "hand", 4 }, { "closure", 4 }, { "search", 5 },
    { "path", 5 }, { "io", 6 }, { "planner", 7 }, { "batch", 8 } };
  return ranks;
}

struct Include
{
  std::string file; // relative to core/
  std::string target;
  bool quoted;
};

std::vector<Include> coreIncludes()
{
  std::vector<Include> out;
  const fs::path core = fs::path(graspbox::test::sourceDir()) / "core";
  const std::regex inc(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  for (const auto& entry : fs::recursive_directory_iterator(core))
  {
    const auto ext = entry.path().extension().string();
    if (ext != ".h" && ext != ".cpp" && ext != ".in")
      continue;
    std::ifstream in(entry.path());
    std::string line;
    while (std::getline(in, line))
    {
      std::smatch m;
      if (std::regex_search(line, m, inc))
        out.push_back({ fs::relative(entry.path(), core).string(), m[2], m[1] == "\"" });
    }
  }
  return out;
}

std::string topFolder(const std::string& path)
{
  const auto slash = path.find('/');
  return slash == std::string::npos ? "" : path.substr(0, slash);
}

} // namespace

TEST(Architecture, CoreHasIncludesToCheck)
{
  // Guards the other tests: an empty scan would make them pass vacuously.
  EXPECT_GT(coreIncludes().size(), 20u);
}

TEST(Architecture, CoreIncludesNoQtAndNoVtk)
{
  const std::regex forbidden(R"(^(Q[A-Z][A-Za-z]*|qt[a-z]*/.*|vtk[A-Za-z0-9_]*\.h|QVTK.*)$)");
  for (const auto& inc : coreIncludes())
    EXPECT_FALSE(std::regex_match(inc.target, forbidden)) << inc.file << " includes " << inc.target;
}

TEST(Architecture, EveryCoreFolderIsAKnownLayer)
{
  for (const auto& inc : coreIncludes())
  {
    const std::string folder = topFolder(inc.file);
    EXPECT_TRUE(layerRanks().count(folder)) << inc.file << " is in no known layer";
  }
}

TEST(Architecture, CoreIncludesPointOnlyDownTheLayers)
{
  for (const auto& inc : coreIncludes())
  {
    if (!inc.quoted)
      continue;
    const std::string from = topFolder(inc.file);
    const std::string to = topFolder(inc.target);
    if (!layerRanks().count(from) || !layerRanks().count(to))
      continue;
    if (from == to)
      continue;
    EXPECT_LT(layerRanks().at(to), layerRanks().at(from))
      << inc.file << " (layer " << from << ") includes " << inc.target << " (layer " << to << ")";
  }
}

namespace
{

/// The headers core/public-headers.txt lists (relative to core/).
std::set<std::string> publicHeaders()
{
  std::ifstream in(fs::path(graspbox::test::sourceDir()) / "core" / "public-headers.txt");
  std::set<std::string> listed;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#')
      listed.insert(line);
  return listed;
}

} // namespace

TEST(Architecture, ThirdPartyLibrariesStayInTheirModules)
{
  // A public header never includes a third-party header (an outside project would need it); an
  // implementation header of the folder that owns the library may (io/JsonValues.h: the JSON
  // helpers every document writer shares). JSON is read and written in io/ only: plans, paths,
  // traces, contacts, info reports, grasp sets and batch files.
  const std::set<std::string> listed = publicHeaders();
  ASSERT_FALSE(listed.empty());
  // Which core folders may include which third-party headers (by include prefix).
  const std::vector<std::pair<std::string, std::set<std::string>>> allowed = {
    { "fcl/", { "collision" } }, { "libqhull", { "geometry", "closure" } }, { "assimp/", { "io" } },
    { "urdf", { "io" } }, { "yaml-cpp/", { "io" } }, { "nlohmann/", { "io" } },
    { "ompl/", { "path" } }, { "boost/", { "path" } }
  };
  for (const auto& inc : coreIncludes())
    for (const auto& [prefix, folders] : allowed)
      if (inc.target.rfind(prefix, 0) == 0)
      {
        EXPECT_TRUE(folders.count(topFolder(inc.file))) << inc.file << " includes " << inc.target;
        EXPECT_FALSE(listed.count(inc.file))
          << "public header " << inc.file << " leaks " << inc.target;
      }
}

TEST(Architecture, DetectsAnUpwardInclude)
{
  // The rule itself, on a made-up include: geometry including search must be flagged.
  EXPECT_GT(layerRanks().at("search"), layerRanks().at("geometry"));
  const std::regex forbidden(R"(^(Q[A-Z][A-Za-z]*|qt[a-z]*/.*|vtk[A-Za-z0-9_]*\.h|QVTK.*)$)");
  EXPECT_TRUE(std::regex_match(std::string("QWidget"), forbidden));
  EXPECT_TRUE(std::regex_match(std::string("vtkActor.h"), forbidden));
  EXPECT_FALSE(std::regex_match(std::string("geometry/Mesh.h"), forbidden));
}

TEST(Architecture, PublicHeadersIncludeOnlyPublicHeaders)
{
  // core/public-headers.txt is what `cmake --install` puts under include/graspbox/: a public
  // header that includes an unlisted one would not compile for an outside project.
  const std::set<std::string> listed = publicHeaders();
  EXPECT_GT(listed.size(), 30u);
  EXPECT_TRUE(listed.count("planner/GraspPlanner.h"));
  for (const std::string& h : listed)
    if (h != "util/Version.h") // generated into the build tree
      EXPECT_TRUE(fs::exists(fs::path(graspbox::test::sourceDir()) / "core" / h)) << h;
  for (const auto& inc : coreIncludes())
    if (inc.quoted && listed.count(inc.file))
      EXPECT_TRUE(listed.count(inc.target))
        << "public header " << inc.file << " includes " << inc.target << ", which is not public";
}
