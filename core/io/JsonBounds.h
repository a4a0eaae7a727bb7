#pragma once
// A scan of JSON text before a parser builds a document from it: nesting depth and the number of
// values, counted without parsing (outside strings: brackets and commas). Limits: io/InputLimits.h.
#include "io/InputLimits.h"

#include <cstdint>
#include <string>

namespace graspbox
{

struct JsonShape
{
  int depth = 0;            ///< deepest nesting of arrays and objects
  std::uint64_t values = 0; ///< values, counted as brackets + commas + colons + 1
};

/// The shape of `text`, read as JSON without parsing it (malformed text gives some shape).
JsonShape jsonShape(const std::string& text);

/// Throws LoadError(file, fault) when text is longer than limits.maxJsonBytes, nests deeper than
/// limits.maxJsonDepth or has more than limits.maxJsonValues values.
void checkJsonText(const std::string& text, const std::string& file, const InputLimits& limits);

} // namespace graspbox
