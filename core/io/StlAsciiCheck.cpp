// A walk over an ASCII STL that follows assimp 5.2's STLImporter::LoadASCIIFile step by step (the
// same character classes, keyword tests and number syntax) and reports where that reader would
// throw, so that the file is refused before assimp allocates anything it would then leak.
#include "io/StlAsciiCheck.h"

#include <cstdint>
#include <cstring>
#include <strings.h>

namespace graspbox
{

namespace
{

bool isSpace(char c)
{
  return c == ' ' || c == '\t';
}
bool isLineEnd(char c)
{
  return c == '\r' || c == '\n' || c == '\0' || c == '\f';
}
bool isSpaceOrNewLine(char c)
{
  return isSpace(c) || isLineEnd(c);
}
bool isDigit(char c)
{
  return c >= '0' && c <= '9';
}
void skipSpaces(const char*& p)
{
  while (isSpace(*p))
    ++p;
}
bool skipSpacesAndLineEnd(const char*& p)
{
  while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')
    ++p;
  return *p != '\0';
}

// The end of a run of digits, or nullptr when there is none or it has 19 digits or more.
const char* digitsEnd(const char* c)
{
  const char* start = c;
  while (isDigit(*c))
    ++c;
  return c == start || c - start >= 19 ? nullptr : c;
}

// Where assimp's fast_atoreal_move stops reading a number at c, or nullptr where it throws.
const char* numberEnd(const char* c)
{
  if (*c == '-' || *c == '+')
    ++c;
  if (::strncasecmp(c, "nan", 3) == 0)
    return c + 3;
  if (::strncasecmp(c, "inf", 3) == 0)
    return c + (::strncasecmp(c + 3, "inity", 5) == 0 ? 8 : 3);
  const bool point = (c[0] == '.' || c[0] == ',') && isDigit(c[1]);
  if (!isDigit(c[0]) && !point)
    return nullptr;
  if (!point && !(c = digitsEnd(c)))
    return nullptr;
  if ((c[0] == '.' || c[0] == ',') && isDigit(c[1]))
  {
    ++c;
    while (isDigit(*c)) // digits past the 15th are skipped, never summed
      ++c;
  }
  else if (*c == '.')
    ++c;
  if (*c == 'e' || *c == 'E')
  {
    ++c;
    if (*c == '-' || *c == '+')
      ++c;
    if (!(c = digitsEnd(c)))
      return nullptr;
  }
  return c;
}

// assimp's IsAsciiSTL for the rest of the buffer: not a consistent binary STL, and "solid" after
// spaces and tabs with more than 5 characters left.
bool startsAsciiSolid(const char* p, const char* end)
{
  const std::size_t size = static_cast<std::size_t>(end - p);
  if (size >= 84)
  {
    std::uint32_t count = 0;
    std::memcpy(&count, p + 80, 4);
    if (static_cast<std::uint32_t>(count * 50u + 84u) == size)
      return false;
  }
  skipSpaces(p);
  if (isLineEnd(*p) || p + 5 >= end)
    return false;
  return std::strncmp(p, "solid", 5) == 0;
}

// Reads three coordinates after "normal" or "vertex" (p just past the keyword and one character).
std::string readTriple(const char*& p, const char* what, std::size_t facet)
{
  for (int k = 0; k < 3; ++k)
  {
    skipSpaces(p);
    const char* end = numberEnd(p);
    if (!end)
    {
      std::size_t n = 0;
      while (n < 12 && !isSpaceOrNewLine(p[n]))
        ++n;
      return "facet " + std::to_string(facet) + ": " + what + " coordinate '" + std::string(p, n) +
        "' is not a number";
    }
    p = end;
  }
  return "";
}

} // namespace

std::string asciiStlParseFault(const std::string& text)
{
  const char* p = text.c_str();
  const char* const end = p + text.size();
  std::size_t facet = 0;
  while (startsAsciiSolid(p, end))
  {
    skipSpaces(p);
    p += 5; // "solid"
    skipSpaces(p);
    const char* name = p;
    while (!isSpaceOrNewLine(*p))
      ++p;
    if (p - name >= 1024)
      return "a solid name of 1024 characters or more";
    std::size_t positions = 0, normals = 0;
    int faceVertices = 3;
    while (skipSpacesAndLineEnd(p))
    {
      if (std::strncmp(p, "facet", 5) == 0 && isSpaceOrNewLine(p[5]) && p[5] != '\0')
      {
        ++facet;
        faceVertices = 0;
        ++normals;
        p += 6;
        skipSpaces(p);
        if (std::strncmp(p, "normal", 6) != 0)
          continue; // assimp only warns here, but the normals no longer match (below)
        if (p[6] == '\0')
          return "the file ends inside facet " + std::to_string(facet);
        p += 7;
        if (std::string fault = readTriple(p, "normal", facet); !fault.empty())
          return fault;
        normals += 2;
      }
      else if (std::strncmp(p, "vertex", 6) == 0 && isSpaceOrNewLine(p[6]))
      {
        if (faceVertices >= 3)
        {
          ++p; // assimp logs "more than 3 vertices" and reads on from the next character
          continue;
        }
        if (p[6] == '\0')
          return "the file ends inside facet " + std::to_string(facet);
        p += 7;
        if (std::string fault = readTriple(p, "vertex", facet); !fault.empty())
          return fault;
        ++faceVertices;
        ++positions;
      }
      else if (std::strncmp(p, "endsolid", 8) == 0)
      {
        do
          ++p;
        while (!isLineEnd(*p));
        skipSpacesAndLineEnd(p);
        break;
      }
      else
      {
        do
          ++p;
        while (!isSpaceOrNewLine(*p));
      }
    }
    if (positions % 3 != 0)
      return std::to_string(positions) + " vertices in a solid, not a multiple of 3";
    if (normals != positions)
      return "a facet without a 'normal' vector, or vertices outside a facet";
  }
  return "";
}

} // namespace graspbox
