#include "collision/SelfCollisionCache.h"

#include "collision/SelfCollisionFilter.h"
#include "model/RobotFingerprint.h"
#include "util/AtomicFile.h"
#include "util/Log.h"
#include "util/Random.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace graspbox
{

namespace fs = std::filesystem;

namespace
{

constexpr const char* kHeader = "graspbox-self-collision 2";

std::string envOr(const char* name)
{
  const char* v = std::getenv(name);
  return v && *v ? std::string(v) : std::string();
}

/// The pairs of `file` by link name, or false when it is missing or does not fit `robot`.
bool readPairs(
  const std::string& file, const RobotModel& robot, std::vector<std::pair<int, int>>& out)
{
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line) || line != kHeader)
    return false;
  out.clear();
  while (std::getline(in, line))
  {
    std::istringstream words(line);
    std::string a, b, extra;
    if (!(words >> a >> b) || (words >> extra))
      return false;
    const int ia = robot.linkIndex(a), ib = robot.linkIndex(b);
    if (ia < 0 || ib < 0 || ia >= ib)
      return false;
    out.emplace_back(ia, ib);
  }
  return true;
}

} // namespace

std::string selfCollisionCacheDir()
{
  if (envOr("GRASPBOX_NO_CACHE") == "1")
    return "";
  fs::path dir;
  if (const std::string d = envOr("GRASPBOX_CACHE_DIR"); !d.empty())
    dir = d;
  else if (const std::string x = envOr("XDG_CACHE_HOME"); !x.empty())
    dir = fs::path(x) / "graspbox";
  else if (const std::string h = envOr("HOME"); !h.empty())
    dir = fs::path(h) / ".cache" / "graspbox";
  else
    return "";
  return (dir / "self-collision").string();
}

std::vector<std::pair<int, int>> cachedAlwaysIgnoredPairs(
  const RobotModel& robot, std::uint64_t seed, int samples)
{
  const std::string dir = selfCollisionCacheDir();
  std::string file;
  if (!dir.empty())
  {
    std::ostringstream name;
    name << std::hex << robotFingerprint(robot) << "-" << seed << "-" << std::dec << samples
         << ".pairs";
    file = (fs::path(dir) / name.str()).string();
    std::vector<std::pair<int, int>> pairs;
    if (readPairs(file, robot, pairs))
      return pairs;
  }
  Random rng(seed);
  const std::vector<std::pair<int, int>> pairs = computeAlwaysIgnoredPairs(robot, rng, samples);
  if (file.empty())
    return pairs;
  std::string text = std::string(kHeader) + "\n";
  for (const auto& [a, b] : pairs)
    text += robot.link(a).name + " " + robot.link(b).name + "\n";
  try
  {
    std::error_code ec;
    fs::create_directories(dir, ec);
    writeFileAtomically(file, text);
  }
  catch (const std::exception& e)
  {
    log::debug(std::string("self-collision cache not written: ") + e.what());
  }
  return pairs;
}

} // namespace graspbox
