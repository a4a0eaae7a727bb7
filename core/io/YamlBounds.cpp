// YAML pre-checks: a text scan for the nesting depth, then one event pass of yaml-cpp's parser
// (which builds no nodes) counting the document's nodes with every alias expanded.
#include "io/YamlBounds.h"

#include "util/Error.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <vector>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

namespace graspbox
{

namespace
{

// The state of the depth scan between lines.
struct DepthScan
{
  std::vector<std::size_t> indents; // block indentation levels open (flow depth 0 only)
  int flow = 0;                     // open [ and { brackets
  char quote = 0;                   // open quote, ' or ", possibly over several lines
  long blockParent = -1;            // indentation of the line that opened a block scalar
  int best = 0;
};

bool spaceOrEnd(const std::string& t, std::size_t i, std::size_t end)
{
  return i >= end || t[i] == ' ' || t[i] == '\t' || t[i] == '\r';
}

// The indentation bookkeeping and the "- " / "? " entries at the start of a block line; returns
// the index of the line's content.
std::size_t blockLineStart(const std::string& t, std::size_t i, std::size_t end, std::size_t indent,
  DepthScan& s, int& depth)
{
  while (!s.indents.empty() && s.indents.back() >= indent)
    s.indents.pop_back();
  s.indents.push_back(indent);
  depth = static_cast<int>(s.indents.size());
  while (i < end && (t[i] == '-' || t[i] == '?') && spaceOrEnd(t, i + 1, end))
  {
    ++depth;
    ++i;
    while (i < end && (t[i] == ' ' || t[i] == '\t'))
      ++i;
  }
  return i;
}

void scanLine(const std::string& t, std::size_t pos, std::size_t end, DepthScan& s)
{
  std::size_t i = pos;
  while (i < end && t[i] == ' ')
    ++i;
  const std::size_t indent = i - pos;
  const bool blank = i >= end || t[i] == '\r' || t[i] == '#';
  if (s.blockParent >= 0)
  {
    if (blank || static_cast<long>(indent) > s.blockParent)
      return; // block scalar content: text, whatever it looks like
    s.blockParent = -1;
  }
  if (blank && s.quote == 0)
    return;
  int depth = static_cast<int>(s.indents.size());
  if (s.quote == 0 && s.flow == 0)
    i = blockLineStart(t, i, end, indent, s, depth);
  s.best = std::max(s.best, depth + s.flow);
  bool valueStart = s.quote == 0; // where a quote, a bracket or a block scalar may begin
  for (; i < end; ++i)
  {
    const char c = t[i];
    if (s.quote == '\'')
    {
      if (c == '\'')
        s.quote = 0; // '' (an escaped quote) closes and reopens
      continue;
    }
    if (s.quote == '"')
    {
      if (c == '\\')
        ++i;
      else if (c == '"')
        s.quote = 0;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r')
      continue;
    if (c == '#' && (i == pos || t[i - 1] == ' ' || t[i - 1] == '\t'))
      break;
    if (valueStart && (c == '\'' || c == '"'))
      s.quote = c;
    else if ((c == '[' || c == '{') && (valueStart || s.flow > 0))
    {
      ++s.flow;
      s.best = std::max(s.best, depth + s.flow);
      valueStart = true;
      continue;
    }
    else if ((c == ']' || c == '}') && s.flow > 0)
      --s.flow;
    else if ((c == ',' && s.flow > 0) ||
      (c == ':' &&
        (spaceOrEnd(t, i + 1, end) ||
          (s.flow > 0 && (t[i + 1] == ',' || t[i + 1] == ']' || t[i + 1] == '}')))))
    {
      valueStart = true;
      continue;
    }
    else if (valueStart && s.flow == 0 && (c == '|' || c == '>'))
    {
      s.blockParent = static_cast<long>(indent);
      return;
    }
    else if (valueStart && (c == '&' || c == '!'))
    {
      while (i + 1 < end && !spaceOrEnd(t, i + 1, end))
        ++i;
      continue; // an anchor or a tag precedes the value
    }
    valueStart = false;
  }
}

// Counts the nodes of the first document, an alias counting as the nodes of what it names.
class ExpandedCounter : public YAML::EventHandler
{
public:
  ExpandedCounter(std::string file, const InputLimits& limits)
    : file_(std::move(file))
    , limits_(limits)
  {
  }

  void OnDocumentStart(const YAML::Mark&) override
  {
  }
  void OnDocumentEnd() override
  {
  }
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override
  {
    leaf(mark, anchor);
  }
  void OnScalar(
    const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string&) override
  {
    leaf(mark, anchor);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override
  {
    if (open_.count(anchor))
      fail(mark, "an alias names the collection that contains it (a cycle)");
    const auto it = sizes_.find(anchor);
    add(mark, it == sizes_.end() ? 1 : it->second);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
    YAML::EmitterStyle::value) override
  {
    start(mark, anchor);
  }
  void OnSequenceEnd() override
  {
    end();
  }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
    YAML::EmitterStyle::value) override
  {
    start(mark, anchor);
  }
  void OnMapEnd() override
  {
    end();
  }

private:
  struct Open
  {
    YAML::anchor_t anchor;
    std::uint64_t nodes;
  };

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& fault) const
  {
    throw LoadError(file_, "line " + std::to_string(mark.line + 1) + ": " + fault);
  }

  void add(const YAML::Mark& mark, std::uint64_t nodes)
  {
    total_ += nodes;
    if (total_ > limits_.maxYamlNodes)
      fail(mark,
        "more than " + std::to_string(limits_.maxYamlNodes) +
          " YAML nodes with aliases expanded (InputLimits::maxYamlNodes)");
    if (!stack_.empty())
      stack_.back().nodes += nodes;
  }
  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor)
  {
    add(mark, 1);
    if (anchor)
      sizes_[anchor] = 1;
  }
  void start(const YAML::Mark& mark, YAML::anchor_t anchor)
  {
    add(mark, 1);
    if (static_cast<int>(stack_.size()) >= limits_.maxYamlDepth)
      fail(mark,
        "YAML nested deeper than " + std::to_string(limits_.maxYamlDepth) +
          " levels (InputLimits::maxYamlDepth)");
    stack_.push_back({ anchor, 1 });
    if (anchor)
      open_.insert(anchor);
  }
  void end()
  {
    if (stack_.empty())
      return;
    const Open done = stack_.back();
    stack_.pop_back();
    if (done.anchor)
    {
      open_.erase(done.anchor);
      sizes_[done.anchor] = done.nodes;
    }
  }

  std::string file_;
  const InputLimits& limits_;
  std::vector<Open> stack_;
  std::map<YAML::anchor_t, std::uint64_t> sizes_;
  std::set<YAML::anchor_t> open_;
  std::uint64_t total_ = 0;
};

} // namespace

int yamlNestingBound(const std::string& text)
{
  DepthScan s;
  std::size_t pos = 0;
  while (pos < text.size())
  {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos)
      end = text.size();
    scanLine(text, pos, end, s);
    pos = end + 1;
  }
  return s.best;
}

void checkYamlText(const std::string& text, const std::string& file, const InputLimits& limits)
{
  const int depth = yamlNestingBound(text);
  if (depth > limits.maxYamlDepth)
    throw LoadError(file,
      "YAML nested up to " + std::to_string(depth) + " levels, more than the limit of " +
        std::to_string(limits.maxYamlDepth) + " (InputLimits::maxYamlDepth)");
  std::istringstream in(text);
  ExpandedCounter counter(file, limits);
  try
  {
    YAML::Parser parser(in);
    parser.HandleNextDocument(counter);
  }
  catch (const YAML::Exception&)
  {
    // Malformed: the caller's own parse reports it with its line.
  }
}

std::string readCheckedYamlFile(const std::string& file, const InputLimits& limits)
{
  std::string text = readBoundedFile(file, limits.maxYamlBytes, "YAML", "maxYamlBytes");
  checkYamlText(text, file, limits);
  return text;
}

} // namespace graspbox
