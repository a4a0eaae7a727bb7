#pragma once
// Checks on YAML text before yaml-cpp builds a document from it: nesting depth (yaml-cpp parses by
// recursion) and the document's size with every alias expanded (a few hundred bytes of aliases can
// stand for billions of nodes). Limits: io/InputLimits.h.
#include "io/InputLimits.h"

#include <string>

namespace graspbox
{

/// An upper bound of the nesting depth of the YAML collections in `text`, found without parsing:
/// block indentation levels, "- " entries on one line and open flow brackets ([ {) outside quotes,
/// comments and block scalars. Never less than the true depth of a well-formed document.
int yamlNestingBound(const std::string& text);

/// Refuses `text` (throws LoadError(file, fault), one line) when its nesting bound exceeds
/// limits.maxYamlDepth, when its first document has more than limits.maxYamlNodes nodes with every
/// alias expanded, or when an alias names the collection that contains it. Malformed YAML is left
/// to the caller's parse (no error here unless a limit is exceeded first).
void checkYamlText(const std::string& text, const std::string& file, const InputLimits& limits);

/// readBoundedFile(file, limits.maxYamlBytes, ...) followed by checkYamlText.
std::string readCheckedYamlFile(const std::string& file, const InputLimits& limits);

} // namespace graspbox
