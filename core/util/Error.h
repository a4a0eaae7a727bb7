#pragma once
// Graspbox's one exception family. Bad input and misuse throw; expected planning outcomes
// (no IK, not closed, timeout) are status values, never exceptions.
#include <stdexcept>
#include <string>

namespace graspbox
{

/// Base of every exception Graspbox throws.
class Error : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// A file that cannot be read or understood. what() is "FILE: FAULT", one line.
class LoadError : public Error
{
public:
  LoadError(std::string file, const std::string& fault)
    : Error(file + ": " + fault)
    , file_(std::move(file))
    , fault_(fault)
  {
  }
  const std::string& file() const
  {
    return file_;
  }
  const std::string& fault() const
  {
    return fault_;
  }

private:
  std::string file_;
  std::string fault_;
};

/// Geometry that cannot serve where a solid is needed (flat, empty, non-finite).
class GeometryError : public Error
{
public:
  using Error::Error;
};

/// Arguments outside a function's contract (wrong sizes, unknown names, bad parameters).
class InvalidArgument : public Error
{
public:
  using Error::Error;
};

} // namespace graspbox
