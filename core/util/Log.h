#pragma once
// One logging facade. Core code logs through it; the GUI installs a sink that feeds its log panel,
// the CLI one that writes to stderr. Thread safe.
#include <functional>
#include <string>

namespace graspbox::log
{

enum class Level
{
  Debug = 0,
  Info = 1,
  Warn = 2,
  Error = 3,
  Off = 4
};

using Sink = std::function<void(Level, const std::string&)>;

/// Replaces the sink (the default writes "[level] message" to stderr). Returns the previous one.
Sink setSink(Sink sink);
/// Messages below this level are dropped before formatting reaches the sink. Default: Warn.
void setLevel(Level level);
Level level();
void write(Level level, const std::string& message);
inline void debug(const std::string& m)
{
  write(Level::Debug, m);
}
inline void info(const std::string& m)
{
  write(Level::Info, m);
}
inline void warn(const std::string& m)
{
  write(Level::Warn, m);
}
inline void error(const std::string& m)
{
  write(Level::Error, m);
}
const char* levelName(Level level);

} // namespace graspbox::log
