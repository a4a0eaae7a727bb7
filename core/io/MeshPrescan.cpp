// prescanMesh: the file's size, its extension among the formats the project can bound, then the
// format's own pre-scan.
#include "io/MeshPrescan.h"

#include "io/ColladaPrescan.h"
#include "io/GltfPrescan.h"
#include "io/MeshFormatScans.h"
#include "util/Error.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace graspbox
{

const std::vector<std::string>& supportedMeshExtensions()
{
  static const std::vector<std::string> extensions{ ".stl", ".obj", ".ply", ".off", ".dae", ".gltf",
    ".glb" };
  return extensions;
}

std::string supportedMeshFormatList()
{
  std::string out;
  for (const std::string& e : supportedMeshExtensions())
    out += (out.empty() ? "" : ", ") + e.substr(1);
  return out;
}

MeshPrescan prescanMesh(const std::string& file, const InputLimits& limits)
{
  std::string ext = std::filesystem::path(file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const auto& known = supportedMeshExtensions();
  if (std::find(known.begin(), known.end(), ext) == known.end())
    throw LoadError(
      file, "unsupported mesh format '" + ext + "' (supported: " + supportedMeshFormatList() + ")");
  const std::uint64_t size =
    checkFileSize(file, limits.maxMeshFileBytes, "mesh", "maxMeshFileBytes");
  if (size == 0)
    throw LoadError(file, "empty file (no triangles)");
  if (ext == ".stl")
    return prescanStl(file, size, limits);
  if (ext == ".obj")
    return prescanObj(file, size, limits);
  if (ext == ".ply")
    return prescanPly(file, size, limits);
  if (ext == ".off")
    return prescanOff(file, size, limits);
  if (ext == ".dae")
    return prescanCollada(file, size, limits);
  return prescanGltf(file, size, limits);
}

} // namespace graspbox
