// Collada pre-scan, streamed through the XML tag scanner: nesting depth, element count, every
// count="N" (times stride="S") against the file's size, and the triangles of the visual scenes with
// every <instance_geometry> and <instance_node> expanded (cycles refused), and the index lists of
// the primitives (<p>, <h>) numbers only, before assimp builds its document.
#include "io/ColladaPrescan.h"

#include "io/MeshFormatScans.h"
#include "io/XmlBounds.h"
#include "util/Error.h"

#include <algorithm>
#include <map>
#include <vector>

namespace graspbox
{

namespace
{

std::uint64_t addSat(std::uint64_t a, std::uint64_t b)
{
  return b > UINT64_MAX - a ? UINT64_MAX : a + b;
}

std::uint64_t attrCount(const XmlTag& tag, const char* key, std::uint64_t fallback)
{
  const std::string* v = tag.attribute(key);
  if (!v || v->empty() || v->size() > 18 ||
    !std::all_of(v->begin(), v->end(), [](char c) { return c >= '0' && c <= '9'; }))
    return fallback;
  return std::stoull(*v);
}

std::string describeByte(char c)
{
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x21 && u < 0x7f)
    return std::string("'") + c + "'";
  static const char* hex = "0123456789abcdef";
  return std::string("byte 0x") + hex[u >> 4] + hex[u & 15];
}

std::string urlId(const std::string* url)
{
  if (!url || url->empty())
    return "";
  return (*url)[0] == '#' ? url->substr(1) : *url;
}

struct Node
{
  std::vector<int> children;
  std::vector<std::string> geometries; // ids of <instance_geometry url>
  std::vector<std::string> instances;  // ids of <instance_node url>
  bool root = false;                   // directly in a <visual_scene>
};

class ColladaHandler : public XmlTagHandler
{
public:
  ColladaHandler(const std::string& file, std::uint64_t size)
    : file_(file)
    , size_(size)
  {
  }

  void startTag(const XmlTag& tag, int) override
  {
    checkCount(tag);
    const std::string& n = tag.name;
    if ((n == "p" || n == "h") && primitive_ > 0 && !tag.selfClosing)
      indexList_ = n;
    else if (n == "geometry")
      geometry_ = tag.attribute("id") ? *tag.attribute("id") : std::string();
    else if (n == "triangles" || n == "polylist" || n == "polygons" || n == "tristrips" ||
      n == "trifans")
    {
      geometryTriangles_[geometry_] =
        addSat(geometryTriangles_[geometry_], attrCount(tag, "count", 0));
      primitive_ += tag.selfClosing ? 0 : 1;
      primitiveName_ = n;
    }
    else if (n == "visual_scene" && !tag.selfClosing)
      ++inScene_;
    else if (n == "node")
      startNode(tag);
    else if (n == "instance_geometry" && !open_.empty())
      nodes_[open_.back()].geometries.push_back(urlId(tag.attribute("url")));
    else if (n == "instance_node" && !open_.empty())
      nodes_[open_.back()].instances.push_back(urlId(tag.attribute("url")));
  }

  void endTag(const std::string& name, int) override
  {
    if (name == indexList_)
      indexList_.clear();
    else if ((name == "triangles" || name == "polylist" || name == "polygons" ||
               name == "tristrips" || name == "trifans") && primitive_ > 0)
      --primitive_;
    else if (name == "node" && !open_.empty())
      open_.pop_back();
    else if (name == "visual_scene" && inScene_ > 0)
      --inScene_;
    else if (name == "geometry")
      geometry_.clear();
  }

  bool wantsText() const override
  {
    return !indexList_.empty();
  }

  // assimp reads a <p> until its text ends, one number at a time: a character that is neither a
  // digit nor a space stops the number without moving on, and the list grows until memory is gone.
  void text(const char* data, std::size_t size) override
  {
    for (std::size_t i = 0; i < size; ++i)
    {
      const char c = data[i];
      if ((c < '0' || c > '9') && c != ' ' && c != '\t' && c != '\n' && c != '\r')
        throw LoadError(file_,
          "Collada <" + indexList_ + "> of a <" + primitiveName_ +
            "> holds a character that is not a digit or a space (" + describeByte(c) +
            "): index lists are unsigned integers");
    }
  }

  // Triangles of the visual scenes with instancing expanded; throws on a cycle or an excess.
  std::uint64_t sceneTriangles(const InputLimits& limits)
  {
    memo_.assign(nodes_.size(), { UINT64_MAX, 0 });
    state_.assign(nodes_.size(), 0);
    std::uint64_t triangles = 0, expanded = 0;
    for (std::size_t i = 0; i < nodes_.size(); ++i)
      if (nodes_[i].root)
      {
        const auto [t, n] = visit(static_cast<int>(i), 0, limits);
        triangles = addSat(triangles, t);
        expanded = addSat(expanded, n);
      }
    if (expanded > limits.maxColladaElements)
      throw LoadError(file_,
        "Collada scene with more than " + std::to_string(limits.maxColladaElements) +
          " nodes once <instance_node>s are expanded (InputLimits::maxColladaElements)");
    return triangles;
  }

private:
  void checkCount(const XmlTag& tag)
  {
    // assimp reads an array's values by its count attribute and crashes on an array without one.
    const std::size_t n = tag.name.size();
    if (n > 6 && tag.name.compare(n - 6, 6, "_array") == 0 &&
      attrCount(tag, "count", UINT64_MAX) == UINT64_MAX)
      throw LoadError(file_, "Collada <" + tag.name + "> without a numeric count attribute");
    const std::uint64_t count = attrCount(tag, "count", 0);
    const std::uint64_t stride = std::max<std::uint64_t>(attrCount(tag, "stride", 1), 1);
    // Every value takes at least two bytes ("0 "); an accessor reads count * stride of them.
    if (count > 0 && (count > size_ / 2 || stride > size_ / 2 / count))
      throw LoadError(file_,
        "Collada <" + tag.name + "> claims count " + std::to_string(count) +
          (stride > 1 ? " with stride " + std::to_string(stride) : std::string()) +
          ", more values than the file's " + std::to_string(size_) + " bytes can hold");
  }

  void startNode(const XmlTag& tag)
  {
    const int index = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    if (!open_.empty())
      nodes_[open_.back()].children.push_back(index);
    else
      nodes_.back().root = inScene_ > 0;
    if (const std::string* id = tag.attribute("id"))
      ids_.emplace(*id, index);
    if (!tag.selfClosing)
      open_.push_back(index);
  }

  // (triangles, nodes) below node i, instances included.
  std::pair<std::uint64_t, std::uint64_t> visit(int i, int depth, const InputLimits& limits)
  {
    if (state_[i] == 2)
      return memo_[i];
    if (state_[i] == 1)
      throw LoadError(file_, "Collada <instance_node> cycle: a node instances itself");
    if (depth > 4 * limits.maxXmlDepth)
      throw LoadError(file_,
        "Collada nodes nested deeper than " + std::to_string(4 * limits.maxXmlDepth) +
          " levels with <instance_node>s expanded");
    state_[i] = 1;
    std::uint64_t triangles = 0, count = 1;
    const Node node = nodes_[i]; // copied: nodes_ is not changed, but keep the loop simple
    for (const std::string& g : node.geometries)
      if (auto it = geometryTriangles_.find(g); it != geometryTriangles_.end())
        triangles = addSat(triangles, it->second);
    auto add = [&](int child)
    {
      const auto [t, n] = visit(child, depth + 1, limits);
      triangles = addSat(triangles, t);
      count = addSat(count, n);
      if (triangles > limits.maxTriangles)
        checkMeshCounts(file_, "Collada scene", triangles, 0, limits);
      if (count > limits.maxColladaElements)
        throw LoadError(file_,
          "Collada scene with more than " + std::to_string(limits.maxColladaElements) +
            " nodes once <instance_node>s are expanded (InputLimits::maxColladaElements)");
    };
    for (int c : node.children)
      add(c);
    for (const std::string& id : node.instances)
      if (auto it = ids_.find(id); it != ids_.end())
        add(it->second);
    state_[i] = 2;
    memo_[i] = { triangles, count };
    return memo_[i];
  }

  std::string file_;
  std::uint64_t size_;
  std::string geometry_;
  int primitive_ = 0;         // open <triangles>, <polylist>, ... elements
  std::string primitiveName_; // the innermost one's name
  std::string indexList_;     // "p" or "h" while inside one, else empty
  std::map<std::string, std::uint64_t> geometryTriangles_;
  int inScene_ = 0;
  std::vector<Node> nodes_;
  std::vector<int> open_;
  std::map<std::string, int> ids_;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> memo_;
  std::vector<int> state_;
};

} // namespace

MeshPrescan prescanCollada(const std::string& file, std::uint64_t size, const InputLimits& limits)
{
  ColladaHandler handler(file, size);
  scanXmlFile(file, limits.maxXmlDepth, limits.maxColladaElements, &handler, "maxColladaElements");
  const std::uint64_t triangles = handler.sceneTriangles(limits);
  checkMeshCounts(file, "Collada scene", triangles, 0, limits);
  return { "Collada", size, triangles, 0 };
}

} // namespace graspbox
