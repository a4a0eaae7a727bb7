#pragma once
// Meshes loaded in this process, kept for the next load of the same file with the same options:
// a robot composed again (the New Hand wizard's preview, its robot page and its Finish; a scene
// reopened) reuses its meshes instead of parsing them again. A file is the same while its path,
// size and content (a 64-bit hash), and those of the material libraries it reads, are; only
// formats that read no other file for their geometry are kept (STL, PLY, OFF, OBJ: an OBJ's
// material libraries name textures only). At most 4,096 meshes and 256 MiB (vertices, triangles,
// keys), the least recently used dropped first. Thread safe. loadMesh (io/MeshLoader.h) is its only
// user: what it returns, reports and logs is the same with or without a cached copy.
#include "geometry/Mesh.h"
#include "io/MeshLoader.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace graspbox
{

struct CachedMesh
{
  Mesh mesh;
  MeshLoadStats stats;               ///< missingTextures left empty: checked again on each load
  std::vector<std::string> textures; ///< texture files the materials name, as written
};

/// The cache key of `file` (and its side files, e.g. an OBJ's material libraries) loaded with
/// `options`; "" when its identity cannot be read. Only for formats that read no other file for
/// their geometry (loadMesh asks for STL, PLY, OFF and OBJ only).
std::string meshCacheKey(const std::string& file, const std::vector<std::string>& sideFiles,
  const MeshLoadOptions& options);
std::optional<CachedMesh> findCachedMesh(const std::string& key);
void storeCachedMesh(const std::string& key, const CachedMesh& entry);

struct MeshCacheCounts
{
  std::size_t hits = 0, misses = 0, entries = 0, bytes = 0;
};
MeshCacheCounts meshCacheCounts();
/// Drops every entry and zeroes the counts.
void clearMeshCache();

} // namespace graspbox
