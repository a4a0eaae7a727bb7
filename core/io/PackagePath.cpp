// package:// and file:// resolution for URDF resources.
#include "io/PackagePath.h"

#include "util/Error.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace graspbox
{

namespace fs = std::filesystem;

namespace
{

bool startsWith(const std::string& s, const std::string& prefix)
{
  return s.compare(0, prefix.size(), prefix) == 0;
}

int hexValue(char c)
{
  if (c >= '0' && c <= '9')
    return c - '0';
  if (c >= 'a' && c <= 'f')
    return c - 'a' + 10;
  if (c >= 'A' && c <= 'F')
    return c - 'A' + 10;
  return -1;
}

// %XX escapes of a URI path; a malformed escape is kept literally.
std::string percentDecode(const std::string& s)
{
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    if (s[i] == '%' && i + 2 < s.size())
    {
      const int hi = hexValue(s[i + 1]), lo = hexValue(s[i + 2]);
      if (hi >= 0 && lo >= 0)
      {
        out.push_back(static_cast<char>(hi * 16 + lo));
        i += 2;
        continue;
      }
    }
    out.push_back(s[i]);
  }
  return out;
}

std::string joinNormal(const fs::path& base, const fs::path& rel)
{
  return (base / rel).lexically_normal().string();
}

std::string lastComponent(const std::string& dir)
{
  fs::path p = fs::path(dir).lexically_normal();
  if (p.filename().empty()) // trailing slash
    p = p.parent_path();
  return p.filename().string();
}

} // namespace

std::vector<std::string> packageSearchPath(
  const std::vector<std::string>& extra, bool useEnvironment)
{
  std::vector<std::string> dirs;
  auto add = [&dirs](const std::string& d)
  {
    if (d.empty())
      return;
    if (std::find(dirs.begin(), dirs.end(), d) == dirs.end())
      dirs.push_back(d);
  };
  for (const std::string& d : extra)
    add(d);
  if (useEnvironment)
  {
    if (const char* env = std::getenv("ROS_PACKAGE_PATH"); env && *env)
    {
      const std::string value = env;
      std::size_t start = 0;
      while (start <= value.size())
      {
        const std::size_t end = std::min(value.find(':', start), value.size());
        add(value.substr(start, end - start));
        start = end + 1;
      }
    }
  }
  return dirs;
}

std::string resolveResourcePath(
  const std::string& uri, const std::string& baseDir, const std::vector<std::string>& searchPath)
{
  if (uri.empty())
    throw InvalidArgument("empty file name");
  const fs::path base = baseDir.empty() ? fs::path(".") : fs::path(baseDir);

  if (startsWith(uri, "package://"))
  {
    const std::string rest = uri.substr(std::string("package://").size());
    const std::size_t slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? std::string() : rest.substr(slash + 1);
    if (name.empty())
      throw InvalidArgument("'" + uri + "' names no package");
    std::error_code ec;
    for (const std::string& dir : searchPath)
    {
      if (fs::is_directory(fs::path(dir) / name, ec))
        return joinNormal(fs::path(dir) / name, inside);
      if (lastComponent(dir) == name && fs::is_directory(dir, ec))
        return joinNormal(fs::path(dir), inside);
    }
    std::string searched;
    for (const std::string& dir : searchPath)
      searched += (searched.empty() ? "" : ":") + dir;
    throw InvalidArgument("package '" + name + "' of '" + uri + "' not found in " +
      (searched.empty()
          ? std::string("an empty package path") + " (pass --package-path or set ROS_PACKAGE_PATH)"
          : "'" + searched + "'"));
  }

  if (startsWith(uri, "file://"))
  {
    std::string path = percentDecode(uri.substr(std::string("file://").size()));
    if (startsWith(path, "localhost/"))
      path = path.substr(std::string("localhost").size());
    if (path.empty())
      throw InvalidArgument("'" + uri + "' names no file");
    if (fs::path(path).is_absolute())
      return fs::path(path).lexically_normal().string();
    return joinNormal(base, path);
  }

  const fs::path p(uri);
  if (p.is_absolute())
    return p.lexically_normal().string();
  return joinNormal(base, p);
}

} // namespace graspbox
