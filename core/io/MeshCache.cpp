#include "io/MeshCache.h"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <list>
#include <memory>
#include <mutex>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

namespace graspbox
{

namespace
{

namespace fs = std::filesystem;

constexpr std::size_t kMaxBytes = std::size_t(256) << 20;
constexpr std::size_t kMaxEntries = 4096;   // a robot has tens of meshes; a fuzzer millions
constexpr std::size_t kEntryOverhead = 256; // bytes of a slot besides its mesh and key

/// "path|size|hash of the content" of one file, "" when it cannot be read. The content, not the
/// modification time: a file rewritten within the file system's clock tick keeps its time.
std::string stamp(const std::string& file)
{
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(fs::path(file), ec);
  if (ec)
    return {};
  std::ifstream in(canonical, std::ios::binary);
  if (!in)
    return {};
  // 64 KiB pieces, not initialised: a zeroed 1 MiB buffer per load (mapped, cleared and, under
  // AddressSanitizer, filled) cost more than parsing a small file.
  constexpr std::size_t kPiece = std::size_t(1) << 16;
  const std::unique_ptr<char[]> buf(new char[kPiece]);
  std::uint64_t size = 0, hash = 1469598103934665603ull;
  while (in)
  {
    in.read(buf.get(), static_cast<std::streamsize>(kPiece));
    const std::size_t n = static_cast<std::size_t>(in.gcount());
    size += n;
    hash =
      (hash ^ std::hash<std::string_view>()(std::string_view(buf.get(), n))) * 1099511628211ull;
  }
  return canonical.string() + "|" + std::to_string(size) + "|" + std::to_string(hash);
}

std::string hexDouble(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

/// What an entry holds: its mesh, its key and the slot around them.
std::size_t bytesOf(const std::string& key, const CachedMesh& e)
{
  std::size_t texts = key.size();
  for (const std::string& t : e.textures)
    texts += t.size();
  return e.mesh.vertices.size() * sizeof(Eigen::Vector3d) +
    e.mesh.triangles.size() * sizeof(Eigen::Vector3i) + texts + kEntryOverhead;
}

struct Cache
{
  std::mutex mutex;
  std::list<std::string> recent; ///< most recently used first
  struct Slot
  {
    CachedMesh entry;
    std::list<std::string>::iterator at;
  };
  std::unordered_map<std::string, Slot> slots;
  MeshCacheCounts counts;

  void evict()
  {
    while ((counts.bytes > kMaxBytes || slots.size() > kMaxEntries) && !recent.empty())
    {
      const auto it = slots.find(recent.back());
      counts.bytes -= bytesOf(it->first, it->second.entry);
      slots.erase(it);
      recent.pop_back();
    }
    counts.entries = slots.size();
  }
};

Cache& cache()
{
  static Cache c;
  return c;
}

} // namespace

std::string meshCacheKey(const std::string& file, const std::vector<std::string>& sideFiles,
  const MeshLoadOptions& options)
{
  std::string key = stamp(file);
  if (key.empty())
    return {};
  for (const std::string& side : sideFiles)
  {
    const std::string s = stamp(side);
    if (s.empty())
      return {};
    key += "|" + s;
  }
  const InputLimits& l = options.limits;
  return key + "|" + hexDouble(options.unitScale) + "|" + hexDouble(options.weldTolerance) + "|" +
    (options.colladaUpAxis ? "up" : "-") + "|" + std::to_string(l.maxMeshFileBytes) + "|" +
    std::to_string(l.maxTriangles) + "|" + std::to_string(l.maxVertices) + "|" +
    std::to_string(l.maxMaterialFileBytes);
}

std::optional<CachedMesh> findCachedMesh(const std::string& key)
{
  Cache& c = cache();
  std::lock_guard<std::mutex> lock(c.mutex);
  const auto it = c.slots.find(key);
  if (it == c.slots.end())
  {
    ++c.counts.misses;
    return std::nullopt;
  }
  ++c.counts.hits;
  c.recent.splice(c.recent.begin(), c.recent, it->second.at);
  return it->second.entry;
}

void storeCachedMesh(const std::string& key, const CachedMesh& entry)
{
  if (bytesOf(key, entry) > kMaxBytes)
    return;
  Cache& c = cache();
  std::lock_guard<std::mutex> lock(c.mutex);
  if (c.slots.count(key))
    return; // another thread stored it first
  c.recent.push_front(key);
  c.slots.emplace(key, Cache::Slot{ entry, c.recent.begin() });
  c.counts.bytes += bytesOf(key, entry);
  c.evict();
}

MeshCacheCounts meshCacheCounts()
{
  Cache& c = cache();
  std::lock_guard<std::mutex> lock(c.mutex);
  return c.counts;
}

void clearMeshCache()
{
  Cache& c = cache();
  std::lock_guard<std::mutex> lock(c.mutex);
  c.slots.clear();
  c.recent.clear();
  c.counts = {};
}

} // namespace graspbox
