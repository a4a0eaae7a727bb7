#pragma once
// Wall-clock milliseconds of a stage, for the timing keys of plans, paths and closure reports
// (never for a test's verdict).
#include <chrono>

namespace graspbox
{

using SteadyClock = std::chrono::steady_clock;

/// Milliseconds from `start` to now.
inline double msSince(SteadyClock::time_point start)
{
  return std::chrono::duration<double, std::milli>(SteadyClock::now() - start).count();
}

} // namespace graspbox
