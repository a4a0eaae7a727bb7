#include "util/Paths.h"

#include "util/Error.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace graspbox
{
namespace fs = std::filesystem;

std::string executablePath()
{
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : p.string();
}

std::string resourceDir()
{
  if (const char* env = std::getenv("GRASPBOX_DATA_DIR"); env && *env)
  {
    if (!fs::is_directory(env))
      throw Error(std::string("GRASPBOX_DATA_DIR: not a folder: ") + env);
    return fs::path(env).lexically_normal().string();
  }
  const std::string exe = executablePath();
  if (!exe.empty())
  {
    const fs::path dir = fs::path(exe).parent_path().parent_path() / "share" / "graspbox";
    std::error_code ec;
    if (fs::is_directory(dir, ec))
      return dir.lexically_normal().string();
  }
  throw Error("cannot find Graspbox's resources: set GRASPBOX_DATA_DIR or install under "
              "<prefix>/share/graspbox");
}

std::string resourcePath(const std::string& relative)
{
  return resourceDir() + "/" + relative;
}

} // namespace graspbox
