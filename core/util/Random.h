#pragma once
// The one source of randomness. Every random choice in Graspbox draws from a Random seeded from
// the user's one seed, so the same seed gives the same result, byte for byte. The generator
// (xoshiro256**, seeded through splitmix64) and the distributions are implemented here rather
// than taken from <random>, whose distributions differ between standard libraries.
#include <Eigen/Core>

#include <cstdint>

namespace graspbox
{

class Random
{
public:
  explicit Random(std::uint64_t seed = 1);
  std::uint64_t next();
  /// Uniform in [0, 1).
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi);
  /// Uniform integer in [0, n); n > 0.
  std::uint64_t index(std::uint64_t n);
  /// Standard normal (Box-Muller, both values used).
  double normal();
  /// Each component uniform in [-half[i], half[i]).
  Eigen::Vector3d uniformInBox(const Eigen::Vector3d& half);
  /// A generator for a sub-task, derived deterministically from this one's stream.
  Random fork();

private:
  std::uint64_t s_[4];
  bool haveSpare_ = false;
  double spare_ = 0.0;
};

} // namespace graspbox
