#include "scene/PolyDataCache.h"

#include "scene/VtkMesh.h"

#include <vtkPolyData.h>

#include <map>
#include <mutex>

namespace graspbox::ui
{

namespace
{

struct Entry
{
  std::weak_ptr<const Mesh> mesh; ///< a freed mesh's address may come back for another one
  vtkSmartPointer<vtkPolyData> poly;
};

struct Cache
{
  std::mutex mutex;
  std::map<const Mesh*, Entry> entries;
  std::size_t sinceSweep = 0;
};

Cache& cache()
{
  static Cache c;
  return c;
}

/// Drops the entries of meshes that no longer exist (every 64 insertions: amortised).
void sweep(Cache& c)
{
  if (++c.sinceSweep < 64)
    return;
  c.sinceSweep = 0;
  for (auto it = c.entries.begin(); it != c.entries.end();)
    it = it->second.mesh.expired() ? c.entries.erase(it) : std::next(it);
}

} // namespace

vtkSmartPointer<vtkPolyData> sharedPolyData(const std::shared_ptr<const Mesh>& mesh)
{
  Cache& c = cache();
  {
    std::lock_guard<std::mutex> lock(c.mutex);
    const auto it = c.entries.find(mesh.get());
    if (it != c.entries.end() && it->second.mesh.lock() == mesh)
      return it->second.poly;
  }
  // Converted outside the lock: two threads may convert the same mesh at once; the first kept
  // wins and both results are equal.
  vtkSmartPointer<vtkPolyData> poly = toPolyData(*mesh);
  std::lock_guard<std::mutex> lock(c.mutex);
  Entry& e = c.entries[mesh.get()];
  if (e.mesh.lock() != mesh)
    e = { mesh, poly };
  sweep(c);
  return e.poly;
}

void preparePolyData(const RobotModel& model)
{
  for (const Link& l : model.links())
    for (const Geometry& g : l.visuals)
      if (g.kind == Geometry::Kind::Mesh && g.mesh)
        sharedPolyData(g.mesh);
}

std::size_t polyDataCacheSize()
{
  Cache& c = cache();
  std::lock_guard<std::mutex> lock(c.mutex);
  std::size_t n = 0;
  for (const auto& [key, e] : c.entries)
    n += !e.mesh.expired();
  return n;
}

} // namespace graspbox::ui
