// Pre-scans of STL, OBJ, PLY and OFF: header counts against the file's size, or a streaming token
// count where the format has no counts. Nothing is allocated from a count the file gives.
#include "io/MeshFormatScans.h"

#include "io/InputLimits.h"
#include "io/StlAsciiCheck.h"
#include "util/Error.h"
#include "util/Format.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace graspbox
{

namespace fs = std::filesystem;

namespace
{

bool isBlank(int c)
{
  return c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

// Whitespace-separated tokens of a file, read in pieces of 1 MiB; a token longer than maxLength is
// cut (the rest of it is consumed).
class TokenReader
{
public:
  TokenReader(const std::string& file, std::size_t maxLength = 4096)
    : in_(file, std::ios::binary)
    , buffer_(1u << 20)
    , maxLength_(maxLength)
  {
    if (!in_)
      throw LoadError(file, "cannot be opened for reading");
  }

  /// The next token; lineStart tells whether a newline (or the file's start) precedes it.
  bool next(std::string& token, bool& lineStart)
  {
    token.clear();
    lineStart = newline_;
    int c;
    while ((c = get()) >= 0 && isBlank(c))
      if (c == '\n')
        lineStart = true;
    if (c < 0)
      return false;
    newline_ = false;
    do
    {
      if (token.size() < maxLength_)
        token.push_back(static_cast<char>(c));
    } while ((c = get()) >= 0 && !isBlank(c));
    if (c == '\n')
      newline_ = true;
    return true;
  }

private:
  int get()
  {
    if (pos_ < len_)
      return static_cast<unsigned char>(buffer_[pos_++]);
    if (pos_ == len_)
    {
      in_.read(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
      len_ = static_cast<std::size_t>(in_.gcount());
      pos_ = 0;
      if (len_ == 0)
        return -1;
    }
    return static_cast<unsigned char>(buffer_[pos_++]);
  }

  std::ifstream in_;
  std::vector<char> buffer_;
  std::size_t pos_ = 0, len_ = 0;
  std::size_t maxLength_;
  bool newline_ = true;
};

std::string readHead(const std::string& file, std::size_t bytes)
{
  std::ifstream in(file, std::ios::binary);
  std::string head(bytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(bytes));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head;
}

[[noreturn]] void claimFault(const std::string& file, const std::string& format,
  const std::string& claim, std::uint64_t needed, std::uint64_t size)
{
  throw LoadError(file,
    format + " header claims " + claim + " (at least " + std::to_string(needed) +
      " bytes) but the file has " + std::to_string(size) + " bytes");
}

// True when the file has a NUL byte anywhere (read in pieces of 1 MiB).
bool hasNulByte(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  std::vector<char> buffer(1u << 20);
  while (in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0)
    if (std::memchr(buffer.data(), '\0', static_cast<std::size_t>(in.gcount())))
      return true;
  return false;
}

// a * b, saturated at UINT64_MAX.
std::uint64_t mulSat(std::uint64_t a, std::uint64_t b)
{
  if (a != 0 && b > UINT64_MAX / a)
    return UINT64_MAX;
  return a * b;
}

std::uint64_t addSat(std::uint64_t a, std::uint64_t b)
{
  return b > UINT64_MAX - a ? UINT64_MAX : a + b;
}

// A non-negative decimal count; false when the token is not one or exceeds 2^63.
bool parseCount(const std::string& token, std::uint64_t& out)
{
  if (token.empty() || token.size() > 18 ||
    !std::all_of(token.begin(), token.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  out = std::stoull(token);
  return true;
}

// ---------------------------------------------------------------------------------------- STL

MeshPrescan asciiStl(const std::string& file, std::uint64_t size, const InputLimits& limits)
{
  MeshPrescan p{ "ASCII STL", size, 0, 0 };
  TokenReader tokens(file, 16);
  std::string token;
  bool lineStart;
  int vertices = -1; // -1: outside a loop
  while (tokens.next(token, lineStart))
  {
    if (token == "facet")
    {
      if (++p.triangles > limits.maxTriangles)
        checkMeshCounts(file, p.format, p.triangles, 0, limits);
    }
    else if (token == "loop")
      vertices = 0;
    else if (token == "vertex" && vertices >= 0)
    {
      ++vertices;
      ++p.vertices;
    }
    else if (token == "endloop")
    {
      if (vertices != 3)
        throw LoadError(file,
          "malformed ASCII STL: facet " + std::to_string(p.triangles) + " has " +
            std::to_string(std::max(vertices, 0)) + " vertices, an STL facet needs 3");
      vertices = -1;
    }
  }
  return p;
}

// ---------------------------------------------------------------------------------------- PLY

struct PlyProperty
{
  std::string name;
  bool list = false;
  std::string type;      ///< the scalar's type, or a list's entry type
  std::string countType; ///< a list's length type
};

struct PlyElement
{
  std::string name;
  std::uint64_t count = 0;
  std::uint64_t minBytes = 0; // per instance
  std::vector<PlyProperty> properties;
};

std::uint64_t plyTypeSize(const std::string& type)
{
  static const std::pair<const char*, std::uint64_t> sizes[] = { { "char", 1 }, { "uchar", 1 },
    { "int8", 1 }, { "uint8", 1 }, { "short", 2 }, { "ushort", 2 }, { "int16", 2 }, { "uint16", 2 },
    { "int", 4 }, { "uint", 4 }, { "int32", 4 }, { "uint32", 4 }, { "float", 4 }, { "float32", 4 },
    { "double", 8 }, { "float64", 8 } };
  for (const auto& [name, bytes] : sizes)
    if (type == name)
      return bytes;
  return 0;
}

/// Every property type is one PLY knows, and the vertex element has x, y and z (assimp's
/// triangulation aborts on a vertex element without them).
void checkPlyProperties(const std::string& file, const std::vector<PlyElement>& elements,
  const std::vector<std::string>& types)
{
  for (const std::string& t : types)
    if (plyTypeSize(t) == 0)
      throw LoadError(file, "PLY property of unknown type '" + t + "'");
  for (const PlyElement& e : elements)
    if (e.name == "vertex")
      for (const char* axis : { "x", "y", "z" })
        if (std::none_of(e.properties.begin(), e.properties.end(),
              [&](const PlyProperty& p) { return !p.list && p.name == axis; }))
          throw LoadError(file, std::string("PLY vertex element without the property '") + axis + "'");
}

std::uint64_t vertexCount(const std::vector<PlyElement>& elements)
{
  for (const PlyElement& e : elements)
    if (e.name == "vertex")
      return e.count;
  return 0;
}

/// An ASCII PLY body holds, one line per element instance, exactly the numbers its header
/// promises: one per scalar property, a count and that many entries per list; face indices name
/// existing vertices. Files cut short, rows with words or missing numbers are refused here (assimp
/// aborts on some of them).
void checkAsciiPlyBody(const std::string& file, std::uint64_t bodyStart,
  const std::vector<PlyElement>& elements)
{
  std::ifstream in(file, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(bodyStart));
  const std::uint64_t vertices = vertexCount(elements);
  std::string line;
  for (const PlyElement& e : elements)
    for (std::uint64_t i = 0; i < e.count; ++i)
    {
      auto bad = [&](const std::string& what)
      {
        throw LoadError(file, "ASCII PLY " + e.name + " " + std::to_string(i) + ": " + what);
      };
      if (!std::getline(in, line))
        bad("missing (the file ends early)");
      std::istringstream words(line);
      for (const PlyProperty& p : e.properties)
      {
        double v = 0.0;
        if (!(words >> v) || !std::isfinite(v))
          bad("property '" + p.name + "' is not a number");
        if (!p.list)
          continue;
        if (v < 0 || v != std::floor(v) || v > 1000)
          bad("list '" + p.name + "' has a bad length");
        if (e.name == "face" && v < 3)
          bad("a face of fewer than 3 corners (assimp's triangulation aborts on it)");
        for (int k = 0; k < static_cast<int>(v); ++k)
        {
          double idx = 0.0;
          if (!(words >> idx) || !std::isfinite(idx))
            bad("list '" + p.name + "' has fewer entries than its length");
          if (e.name == "face" && (idx < 0 || idx != std::floor(idx) ||
                                    idx >= static_cast<double>(vertices)))
            bad("index " + formatNumber(idx, 10) + " names no vertex");
        }
      }
      std::string extra;
      if (words >> extra)
        bad("more numbers than the header's properties");
    }
}

/// One binary PLY value of `type` (a known type) from `bytes`, as a double.
double plyValue(const std::string& type, const unsigned char* bytes, bool bigEndian)
{
  const std::uint64_t n = plyTypeSize(type);
  unsigned char b[8] = {};
  for (std::uint64_t i = 0; i < n; ++i)
    b[i] = bytes[bigEndian ? n - 1 - i : i];
  auto as = [&](auto v)
  {
    std::memcpy(&v, b, sizeof v);
    return static_cast<double>(v);
  };
  const bool isSigned = type == "char" || type == "int8" || type == "short" || type == "int16" ||
    type == "int" || type == "int32";
  if (type == "float" || type == "float32")
    return as(float{});
  if (type == "double" || type == "float64")
    return as(double{});
  if (n == 1)
    return isSigned ? as(std::int8_t{}) : as(std::uint8_t{});
  if (n == 2)
    return isSigned ? as(std::int16_t{}) : as(std::uint16_t{});
  return isSigned ? as(std::int32_t{}) : as(std::uint32_t{});
}

/// A binary PLY body holds every element instance its header promises, list lengths in [0, 1000]
/// and face indices that name existing vertices (assimp aborts or reads past its buffers on
/// others).
void checkBinaryPlyBody(const std::string& file, std::uint64_t bodyStart,
  const std::vector<PlyElement>& elements, bool bigEndian)
{
  std::ifstream in(file, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(bodyStart));
  const std::uint64_t vertices = vertexCount(elements);
  unsigned char buf[8];
  for (const PlyElement& e : elements)
    for (std::uint64_t i = 0; i < e.count; ++i)
      for (const PlyProperty& p : e.properties)
      {
        auto bad = [&](const std::string& what)
        {
          throw LoadError(file, "binary PLY " + e.name + " " + std::to_string(i) + ": " + what);
        };
        auto read = [&](const std::string& type)
        {
          if (!in.read(reinterpret_cast<char*>(buf), static_cast<std::streamsize>(plyTypeSize(type))))
            bad("missing (the file ends early)");
          return plyValue(type, buf, bigEndian);
        };
        if (!p.list)
        {
          read(p.type);
          continue;
        }
        const double n = read(p.countType);
        if (!(n >= 0 && n <= 1000 && n == std::floor(n)))
          bad("list '" + p.name + "' has a bad length");
        if (e.name == "face" && n < 3)
          bad("a face of fewer than 3 corners (assimp's triangulation aborts on it)");
        for (int k = 0; k < static_cast<int>(n); ++k)
        {
          const double idx = read(p.type);
          if (e.name == "face" && !(idx >= 0 && idx == std::floor(idx) &&
                                    idx < static_cast<double>(vertices)))
            bad("index " + formatNumber(idx, 10) + " names no vertex");
        }
      }
}

} // namespace

void checkMeshCounts(const std::string& file, const std::string& format, std::uint64_t triangles,
  std::uint64_t vertices, const InputLimits& limits)
{
  if (triangles > limits.maxTriangles)
    throw LoadError(file,
      format + " with more than " + std::to_string(limits.maxTriangles) +
        " triangles (InputLimits::maxTriangles)" +
        (triangles != UINT64_MAX ? ": it has " + std::to_string(triangles) : std::string()));
  if (vertices > limits.maxVertices)
    throw LoadError(file,
      format + " with more than " + std::to_string(limits.maxVertices) +
        " vertices (InputLimits::maxVertices): it has " + std::to_string(vertices));
}

MeshPrescan prescanStl(const std::string& file, std::uint64_t size, const InputLimits& limits)
{
  const std::string head = readHead(file, 84);
  std::uint32_t count = 0;
  if (head.size() == 84)
    std::memcpy(&count, head.data() + 80, 4);
  if (head.size() == 84 && size == 84 + 50 * static_cast<std::uint64_t>(count))
  {
    // A consistent binary STL, whatever its header text says.
    checkMeshCounts(file, "binary STL", count, 0, limits);
    return { "binary STL", size, count, 3ull * count };
  }
  const std::size_t first = head.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || head.compare(first, 5, "solid") != 0)
  {
    if (head.size() < 84)
      throw LoadError(file, "not an STL file: too short for a binary STL and no 'solid' line");
    claimFault(file, "binary STL", std::to_string(count) + " triangles",
      84 + 50 * static_cast<std::uint64_t>(count), size);
  }
  const MeshPrescan scan = asciiStl(file, size, limits);
  // assimp leaks the meshes it has built when its ASCII STL reader throws (io/StlAsciiCheck.h).
  const std::string text =
    readBoundedFile(file, limits.maxMeshFileBytes, "mesh", "maxMeshFileBytes");
  if (const std::string fault = asciiStlParseFault(text); !fault.empty())
    throw LoadError(file, "malformed ASCII STL: " + fault);
  return scan;
}

namespace
{

/// The material libraries assimp will read beside the OBJ: each present one a regular file within
/// limits.maxMaterialFileBytes; returns their paths.
std::vector<std::string> checkMaterialLibraries(
  const std::string& file, const std::vector<std::string>& libraries, const InputLimits& limits)
{
  std::vector<std::string> out;
  const fs::path dir = fs::path(file).parent_path();
  for (const std::string& name : libraries)
  {
    const fs::path lib = fs::path(name).is_absolute() ? fs::path(name) : dir / name;
    std::error_code ec;
    if (!fs::exists(lib, ec))
      continue; // assimp skips an absent library; the mesh still loads
    if (!fs::is_regular_file(lib, ec))
      throw LoadError(file, "material library '" + name + "' is not a regular file");
    const std::uint64_t bytes = fs::file_size(lib, ec);
    if (bytes > limits.maxMaterialFileBytes)
      throw LoadError(file,
        "material library '" + name + "' is " + std::to_string(bytes) +
          " bytes, more than the limit of " + std::to_string(limits.maxMaterialFileBytes) +
          " bytes (InputLimits::maxMaterialFileBytes)");
    out.push_back(lib.string());
  }
  return out;
}

} // namespace

MeshPrescan prescanObj(const std::string& file, std::uint64_t size, const InputLimits& limits)
{
  // Line by line in pieces of 1 MiB: the first word of a line says what it is; only face lines
  // ("f", corners counted) and material library lines are read further, others are skipped to
  // their newline at once.
  MeshPrescan p{ "OBJ", size, 0, 0 };
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw LoadError(file, "cannot be opened for reading");
  std::vector<char> buffer(1u << 20);
  enum class Line
  {
    Start, // before the first word
    Word,  // in the first word (kept in `word`)
    Skip,  // a line of no interest
    Face,
    Material
  } line = Line::Start;
  std::string word, name;
  std::vector<std::string> libraries;
  std::uint64_t corners = 0;
  bool inToken = false;
  auto endLine = [&]
  {
    if (line == Line::Face && corners >= 3)
      p.triangles += corners - 2;
    if (line == Line::Material && !name.empty() && libraries.size() < 64)
      libraries.push_back(name);
    if (line == Line::Word && word == "v")
      ++p.vertices;
    if (p.triangles > limits.maxTriangles || p.vertices > limits.maxVertices ||
      corners > limits.maxTriangles + 2)
      checkMeshCounts(file, p.format, corners > limits.maxTriangles + 2 ? UINT64_MAX : p.triangles,
        p.vertices, limits);
    line = Line::Start;
    word.clear();
    name.clear();
    corners = 0;
    inToken = false;
  };
  while (in)
  {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const char* c = buffer.data();
    const char* end = c + in.gcount();
    for (; c < end; ++c)
    {
      if (*c == '\n')
      {
        endLine();
        continue;
      }
      const bool blank = isBlank(static_cast<unsigned char>(*c));
      switch (line)
      {
        case Line::Start:
          if (!blank)
          {
            line = Line::Word;
            word.push_back(*c);
          }
          break;
        case Line::Word:
          if (!blank)
          {
            if (word.size() < 8)
              word.push_back(*c);
            break;
          }
          if (word == "v")
          {
            ++p.vertices;
            line = Line::Skip;
          }
          else
            line = word == "f" ? Line::Face : word == "mtllib" ? Line::Material : Line::Skip;
          break;
        case Line::Skip:
        {
          const void* nl = std::memchr(c, '\n', static_cast<std::size_t>(end - c));
          c = nl ? static_cast<const char*>(nl) - 1 : end - 1;
          break;
        }
        case Line::Face:
          if (!blank && !inToken)
            ++corners;
          inToken = !blank;
          break;
        case Line::Material:
          if (!blank && name.size() < 4096)
            name.push_back(*c); // one library per line; names with spaces are kept whole
          else if (blank && !name.empty())
            name.push_back(' ');
          break;
      }
    }
  }
  endLine();
  for (std::string& lib : libraries)
    while (!lib.empty() && lib.back() == ' ')
      lib.pop_back();
  p.sideFiles = checkMaterialLibraries(file, libraries, limits);
  return p;
}

namespace
{

// assimp splits a header line into words at spaces and tabs only and ends a line at a form feed or
// a NUL too; other control characters would make this scan and assimp read different words.
void checkPlyHeaderLine(const std::string& file, const std::string& line, int number)
{
  for (const char c : line)
  {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 && c != '\t' && c != '\r')
    {
      static const char* hex = "0123456789abcdef";
      throw LoadError(file, "PLY header line " + std::to_string(number) +
          " holds a control character (byte 0x" + hex[u >> 4] + hex[u & 15] +
          "); header words are separated by spaces or tabs");
    }
  }
}

} // namespace

MeshPrescan prescanPly(const std::string& file, std::uint64_t size, const InputLimits& limits)
{
  constexpr std::size_t kMaxHeader = 64 * 1024;
  const std::string head = readHead(file, kMaxHeader);
  // A line of its own: assimp searches a header without one (e.g. "xend_header") forever.
  std::size_t end = std::string::npos;
  for (std::size_t at = head.find("\nend_header");
       at != std::string::npos && end == std::string::npos; at = head.find("\nend_header", at + 1))
    if (at + 11 == head.size() || isBlank(head[at + 11]))
      end = at + 1;
  if (head.compare(0, 3, "ply") != 0)
    throw LoadError(file, "not a PLY file (no 'ply' line)");
  if (end == std::string::npos)
    throw LoadError(file,
      "PLY header without 'end_header' in its first " + std::to_string(kMaxHeader) + " bytes");
  end = head.find('\n', end);
  // assimp seeks for the end of a header that the file's end cuts off, forever.
  if (end == std::string::npos)
    throw LoadError(file, "PLY header whose 'end_header' line has no line end");
  const std::uint64_t body = size - (end + 1);
  std::istringstream lines(head.substr(0, end));
  std::string line, format;
  std::vector<PlyElement> elements;
  std::vector<std::string> types;
  for (int number = 1; std::getline(lines, line); ++number)
  {
    checkPlyHeaderLine(file, line, number);
    std::istringstream words(line);
    std::string key;
    words >> key;
    // assimp ends an element's property list at the first line that is not a property, so a line
    // it does not know would make it read another layout than this scan.
    if (!key.empty() && key != "ply" && key != "format" && key != "comment" && key != "obj_info" &&
      key != "element" && key != "property" && key != "end_header")
      throw LoadError(file, "PLY header line " + std::to_string(number) + " starts with '" +
          key.substr(0, 40) + "', not a PLY keyword");
    if (key == "property" && elements.empty())
      throw LoadError(file, "PLY header line " + std::to_string(number) +
          ": a property before any element");
    if (key == "format")
      words >> format;
    else if (key == "element")
    {
      PlyElement e;
      std::string count;
      words >> e.name >> count;
      if (!parseCount(count, e.count))
        throw LoadError(file, "PLY element '" + e.name + "' has a bad count '" + count + "'");
      // assimp 5.2 corrupts its heap on a second element of a name it knows (two vertex lists
      // freed as one); no PLY writer declares an element twice.
      if (std::any_of(elements.begin(), elements.end(),
            [&](const PlyElement& other) { return other.name == e.name; }))
        throw LoadError(file, "PLY header line " + std::to_string(number) + ": a second element '" +
            e.name.substr(0, 40) + "'");
      elements.push_back(e);
    }
    else if (key == "property" && !elements.empty())
    {
      std::string type, countType;
      words >> type;
      const bool binary = format != "ascii";
      PlyProperty prop;
      if (type == "list")
      {
        std::string itemType;
        words >> countType >> itemType;
        types.push_back(countType);
        types.push_back(itemType);
        prop.list = true;
        prop.countType = countType;
        prop.type = itemType;
        elements.back().minBytes += binary ? std::max<std::uint64_t>(plyTypeSize(countType), 1) : 2;
      }
      else
      {
        types.push_back(type);
        prop.type = type;
        elements.back().minBytes += binary ? std::max<std::uint64_t>(plyTypeSize(type), 1) : 2;
      }
      words >> prop.name;
      elements.back().properties.push_back(prop);
    }
  }
  // assimp reads a PLY of another format as text, and its triangulation then aborts the process
  // on an assertion (assimp 5.2, TriangulateProcess).
  if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
    throw LoadError(file,
      "PLY 'format' line names no known format (ascii, binary_little_endian, binary_big_endian)");
  if (format == "ascii" && hasNulByte(file))
    throw LoadError(file, "ASCII PLY with a NUL byte (assimp's triangulation aborts on it)");
  checkPlyProperties(file, elements, types);
  const std::string kind = format == "ascii" ? "ASCII PLY" : "binary PLY";
  MeshPrescan p{ kind, size, 0, 0 };
  std::uint64_t needed = 0;
  for (const PlyElement& e : elements)
  {
    needed = addSat(needed, mulSat(e.count, std::max<std::uint64_t>(e.minBytes, 1)));
    if (needed > body)
      claimFault(file, kind, std::to_string(e.count) + " " + e.name + " elements",
        addSat(needed, size - body), size);
    if (e.name == "vertex")
      p.vertices += e.count;
    else if (e.name == "face")
      p.triangles += e.count;
    else if (e.count > 100000)
      throw LoadError(file,
        kind + " element '" + e.name + "' has " + std::to_string(e.count) +
          " instances; elements other than vertex and face may have at most 100000");
  }
  checkMeshCounts(file, kind, p.triangles, p.vertices, limits);
  for (const char* needed : { "vertex", "face" })
    if (std::none_of(elements.begin(), elements.end(),
          [&](const PlyElement& e) { return e.name == needed; }))
      throw LoadError(file, std::string("PLY without a '") + needed + "' element (no triangles)");
  if (format == "ascii")
    checkAsciiPlyBody(file, size - body, elements);
  else
    checkBinaryPlyBody(file, size - body, elements, format == "binary_big_endian");
  return p;
}

MeshPrescan prescanOff(const std::string& file, std::uint64_t size, const InputLimits& limits)
{
  // OFF [NV NF NE]: the first three numbers after the keyword, comments skipped.
  const std::string head = readHead(file, 4096);
  std::istringstream in(head);
  std::string line, word;
  std::vector<std::string> words;
  bool keyword = false;
  while (words.size() < 3 && std::getline(in, line))
  {
    line = line.substr(0, line.find('#'));
    std::istringstream ws(line);
    while (words.size() < 3 && ws >> word)
    {
      if (!keyword)
      {
        keyword = true;
        if (word.size() >= 3 && word.compare(word.size() - 3, 3, "OFF") == 0)
          continue;
        throw LoadError(file, "not an OFF file (it does not begin with 'OFF')");
      }
      words.push_back(word);
    }
  }
  std::uint64_t nv = 0, nf = 0;
  if (words.size() < 2 || !parseCount(words[0], nv) || !parseCount(words[1], nf))
    throw LoadError(file, "OFF header without vertex and face counts");
  // Every vertex takes at least "0 0 0\n", every face at least "0\n".
  const std::uint64_t needed = addSat(mulSat(nv, 6), mulSat(nf, 2));
  if (needed > size)
    claimFault(file, "OFF", std::to_string(nv) + " vertices and " + std::to_string(nf) + " faces",
      needed, size);
  checkMeshCounts(file, "OFF", nf, nv, limits);
  return { "OFF", size, nf, nv };
}

} // namespace graspbox
