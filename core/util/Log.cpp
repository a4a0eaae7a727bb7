#include "util/Log.h"

#include <atomic>
#include <iostream>
#include <mutex>

namespace graspbox::log
{
namespace
{
std::mutex& sinkMutex()
{
  static std::mutex m;
  return m;
}
Sink& currentSink()
{
  static Sink sink = [](Level l, const std::string& m)
  { std::cerr << "[" << levelName(l) << "] " << m << "\n"; };
  return sink;
}
std::atomic<int> gLevel{ static_cast<int>(Level::Warn) };
} // namespace

Sink setSink(Sink sink)
{
  std::lock_guard<std::mutex> lock(sinkMutex());
  Sink old = std::move(currentSink());
  currentSink() = std::move(sink);
  return old;
}
void setLevel(Level l)
{
  gLevel = static_cast<int>(l);
}
Level level()
{
  return static_cast<Level>(gLevel.load());
}
void write(Level l, const std::string& message)
{
  if (static_cast<int>(l) < gLevel.load())
    return;
  std::lock_guard<std::mutex> lock(sinkMutex());
  if (currentSink())
    currentSink()(l, message);
}
const char* levelName(Level l)
{
  switch (l)
  {
    case Level::Debug:
      return "debug";
    case Level::Info:
      return "info";
    case Level::Warn:
      return "warning";
    case Level::Error:
      return "error";
    case Level::Off:
      return "off";
  }
  return "?";
}
} // namespace graspbox::log
