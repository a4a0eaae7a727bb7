#pragma once
// A streaming scan of XML tags that checks nesting depth and element count before a recursive XML
// parser (TinyXML for URDF, assimp's Collada reader) sees the text. It reads tags and attributes,
// and hands element text (in pieces, entities not decoded) to a handler that asks for it; comments,
// CDATA and processing instructions are skipped, and syntax errors are left to the real parser.
// Limits: io/InputLimits.h.
#include "io/InputLimits.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace graspbox
{

/// One start tag: its name and its attributes as written (entities not decoded).
struct XmlTag
{
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  bool selfClosing = false;
  /// The attribute's value, or nullptr.
  const std::string* attribute(const std::string& key) const;
};

/// Receives the tags of a scan, in document order.
class XmlTagHandler
{
public:
  virtual ~XmlTagHandler() = default;
  /// `depth` is 1 for the root element.
  virtual void startTag(const XmlTag& tag, int depth) = 0;
  virtual void endTag(const std::string& name, int depth)
  {
    (void)name;
    (void)depth;
  }
  /// Whether text() is wanted at all (the scan skips text fast when it is not).
  virtual bool wantsText() const
  {
    return false;
  }
  /// A piece of the text between tags; one element's text may come in several pieces.
  virtual void text(const char* data, std::size_t size)
  {
    (void)data;
    (void)size;
  }
};

/// Feeds XML text in pieces of any size. Throws LoadError(file, fault) when elements nest deeper
/// than maxDepth, there are more than maxElements, or one tag is longer than 1 MiB.
class XmlScanner
{
public:
  /// `elementLimit` names the limit in the fault ("maxXmlElements").
  XmlScanner(std::string file, int maxDepth, std::uint64_t maxElements,
    XmlTagHandler* handler = nullptr, const char* elementLimit = "maxXmlElements");
  void feed(const char* data, std::size_t size);
  std::uint64_t elements() const
  {
    return elements_;
  }
  int maxDepthSeen() const
  {
    return maxDepthSeen_;
  }

private:
  enum class State
  {
    Text,
    Open,    // after '<'
    Tag,     // inside a start or end tag
    Markup,  // <! ... > (doctype and the like)
    Comment, // <!-- ... -->
    CData,   // <![CDATA[ ... ]]>
    Pi       // <? ... ?>
  };
  void step(char c);
  void tagDone();
  [[noreturn]] void fail(const std::string& fault) const;

  std::string file_;
  int maxDepth_;
  std::uint64_t maxElements_;
  XmlTagHandler* handler_;
  const char* elementLimit_;
  State state_ = State::Text;
  std::string tag_; // the text of the current tag or markup opening
  char quote_ = 0;
  int depth_ = 0;
  int maxDepthSeen_ = 0;
  std::uint64_t elements_ = 0;
  XmlTag current_;
};

/// Scans a whole XML text (checks as XmlScanner with limits.maxXmlDepth and maxXmlElements).
void checkXmlText(const std::string& text, const std::string& file, const InputLimits& limits,
  XmlTagHandler* handler = nullptr);

/// Scans `file` in pieces of 1 MiB, so memory stays small whatever the file's size, with
/// a depth limit of `maxDepth` and an element limit of `maxElements` (named `elementLimit`).
void scanXmlFile(const std::string& file, int maxDepth, std::uint64_t maxElements,
  XmlTagHandler* handler = nullptr, const char* elementLimit = "maxXmlElements");

} // namespace graspbox
