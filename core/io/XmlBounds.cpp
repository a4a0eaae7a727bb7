// The XML tag scan: a character state machine over tags, comments, CDATA and processing
// instructions, with no recursion and no document built.
#include "io/XmlBounds.h"

#include "util/Error.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <vector>

namespace graspbox
{

namespace
{

constexpr std::size_t kMaxTagBytes = 1u << 20;

bool isSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

bool endsWith(const std::string& s, const char* suffix)
{
  const std::size_t n = std::char_traits<char>::length(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

// Splits `text` (the inside of a start tag, without '<' and '>') into a name and attributes.
void parseStartTag(const std::string& text, XmlTag& tag)
{
  tag.attributes.clear();
  std::size_t i = 0;
  while (i < text.size() && !isSpace(text[i]) && text[i] != '/')
    ++i;
  tag.name.assign(text, 0, i);
  while (i < text.size())
  {
    while (i < text.size() && (isSpace(text[i]) || text[i] == '/'))
      ++i;
    const std::size_t keyStart = i;
    while (i < text.size() && text[i] != '=' && !isSpace(text[i]))
      ++i;
    std::string key(text, keyStart, i - keyStart);
    while (i < text.size() && isSpace(text[i]))
      ++i;
    if (i >= text.size() || text[i] != '=')
      continue;
    ++i;
    while (i < text.size() && isSpace(text[i]))
      ++i;
    if (i >= text.size() || (text[i] != '"' && text[i] != '\''))
      continue;
    const char q = text[i++];
    const std::size_t valueStart = i;
    while (i < text.size() && text[i] != q)
      ++i;
    tag.attributes.emplace_back(std::move(key), std::string(text, valueStart, i - valueStart));
    ++i;
  }
}

} // namespace

const std::string* XmlTag::attribute(const std::string& key) const
{
  for (const auto& [k, v] : attributes)
    if (k == key)
      return &v;
  return nullptr;
}

XmlScanner::XmlScanner(std::string file, int maxDepth, std::uint64_t maxElements,
  XmlTagHandler* handler, const char* elementLimit)
  : file_(std::move(file))
  , maxDepth_(maxDepth)
  , maxElements_(maxElements)
  , handler_(handler)
  , elementLimit_(elementLimit)
{
}

void XmlScanner::fail(const std::string& fault) const
{
  throw LoadError(file_, fault);
}

void XmlScanner::feed(const char* data, std::size_t size)
{
  for (std::size_t i = 0; i < size; ++i)
  {
    const char c = data[i];
    if (state_ == State::Text)
    {
      // The bulk of a file is text: skip to the next tag at once.
      const void* lt = std::memchr(data + i, '<', size - i);
      const std::size_t stop = lt ? static_cast<std::size_t>(static_cast<const char*>(lt) - data) : size;
      if (handler_ && stop > i && handler_->wantsText())
        handler_->text(data + i, stop - i);
      if (!lt)
        return;
      i = stop;
      state_ = State::Open;
      tag_.clear();
      continue;
    }
    step(c);
  }
}

void XmlScanner::step(char c)
{
  switch (state_)
  {
    case State::Text:
      break;
    case State::Open:
      if (c == '!')
        state_ = State::Markup;
      else if (c == '?')
        state_ = State::Pi;
      else
      {
        state_ = State::Tag;
        tag_.push_back(c);
        if (c == '>') // "<>": not a tag; leave it to the parser
        {
          state_ = State::Text;
          tag_.clear();
        }
      }
      return;
    case State::Markup:
      tag_.push_back(c);
      if (tag_ == "--")
      {
        state_ = State::Comment;
        tag_.clear();
      }
      else if (tag_ == "[CDATA[")
      {
        state_ = State::CData;
        tag_.clear();
      }
      else if (c == '>' && tag_.find('[') == std::string::npos)
        state_ = State::Text;
      else if (endsWith(tag_, "]>"))
        state_ = State::Text;
      break;
    case State::Comment:
    case State::CData:
    case State::Pi:
    {
      // Keep only the last two characters: enough to see "-->", "]]>" and "?>".
      tag_.push_back(c);
      if (tag_.size() > 3)
        tag_.erase(0, tag_.size() - 3);
      const char* close = state_ == State::Comment ? "-->" : state_ == State::CData ? "]]>" : "?>";
      if (endsWith(tag_, close))
        state_ = State::Text;
      return;
    }
    case State::Tag:
      if (quote_)
      {
        if (c == quote_)
          quote_ = 0;
      }
      else if (c == '"' || c == '\'')
        quote_ = c;
      else if (c == '>')
      {
        tagDone();
        state_ = State::Text;
        return;
      }
      tag_.push_back(c);
      break;
  }
  if (tag_.size() > kMaxTagBytes)
    fail("an XML tag or declaration longer than " + std::to_string(kMaxTagBytes) + " bytes");
}

void XmlScanner::tagDone()
{
  if (!tag_.empty() && tag_[0] == '/')
  {
    std::size_t n = 1;
    while (n < tag_.size() && !isSpace(tag_[n]))
      ++n;
    if (handler_)
      handler_->endTag(tag_.substr(1, n - 1), depth_);
    depth_ = std::max(0, depth_ - 1);
    return;
  }
  current_.selfClosing = !tag_.empty() && tag_.back() == '/';
  if (current_.selfClosing)
    tag_.pop_back();
  if (++elements_ > maxElements_)
    fail("more than " + std::to_string(maxElements_) +
      " XML elements (InputLimits::" + elementLimit_ + ")");
  const int depth = depth_ + 1;
  if (depth > maxDepth_)
    fail("XML elements nested deeper than " + std::to_string(maxDepth_) +
      " levels (InputLimits::maxXmlDepth)");
  maxDepthSeen_ = std::max(maxDepthSeen_, depth);
  parseStartTag(tag_, current_);
  if (handler_)
    handler_->startTag(current_, depth);
  if (!current_.selfClosing)
    depth_ = depth;
  else if (handler_)
    handler_->endTag(current_.name, depth);
}

void checkXmlText(const std::string& text, const std::string& file, const InputLimits& limits,
  XmlTagHandler* handler)
{
  XmlScanner scanner(file, limits.maxXmlDepth, limits.maxXmlElements, handler);
  scanner.feed(text.data(), text.size());
}

void scanXmlFile(const std::string& file, int maxDepth, std::uint64_t maxElements,
  XmlTagHandler* handler, const char* elementLimit)
{
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw LoadError(file, "cannot be opened for reading");
  XmlScanner scanner(file, maxDepth, maxElements, handler, elementLimit);
  std::vector<char> buffer(1u << 20);
  while (in)
  {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    scanner.feed(buffer.data(), static_cast<std::size_t>(in.gcount()));
  }
}

} // namespace graspbox
