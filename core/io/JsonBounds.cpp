#include "io/JsonBounds.h"

#include "util/Error.h"

#include <algorithm>

namespace graspbox
{

JsonShape jsonShape(const std::string& text)
{
  JsonShape shape;
  int depth = 0;
  bool inString = false;
  bool any = false;
  for (std::size_t i = 0; i < text.size(); ++i)
  {
    const char c = text[i];
    if (inString)
    {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
      continue;
    }
    switch (c)
    {
      case '"':
        inString = true;
        any = true;
        break;
      case '[':
      case '{':
        ++depth;
        ++shape.values;
        shape.depth = std::max(shape.depth, depth);
        break;
      case ']':
      case '}':
        depth = std::max(0, depth - 1);
        break;
      case ',':
      case ':':
        ++shape.values;
        break;
      case ' ':
      case '\t':
      case '\r':
      case '\n':
        break;
      default:
        any = true;
    }
  }
  if (any)
    ++shape.values; // the last value of every list is followed by no comma; one more bounds it
  return shape;
}

void checkJsonText(const std::string& text, const std::string& file, const InputLimits& limits)
{
  if (text.size() > limits.maxJsonBytes)
    throw LoadError(file,
      "the JSON text is " + std::to_string(text.size()) + " bytes, more than the limit of " +
        std::to_string(limits.maxJsonBytes) + " bytes (InputLimits::maxJsonBytes)");
  const JsonShape shape = jsonShape(text);
  if (shape.depth > limits.maxJsonDepth)
    throw LoadError(file,
      "JSON nested " + std::to_string(shape.depth) + " levels deep, more than the limit of " +
        std::to_string(limits.maxJsonDepth) + " (InputLimits::maxJsonDepth)");
  if (shape.values > limits.maxJsonValues)
    throw LoadError(file,
      "more than " + std::to_string(limits.maxJsonValues) +
        " JSON values (InputLimits::maxJsonValues)");
}

} // namespace graspbox
