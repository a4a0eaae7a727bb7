// loadMesh: assimp import, node transforms baked, all sub-meshes merged and welded.
#include "io/MeshLoader.h"

#include "util/Error.h"
#include "util/Log.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unordered_map>

namespace graspbox
{

namespace fs = std::filesystem;

namespace
{

std::string lowerExtension(const std::string& file)
{
  std::string ext = fs::path(file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Assimp's messages may span lines, quote raw file bytes and repeat the path; a LoadError is one
// short printable line.
std::string oneLine(const std::string& in, const std::string& file)
{
  std::string s = in;
  for (std::size_t at; !file.empty() && (at = s.find(file)) != std::string::npos;)
    s.replace(at, file.size(), "the file");
  std::string out;
  for (char c : s)
  {
    const bool printable = static_cast<unsigned char>(c) >= 0x20 && c != 0x7f;
    if (!printable || (c == '?' && !out.empty() && out.back() == '?'))
      c = ' ';
    if (c == ' ' && (out.empty() || out.back() == ' '))
      continue;
    out.push_back(c);
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == '.'))
    out.pop_back();
  if (out.size() > 160)
    out = out.substr(0, 157) + "...";
  return out;
}

// Assimp regroups the vertices of an ASCII STL by three, whatever the facets say, so a facet with
// two or four vertices yields shifted triangles instead of an error. This pass rejects such a file.
// Returns "" when the file is binary or its facets are all triangles.
std::string asciiStlFault(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  std::string head(84, '\0');
  in.read(head.data(), 84);
  const std::streamsize got = in.gcount();
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (got == 84)
  {
    std::uint32_t count = 0;
    std::memcpy(&count, head.data() + 80, 4);
    if (size == 84 + 50 * static_cast<std::uint64_t>(count))
      return ""; // a consistent binary STL, whatever its header says
  }
  std::size_t first = head.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || head.compare(first, 5, "solid") != 0)
    return ""; // binary
  in.clear();
  in.seekg(0);
  std::string token;
  std::size_t facet = 0;
  int vertices = -1; // -1: outside a loop
  while (in >> token)
  {
    if (token == "facet")
      ++facet;
    else if (token == "loop")
      vertices = 0;
    else if (token == "vertex" && vertices >= 0)
      ++vertices;
    else if (token == "endloop")
    {
      if (vertices != 3)
        return "facet " + std::to_string(facet) + " has " + std::to_string(vertices) +
          " vertices, an STL facet needs 3";
      vertices = -1;
    }
  }
  return "";
}

struct PositionHash
{
  std::size_t operator()(const std::array<double, 3>& p) const
  {
    std::size_t h = 1469598103934665603ull;
    for (double d : p)
    {
      std::uint64_t bits;
      std::memcpy(&bits, &d, sizeof bits);
      h ^= bits + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    }
    return h;
  }
};

// Welds positions: exact (bitwise after turning -0 into +0) or within a tolerance on a grid.
class Welder
{
public:
  explicit Welder(double tolerance)
    : tol_(tolerance)
  {
  }

  int add(const Eigen::Vector3d& p, std::vector<Eigen::Vector3d>& out)
  {
    if (tol_ <= 0.0)
    {
      const std::array<double, 3> key{ p.x() + 0.0, p.y() + 0.0, p.z() + 0.0 };
      auto [it, inserted] = exact_.emplace(key, static_cast<int>(out.size()));
      if (inserted)
        out.push_back(p);
      return it->second;
    }
    const std::array<double, 3> cell = cellOf(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
        {
          const std::array<double, 3> c{ cell[0] + dx, cell[1] + dy, cell[2] + dz };
          auto found = grid_.find(c);
          if (found == grid_.end())
            continue;
          for (int i : found->second)
            if ((out[i] - p).norm() <= tol_)
              return i;
        }
    const int index = static_cast<int>(out.size());
    out.push_back(p);
    grid_[cell].push_back(index);
    return index;
  }

private:
  std::array<double, 3> cellOf(const Eigen::Vector3d& p) const
  {
    return { std::floor(p.x() / tol_) + 0.0, std::floor(p.y() / tol_) + 0.0,
      std::floor(p.z() / tol_) + 0.0 };
  }

  double tol_;
  std::unordered_map<std::array<double, 3>, int, PositionHash> exact_;
  std::unordered_map<std::array<double, 3>, std::vector<int>, PositionHash> grid_;
};

std::vector<std::string> absentTextures(const aiScene* scene, const fs::path& dir)
{
  std::vector<std::string> missing;
  for (unsigned m = 0; m < scene->mNumMaterials; ++m)
  {
    const aiMaterial* mat = scene->mMaterials[m];
    for (int t = aiTextureType_NONE; t <= aiTextureType_UNKNOWN; ++t)
    {
      const auto type = static_cast<aiTextureType>(t);
      for (unsigned k = 0; k < mat->GetTextureCount(type); ++k)
      {
        aiString path;
        if (mat->GetTexture(type, k, &path) != AI_SUCCESS || path.length == 0)
          continue;
        std::string p = path.C_Str();
        if (p[0] == '*') // embedded
          continue;
        std::replace(p.begin(), p.end(), '\\', '/');
        std::error_code ec;
        const fs::path full = fs::path(p).is_absolute() ? fs::path(p) : dir / p;
        if (!fs::exists(full, ec) && std::find(missing.begin(), missing.end(), p) == missing.end())
          missing.push_back(p);
      }
    }
  }
  return missing;
}

} // namespace

EdgeReport checkEdges(const Mesh& mesh)
{
  // Per undirected edge (lo, hi): uses lo->hi and hi->lo.
  std::unordered_map<std::uint64_t, std::array<std::uint32_t, 2>> uses;
  uses.reserve(mesh.triangles.size() * 2);
  for (const Eigen::Vector3i& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t a = static_cast<std::uint32_t>(t[k]);
      const std::uint32_t b = static_cast<std::uint32_t>(t[(k + 1) % 3]);
      if (a == b)
        continue;
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
      ++uses[key][a < b ? 0 : 1];
    }
  EdgeReport r;
  r.edges = uses.size();
  for (const auto& [key, n] : uses)
  {
    if (n[0] != n[1])
      ++r.boundaryEdges;
    if (n[0] + n[1] > 2)
      ++r.nonManifoldEdges;
  }
  return r;
}

bool isMeshFileName(const std::string& file)
{
  static const char* const known[] = { ".stl", ".obj", ".ply", ".off", ".dae", ".gltf", ".glb",
    ".fbx", ".3ds", ".x3d", ".wrl", ".ase", ".lwo", ".ms3d", ".blend", ".3mf", ".amf", ".smd" };
  const std::string ext = lowerExtension(file);
  return std::any_of(std::begin(known), std::end(known), [&](const char* k) { return ext == k; });
}

Mesh loadMesh(const std::string& file, const MeshLoadOptions& options, MeshLoadStats* stats)
{
  if (!(std::isfinite(options.unitScale) && options.unitScale > 0.0))
    throw InvalidArgument(
      "mesh unit scale must be finite and > 0, got " + std::to_string(options.unitScale));
  if (!(std::isfinite(options.weldTolerance) && options.weldTolerance >= 0.0))
    throw InvalidArgument("mesh weld tolerance must be finite and >= 0");

  std::error_code ec;
  if (!fs::exists(file, ec))
    throw LoadError(file, "no such file");
  if (!fs::is_regular_file(file, ec))
    throw LoadError(file, "not a regular file");
  {
    std::ifstream probe(file, std::ios::binary);
    if (!probe)
      throw LoadError(file, "cannot be opened for reading");
  }
  if (fs::file_size(file, ec) == 0)
    throw LoadError(file, "empty file (no triangles)");

  if (lowerExtension(file) == ".stl")
    if (const std::string fault = asciiStlFault(file); !fault.empty())
      throw LoadError(file, "malformed ASCII STL: " + fault);

  Assimp::Importer importer; // no DefaultLogger is created: assimp stays silent
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
    aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS | aiComponent_COLORS |
      aiComponent_TEXCOORDS | aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
      aiComponent_TEXTURES | aiComponent_LIGHTS | aiComponent_CAMERAS);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, !options.colladaUpAxis);
  const unsigned flags = aiProcess_RemoveComponent | aiProcess_Triangulate |
    aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
    aiProcess_ValidateDataStructure;
  const aiScene* scene = nullptr;
  try
  {
    scene = importer.ReadFile(file, flags);
  }
  catch (const std::exception& e)
  {
    throw LoadError(file, std::string("cannot be read as a mesh: ") + oneLine(e.what(), file));
  }
  if (!scene)
  {
    const std::string reason = oneLine(importer.GetErrorString(), file);
    const std::string ext = lowerExtension(file);
    if (!ext.empty() && !importer.IsExtensionSupported(ext))
      throw LoadError(file,
        "unsupported mesh format '" + ext + "'" +
          (reason.empty() ? std::string() : " (" + reason + ")"));
    throw LoadError(file,
      "cannot be read as a mesh: " +
        (reason.empty() ? std::string("unknown assimp error") : reason));
  }

  MeshLoadStats local;
  MeshLoadStats& st = stats ? *stats : local;
  st = MeshLoadStats{};
  st.subMeshes = scene->mNumMeshes;

  // Non-finite coordinates are rejected before anything else.
  std::size_t nonFinite = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m)
  {
    const aiMesh* am = scene->mMeshes[m];
    for (unsigned v = 0; v < am->mNumVertices; ++v)
    {
      const aiVector3D& p = am->mVertices[v];
      const Eigen::Vector3d q = Eigen::Vector3d(p.x, p.y, p.z) * options.unitScale;
      if (!q.allFinite())
        ++nonFinite;
    }
  }
  if (nonFinite > 0)
    throw LoadError(file,
      std::to_string(nonFinite) + (nonFinite == 1 ? " vertex has" : " vertices have") +
        " non-finite coordinates (NaN or inf)");

  Mesh mesh;
  Welder welder(options.weldTolerance);
  std::size_t inputVertices = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m)
  {
    const aiMesh* am = scene->mMeshes[m];
    inputVertices += am->mNumVertices;
    std::vector<int> map(am->mNumVertices);
    for (unsigned v = 0; v < am->mNumVertices; ++v)
    {
      const aiVector3D& p = am->mVertices[v];
      map[v] = welder.add(Eigen::Vector3d(p.x, p.y, p.z) * options.unitScale, mesh.vertices);
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f)
    {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3)
        continue; // points and lines carry no surface
      ++st.inputTriangles;
      const Eigen::Vector3i t(map[face.mIndices[0]], map[face.mIndices[1]], map[face.mIndices[2]]);
      mesh.triangles.push_back(t);
    }
  }
  st.weldedVertices = inputVertices - mesh.vertices.size();

  // Drop zero-area triangles: repeated vertices after welding, or collinear corners (relative to
  // the size of the whole mesh, so that the test does not depend on units).
  double diag2 = 0.0;
  if (!mesh.vertices.empty())
  {
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3d& v : mesh.vertices)
      box.extend(v);
    diag2 = box.diagonal().squaredNorm();
  }
  const double minCross = 1e-14 * diag2;
  std::vector<Eigen::Vector3i> kept;
  kept.reserve(mesh.triangles.size());
  for (const Eigen::Vector3i& t : mesh.triangles)
  {
    const bool repeated = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const double cross = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).norm();
    if (repeated || !(cross > minCross))
      ++st.degenerateTriangles;
    else
      kept.push_back(t);
  }
  mesh.triangles.swap(kept);

  // Compact: only vertices some triangle uses.
  std::vector<int> remap(mesh.vertices.size(), -1);
  std::vector<Eigen::Vector3d> used;
  used.reserve(mesh.vertices.size());
  for (Eigen::Vector3i& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
    {
      int& r = remap[t[k]];
      if (r < 0)
      {
        r = static_cast<int>(used.size());
        used.push_back(mesh.vertices[t[k]]);
      }
      t[k] = r;
    }
  mesh.vertices.swap(used);

  st.missingTextures = absentTextures(scene, fs::path(file).parent_path());
  if (!st.missingTextures.empty())
  {
    std::string list;
    for (const std::string& t : st.missingTextures)
      list += (list.empty() ? "'" : ", '") + t + "'";
    log::warn(file + ": materials name absent texture files " + list + " (ignored)");
  }

  if (mesh.triangles.empty())
  {
    if (st.inputTriangles > 0)
      throw LoadError(
        file, "no triangles (all " + std::to_string(st.inputTriangles) + " are degenerate)");
    throw LoadError(file, "no triangles");
  }
  if (st.degenerateTriangles > 0)
    log::warn(file + ": dropped " + std::to_string(st.degenerateTriangles) +
      " degenerate (zero-area) triangle" + (st.degenerateTriangles == 1 ? "" : "s"));
  return mesh;
}

} // namespace graspbox
