// File-size checks shared by the loaders: a file is measured before a byte of it is read.
#include "io/InputLimits.h"

#include "util/Error.h"

#include <filesystem>
#include <fstream>

namespace graspbox
{

namespace fs = std::filesystem;

std::uint64_t checkFileSize(
  const std::string& file, std::uint64_t maxBytes, const char* kind, const char* limitName)
{
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (ec || !fs::exists(status))
    throw LoadError(file, "no such file");
  if (!fs::is_regular_file(status))
    throw LoadError(file, "not a regular file");
  const std::uint64_t size = fs::file_size(file, ec);
  if (ec)
    throw LoadError(file, "cannot be opened for reading");
  if (size > maxBytes)
    throw LoadError(file,
      std::string("the ") + kind + " file is " + std::to_string(size) +
        " bytes, more than the limit of " + std::to_string(maxBytes) +
        " bytes (InputLimits::" + limitName + ")");
  return size;
}

std::string readBoundedFile(
  const std::string& file, std::uint64_t maxBytes, const char* kind, const char* limitName)
{
  const std::uint64_t size = checkFileSize(file, maxBytes, kind, limitName);
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw LoadError(file, "cannot be opened for reading");
  // Read at most the measured size plus one byte: a file that grows meanwhile is refused, not
  // read without bound.
  std::string text(static_cast<std::size_t>(size) + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad())
    throw LoadError(file, "cannot be read");
  const auto got = static_cast<std::uint64_t>(in.gcount());
  if (got > size)
    throw LoadError(file, "the file grew while it was read");
  text.resize(static_cast<std::size_t>(got));
  return text;
}

} // namespace graspbox
