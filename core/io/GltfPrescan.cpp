// glTF 2.0 pre-scan (.gltf and .glb): the JSON is bounded (io/JsonBounds.h) and parsed, then every
// buffer is checked against the bytes that back it (data URI, external file or GLB chunk), every
// buffer view against its buffer, every accessor against its buffer view, and the triangles of the
// scene are counted with node instancing expanded (cycles refused), before assimp reads the file.
#include "io/GltfPrescan.h"

#include "io/JsonBounds.h"
#include "io/MeshFormatScans.h"
#include "util/Error.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <vector>

namespace graspbox
{

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace
{

std::uint64_t addSat(std::uint64_t a, std::uint64_t b)
{
  return b > UINT64_MAX - a ? UINT64_MAX : a + b;
}

std::uint64_t mulSat(std::uint64_t a, std::uint64_t b)
{
  return a != 0 && b > UINT64_MAX / a ? UINT64_MAX : a * b;
}

class GltfCheck
{
public:
  GltfCheck(std::string file, const InputLimits& limits)
    : file_(std::move(file))
    , limits_(limits)
  {
  }

  [[noreturn]] void fail(const std::string& fault) const
  {
    throw LoadError(file_, "glTF " + fault);
  }

  // The JSON text and the length of the binary chunk of a .glb (0 for a .gltf).
  std::string readJson(std::uint64_t size, bool glb)
  {
    if (!glb)
      return readBoundedFile(file_, limits_.maxJsonBytes, "glTF", "maxJsonBytes");
    std::ifstream in(file_, std::ios::binary);
    std::uint32_t h[5] = {};
    in.read(reinterpret_cast<char*>(h), sizeof h);
    if (in.gcount() != sizeof h || std::memcmp(h, "glTF", 4) != 0)
      fail("binary (.glb) without the 'glTF' header");
    if (h[2] != size)
      fail("binary header claims " + std::to_string(h[2]) + " bytes but the file has " +
        std::to_string(size) + " bytes");
    if (h[4] != 0x4E4F534Au || h[3] > size - 20)
      fail("binary JSON chunk claims " + std::to_string(h[3]) + " bytes but the file has " +
        std::to_string(size) + " bytes");
    if (h[3] > limits_.maxJsonBytes)
      fail("JSON chunk of " + std::to_string(h[3]) + " bytes, more than the limit of " +
        std::to_string(limits_.maxJsonBytes) + " bytes (InputLimits::maxJsonBytes)");
    std::string json(h[3], '\0');
    in.read(json.data(), h[3]);
    const std::uint64_t next = 20ull + h[3];
    std::uint32_t bin[2] = {};
    if (next + 8 <= size && in.read(reinterpret_cast<char*>(bin), sizeof bin))
    {
      if (bin[0] > size - next - 8)
        fail("binary BIN chunk claims " + std::to_string(bin[0]) + " bytes but only " +
          std::to_string(size - next - 8) + " follow");
      binBytes_ = bin[0];
    }
    return json;
  }

  MeshPrescan check(const Json& root, std::uint64_t size)
  {
    buffers(root);
    views(root);
    accessors(root);
    meshes(root);
    MeshPrescan p{ "glTF", size, 0, 0 };
    std::vector<int> state(nodeList(root).size(), 0);
    std::vector<std::uint64_t> memo(state.size(), 0);
    for (int n : rootNodes(root))
      p.triangles = addSat(p.triangles, nodeTriangles(root, n, 0, state, memo));
    for (const auto& m : meshVertices_)
      p.vertices = addSat(p.vertices, m);
    checkMeshCounts(file_, "glTF scene", p.triangles, p.vertices, limits_);
    return p;
  }

private:
  static const Json& list(const Json& root, const char* key)
  {
    static const Json empty = Json::array();
    const auto it = root.find(key);
    if (it == root.end())
      return empty;
    return *it;
  }
  const Json& nodeList(const Json& root) const
  {
    return list(root, "nodes");
  }
  std::uint64_t count(const Json& j, const char* key, std::uint64_t fallback) const
  {
    const auto it = j.find(key);
    if (it == j.end())
      return fallback;
    if (!it->is_number_unsigned() && !(it->is_number_integer() && it->get<std::int64_t>() >= 0))
      fail(std::string("'") + key + "' must be a non-negative integer");
    return it->get<std::uint64_t>();
  }

  std::uint64_t dataUriBytes(const std::string& uri) const
  {
    const std::size_t comma = uri.find(',');
    if (comma == std::string::npos)
      return 0;
    const std::uint64_t chars = uri.size() - comma - 1;
    if (uri.rfind(";base64", comma) == std::string::npos)
      return chars;
    std::uint64_t padding = 0;
    for (std::size_t i = uri.size(); i > comma + 1 && uri[i - 1] == '='; --i)
      ++padding;
    return chars / 4 * 3 - std::min<std::uint64_t>(padding, 2);
  }

  void buffers(const Json& root)
  {
    const Json& bs = list(root, "buffers");
    for (std::size_t i = 0; i < bs.size(); ++i)
    {
      const std::uint64_t length = count(bs[i], "byteLength", 0);
      std::uint64_t backed = binBytes_;
      std::string source = "the binary chunk";
      if (bs[i].contains("uri"))
      {
        const std::string uri = bs[i]["uri"].get<std::string>();
        if (uri.rfind("data:", 0) == 0)
        {
          backed = dataUriBytes(uri);
          source = "its data URI";
        }
        else
          backed = externalBytes(uri, source);
      }
      else if (i != 0)
        backed = 0;
      if (length > backed)
        fail("buffer " + std::to_string(i) + " claims " + std::to_string(length) + " bytes but " +
          source + " has " + std::to_string(backed));
      bufferBytes_.push_back(length);
    }
  }

  std::uint64_t externalBytes(const std::string& uri, std::string& source) const
  {
    const fs::path path = fs::path(file_).parent_path() / uri;
    source = "file '" + uri + "'";
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
      fail("buffer file '" + uri + "' not found or not a regular file");
    const std::uint64_t bytes = fs::file_size(path, ec);
    if (bytes > limits_.maxMeshFileBytes)
      fail("buffer file '" + uri + "' is " + std::to_string(bytes) +
        " bytes, more than the limit of " + std::to_string(limits_.maxMeshFileBytes) +
        " bytes (InputLimits::maxMeshFileBytes)");
    return bytes;
  }

  void views(const Json& root)
  {
    const Json& vs = list(root, "bufferViews");
    for (std::size_t i = 0; i < vs.size(); ++i)
    {
      const std::uint64_t b = count(vs[i], "buffer", UINT64_MAX);
      if (b >= bufferBytes_.size())
        fail("buffer view " + std::to_string(i) + " names no buffer");
      const std::uint64_t end =
        addSat(count(vs[i], "byteOffset", 0), count(vs[i], "byteLength", 0));
      if (end > bufferBytes_[b])
        fail("buffer view " + std::to_string(i) + " ends at byte " + std::to_string(end) +
          " of buffer " + std::to_string(b) + ", which has " + std::to_string(bufferBytes_[b]));
      viewBytes_.push_back(count(vs[i], "byteLength", 0));
      viewStride_.push_back(count(vs[i], "byteStride", 0));
    }
  }

  void accessors(const Json& root)
  {
    static const std::map<std::string, std::uint64_t> components{ { "SCALAR", 1 }, { "VEC2", 2 },
      { "VEC3", 3 }, { "VEC4", 4 }, { "MAT2", 4 }, { "MAT3", 9 }, { "MAT4", 16 } };
    const Json& as = list(root, "accessors");
    for (std::size_t i = 0; i < as.size(); ++i)
    {
      const std::string where = "accessor " + std::to_string(i);
      const Json& a = as[i];
      if (a.contains("sparse"))
        fail(where + " is sparse (not supported)");
      const std::uint64_t type = count(a, "componentType", 0);
      const std::uint64_t bytes = type == 5120 || type == 5121 ? 1
        : type == 5122 || type == 5123                         ? 2
        : type == 5125 || type == 5126                         ? 4
                                                               : 0;
      const auto c = components.find(a.value("type", std::string()));
      if (bytes == 0 || c == components.end())
        fail(where + " has an unknown component type or type");
      const std::uint64_t element = bytes * c->second;
      const std::uint64_t n = count(a, "count", 0);
      const std::uint64_t v = count(a, "bufferView", UINT64_MAX);
      if (v == UINT64_MAX)
        fail(where + " has no buffer view (not supported)");
      if (v >= viewBytes_.size())
        fail(where + " names no buffer view");
      const std::uint64_t stride = viewStride_[v] ? viewStride_[v] : element;
      const std::uint64_t need =
        n == 0 ? 0 : addSat(addSat(count(a, "byteOffset", 0), mulSat(n - 1, stride)), element);
      if (need > viewBytes_[v])
        fail(where + " claims " + std::to_string(n) + " elements (" + std::to_string(need) +
          " bytes) but its buffer view has " + std::to_string(viewBytes_[v]) + " bytes");
      accessorCount_.push_back(n);
    }
  }

  std::uint64_t accessorCount(const Json& index) const
  {
    if (!index.is_number_unsigned() || index.get<std::uint64_t>() >= accessorCount_.size())
      fail("a primitive names no accessor");
    return accessorCount_[index.get<std::size_t>()];
  }

  void meshes(const Json& root)
  {
    for (const Json& m : list(root, "meshes"))
    {
      std::uint64_t triangles = 0, vertices = 0;
      for (const Json& p : list(m, "primitives"))
      {
        // assimp 5.2's glTF importer crashes on a primitive without positions, and on a strip or
        // fan with fewer corners than one segment or triangle needs (its counts underflow).
        const Json& attributes = list(p, "attributes");
        if (!attributes.is_object() || !attributes.contains("POSITION"))
          fail("a mesh primitive has no POSITION attribute");
        const std::uint64_t positions = accessorCount(attributes["POSITION"]);
        const std::uint64_t corners =
          p.contains("indices") ? accessorCount(p["indices"]) : positions;
        const std::uint64_t mode = count(p, "mode", 4);
        // Line loops crash it outright (fuzzing found two, tests/fuzz/regressions/mesh_gltf/ and
        // mesh_glb/): refused; a loop has no triangles to grasp anyway.
        if (mode == 2)
          fail("a mesh primitive is a line loop (mode 2): not supported");
        const std::uint64_t least = mode == 3 ? 2 : mode == 5 || mode == 6 ? 3 : 0;
        if (corners < least)
          fail("a mesh primitive of mode " + std::to_string(mode) + " has " +
            std::to_string(corners) + " corners, fewer than " + std::to_string(least));
        vertices = addSat(vertices, positions);
        if (mode == 4)
          triangles = addSat(triangles, corners / 3);
        else if ((mode == 5 || mode == 6) && corners >= 2)
          triangles = addSat(triangles, corners - 2);
      }
      meshTriangles_.push_back(triangles);
      meshVertices_.push_back(vertices);
    }
  }

  std::vector<int> rootNodes(const Json& root) const
  {
    std::vector<int> out;
    const Json& scenes = list(root, "scenes");
    for (const Json& s : scenes)
      for (const Json& n : list(s, "nodes"))
        if (n.is_number_unsigned())
          out.push_back(n.get<int>());
    if (scenes.empty())
      for (std::size_t i = 0; i < nodeList(root).size(); ++i)
        out.push_back(static_cast<int>(i));
    return out;
  }

  std::uint64_t nodeTriangles(const Json& root, int i, int depth, std::vector<int>& state,
    std::vector<std::uint64_t>& memo) const
  {
    const Json& nodes = nodeList(root);
    if (i < 0 || static_cast<std::size_t>(i) >= nodes.size())
      fail("a scene or node names no node");
    if (state[i] == 2)
      return memo[i];
    if (state[i] == 1)
      fail("node " + std::to_string(i) + " is its own ancestor (a cycle)");
    if (depth > limits_.maxJsonDepth)
      fail("nodes nested deeper than " + std::to_string(limits_.maxJsonDepth) +
        " levels (InputLimits::maxJsonDepth)");
    state[i] = 1;
    std::uint64_t triangles = 0;
    const std::uint64_t mesh = count(nodes[i], "mesh", UINT64_MAX);
    if (mesh != UINT64_MAX)
    {
      if (mesh >= meshTriangles_.size())
        fail("node " + std::to_string(i) + " names no mesh");
      triangles = meshTriangles_[mesh];
    }
    for (const Json& c : list(nodes[i], "children"))
    {
      if (!c.is_number_unsigned())
        fail("node " + std::to_string(i) + " has a bad child");
      triangles = addSat(triangles, nodeTriangles(root, c.get<int>(), depth + 1, state, memo));
      if (triangles > limits_.maxTriangles)
        checkMeshCounts(file_, "glTF scene", triangles, 0, limits_);
    }
    state[i] = 2;
    memo[i] = triangles;
    return triangles;
  }

  std::string file_;
  const InputLimits& limits_;
  std::uint64_t binBytes_ = 0;
  std::vector<std::uint64_t> bufferBytes_, viewBytes_, viewStride_, accessorCount_;
  std::vector<std::uint64_t> meshTriangles_, meshVertices_;
};

} // namespace

MeshPrescan prescanGltf(const std::string& file, std::uint64_t size, const InputLimits& limits)
{
  const std::string ext = fs::path(file).extension().string();
  const bool glb =
    ext.size() == 4 && (ext[1] == 'g' || ext[1] == 'G') && (ext[3] == 'b' || ext[3] == 'B');
  GltfCheck check(file, limits);
  const std::string text = check.readJson(size, glb);
  checkJsonText(text, file, limits);
  Json root;
  try
  {
    root = Json::parse(text);
    if (!root.is_object())
      check.fail("JSON is not an object");
    const auto asset = root.find("asset");
    const std::string version = asset != root.end() && asset->is_object() &&
        asset->contains("version") && (*asset)["version"].is_string()
      ? (*asset)["version"].get<std::string>()
      : std::string("?");
    if (version.rfind("2.", 0) != 0)
      check.fail("version '" + version + "' is not supported (2.0 only)");
    return check.check(root, size);
  }
  catch (const Json::exception& e)
  {
    check.fail(std::string("is malformed: ") + e.what());
  }
}

} // namespace graspbox
