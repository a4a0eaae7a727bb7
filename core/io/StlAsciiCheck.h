#pragma once
// The ASCII STL inputs on which assimp's STL importer gives up halfway through parsing. It throws
// from inside its ASCII reader after allocating the file's meshes and nodes, and those are then
// never freed (assimp 5.2: STLImporter::LoadASCIIFile keeps them in local vectors until the end).
// Refusing such a file before assimp sees it keeps every load leak-free.
#include <string>

namespace graspbox
{

/// Walks `text` (a whole ASCII STL file) the way assimp's ASCII STL reader does and returns why it
/// would stop with an error: a solid name of 1024 characters or more, a file ending right after
/// "normal" or "vertex", a coordinate that is not a number ("facet 3: vertex coordinate 'x' is not
/// a number"), a vertex count that is not a multiple of 3, or a facet without "normal". Returns ""
/// when assimp reads the text to its end. Stricter than assimp in one way only: a number with 19
/// or more digits in a row is refused (assimp silently reads it as 0).
std::string asciiStlParseFault(const std::string& text);

} // namespace graspbox
