// loadMesh: assimp import, node transforms baked, all sub-meshes merged and welded.
#include "io/MeshLoader.h"

#include "io/MeshCache.h"
#include "io/MeshPrescan.h"
#include "util/Error.h"
#include "util/Log.h"

#include <assimp/BaseImporter.h>
#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/importerdesc.h>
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
#include <optional>
#include <set>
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

/// The texture files the materials name (embedded ones left out), each once, as written.
std::vector<std::string> namedTextures(const aiScene* scene)
{
  std::vector<std::string> named;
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
        if (std::find(named.begin(), named.end(), p) == named.end())
          named.push_back(p);
      }
    }
  }
  return named;
}

/// Those of `named` absent beside the mesh (relative names from `dir`).
std::vector<std::string> absentTextures(const std::vector<std::string>& named, const fs::path& dir)
{
  std::vector<std::string> missing;
  for (const std::string& p : named)
  {
    std::error_code ec;
    const fs::path full = fs::path(p).is_absolute() ? fs::path(p) : dir / p;
    if (!fs::exists(full, ec))
      missing.push_back(p);
  }
  return missing;
}

// Keeps in `importer` only the importers of the file's format (for glTF, the glTF 2.0 one): assimp
// would otherwise hand a file its importer declines to any other importer that recognises the
// content, and those formats are not bounded by the pre-scan.
void keepOnlyImporterFor(Assimp::Importer& importer, const std::string& ext)
{
  std::vector<Assimp::BaseImporter*> others;
  for (std::size_t i = 0; i < importer.GetImporterCount(); ++i)
  {
    const aiImporterDesc* desc = importer.GetImporterInfo(i);
    bool keep = false;
    if (desc && desc->mFileExtensions)
    {
      std::string list = std::string(" ") + desc->mFileExtensions + " ";
      keep = list.find(" " + ext.substr(1) + " ") != std::string::npos;
      if (ext == ".gltf" || ext == ".glb")
        keep = keep && std::string(desc->mName).find("glTF2") != std::string::npos;
    }
    if (!keep)
      others.push_back(importer.GetImporter(i));
  }
  for (Assimp::BaseImporter* other : others)
    if (importer.UnregisterLoader(other) == AI_SUCCESS)
      delete other;
}

/// Each mesh's primitive types as its faces have them (points, lines, triangles, polygons); a face
/// without indices (assimp's PLY reader made them of a binary file whose lists it misread) is a
/// load error.
void checkFacesAndPrimitiveTypes(aiScene* scene, const std::string& file)
{
  for (unsigned m = 0; m < scene->mNumMeshes; ++m)
  {
    aiMesh* mesh = scene->mMeshes[m];
    unsigned types = 0;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f)
    {
      const unsigned n = mesh->mFaces[f].mNumIndices;
      if (n == 0)
        throw LoadError(
          file, "cannot be read as a mesh: face " + std::to_string(f) + " has no vertices as read");
      types |= n == 1 ? aiPrimitiveType_POINT
        : n == 2      ? aiPrimitiveType_LINE
        : n == 3      ? aiPrimitiveType_TRIANGLE
                      : aiPrimitiveType_POLYGON;
    }
    mesh->mPrimitiveTypes = types;
  }
}

const aiScene* importScene(
  Assimp::Importer& importer, const std::string& file, const MeshLoadOptions& options)
{
  keepOnlyImporterFor(importer, lowerExtension(file));
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
    aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS | aiComponent_COLORS |
      aiComponent_TEXCOORDS | aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
      aiComponent_TEXTURES | aiComponent_LIGHTS | aiComponent_CAMERAS);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, !options.colladaUpAxis);
  // No aiProcess_JoinIdenticalVertices: mergeScene welds positions itself, and assimp's joining
  // took most of the load time of a large mesh (about 25 s and 2 GB for 1 M unindexed triangles).
  const unsigned steps =
    aiProcess_RemoveComponent | aiProcess_Triangulate | aiProcess_PreTransformVertices;
  const aiScene* scene = nullptr;
  try
  {
    // Read and validated first, the steps after: a reader may leave faces without indices (a
    // binary PLY did), on which the triangulation step asserts, an abort in the system's assimp;
    // refused here, and the primitive types recomputed from the faces.
    scene = importer.ReadFile(file, aiProcess_ValidateDataStructure);
    if (scene)
    {
      checkFacesAndPrimitiveTypes(const_cast<aiScene*>(scene), file);
      scene = importer.ApplyPostProcessing(steps);
    }
  }
  catch (const LoadError&)
  {
    throw;
  }
  catch (const std::exception& e)
  {
    throw LoadError(file, std::string("cannot be read as a mesh: ") + oneLine(e.what(), file));
  }
  if (!scene)
  {
    const std::string reason = oneLine(importer.GetErrorString(), file);
    throw LoadError(file,
      "cannot be read as a mesh: " +
        (reason.empty() ? std::string("unknown assimp error") : reason));
  }
  return scene;
}

// What assimp built, checked again against the limits (polygons are triangulated and instances
// copied by now), and every coordinate finite.
void checkScene(const aiScene* scene, const std::string& file, const MeshLoadOptions& options)
{
  std::uint64_t faces = 0, vertices = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m)
  {
    faces += scene->mMeshes[m]->mNumFaces;
    vertices += scene->mMeshes[m]->mNumVertices;
  }
  if (faces > options.limits.maxTriangles)
    throw LoadError(file,
      "more than " + std::to_string(options.limits.maxTriangles) +
        " triangles (InputLimits::maxTriangles): it has " + std::to_string(faces));
  if (vertices > options.limits.maxVertices)
    throw LoadError(file,
      "more than " + std::to_string(options.limits.maxVertices) +
        " vertices (InputLimits::maxVertices): it has " + std::to_string(vertices));
  // Counted by distinct position (bitwise): assimp repeats a vertex for every face that uses it.
  std::set<std::array<std::uint32_t, 3>> nonFiniteAt;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m)
  {
    const aiMesh* am = scene->mMeshes[m];
    for (unsigned v = 0; v < am->mNumVertices; ++v)
    {
      const aiVector3D& p = am->mVertices[v];
      const Eigen::Vector3d q = Eigen::Vector3d(p.x, p.y, p.z) * options.unitScale;
      if (q.allFinite())
        continue;
      std::array<std::uint32_t, 3> bits;
      std::memcpy(bits.data(), &p.x, 4);
      std::memcpy(bits.data() + 1, &p.y, 4);
      std::memcpy(bits.data() + 2, &p.z, 4);
      nonFiniteAt.insert(bits);
    }
  }
  const std::size_t nonFinite = nonFiniteAt.size();
  if (nonFinite > 0)
    throw LoadError(file,
      std::to_string(nonFinite) + (nonFinite == 1 ? " vertex has" : " vertices have") +
        " non-finite coordinates (NaN or inf)");
}

// All sub-meshes into one Mesh, positions welded.
Mesh mergeScene(const aiScene* scene, const MeshLoadOptions& options, MeshLoadStats& st)
{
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
  return mesh;
}

// Drops zero-area triangles: repeated vertices after welding, or collinear corners (relative to
// the size of the whole mesh, so that the test does not depend on units).
void dropDegenerateTriangles(Mesh& mesh, MeshLoadStats& st)
{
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
}

// Only the vertices some triangle uses, renumbered in order of first use.
void keepUsedVertices(Mesh& mesh)
{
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
  const std::string ext = lowerExtension(file);
  const auto& known = supportedMeshExtensions();
  return std::find(known.begin(), known.end(), ext) != known.end();
}

namespace
{

/// The file read by assimp, merged, welded and cleaned; the triangles may be none.
CachedMesh importMesh(const std::string& file, const MeshLoadOptions& options)
{
  Assimp::Importer importer; // no DefaultLogger is created: assimp stays silent
  const aiScene* scene = importScene(importer, file, options);
  checkScene(scene, file, options);
  CachedMesh out;
  out.stats.subMeshes = scene->mNumMeshes;
  out.mesh = mergeScene(scene, options, out.stats);
  dropDegenerateTriangles(out.mesh, out.stats);
  keepUsedVertices(out.mesh);
  out.textures = namedTextures(scene);
  return out;
}

} // namespace

Mesh loadMesh(const std::string& file, const MeshLoadOptions& options, MeshLoadStats* stats)
{
  if (!(std::isfinite(options.unitScale) && options.unitScale > 0.0))
    throw InvalidArgument(
      "mesh unit scale must be finite and > 0, got " + std::to_string(options.unitScale));
  if (!(std::isfinite(options.weldTolerance) && options.weldTolerance >= 0.0))
    throw InvalidArgument("mesh weld tolerance must be finite and >= 0");

  // Every count the file claims is checked against its size and the limits before assimp runs,
  // a cached copy or not.
  const MeshPrescan pre = prescanMesh(file, options.limits);
  // Collada and glTF may read other files (external buffers, instanced documents): never kept.
  const std::string ext = lowerExtension(file);
  const bool keep = ext == ".stl" || ext == ".ply" || ext == ".off" || ext == ".obj";
  const std::string key = keep ? meshCacheKey(file, pre.sideFiles, options) : std::string();
  std::optional<CachedMesh> cached = key.empty() ? std::nullopt : findCachedMesh(key);
  const CachedMesh loaded = cached ? std::move(*cached) : importMesh(file, options);

  MeshLoadStats local;
  MeshLoadStats& st = stats ? *stats : local;
  st = loaded.stats;
  st.missingTextures = absentTextures(loaded.textures, fs::path(file).parent_path());
  if (!st.missingTextures.empty())
  {
    std::string list;
    for (const std::string& t : st.missingTextures)
      list += (list.empty() ? "'" : ", '") + t + "'";
    log::warn(file + ": materials name absent texture files " + list + " (ignored)");
  }

  if (loaded.mesh.triangles.empty())
  {
    if (st.inputTriangles > 0)
      throw LoadError(
        file, "no triangles (all " + std::to_string(st.inputTriangles) + " are degenerate)");
    throw LoadError(file, "no triangles");
  }
  if (st.degenerateTriangles > 0)
    log::warn(file + ": dropped " + std::to_string(st.degenerateTriangles) +
      " degenerate (zero-area) triangle" + (st.degenerateTriangles == 1 ? "" : "s"));
  if (!key.empty() && !cached)
    storeCachedMesh(key, loaded);
  return loaded.mesh;
}

} // namespace graspbox
