#pragma once
// The q-quantile (0 <= q <= 1) of a sample, linearly interpolated between order statistics (the
// median for q = 0.5, the maximum for q = 1); 0 for an empty sample. Shared by the benchmarks.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace graspbox::bench
{

inline double quantile(std::vector<double> v, double q)
{
  if (v.empty())
    return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(pos));
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

} // namespace graspbox::bench
