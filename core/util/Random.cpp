#include "util/Random.h"

#include <cmath>

namespace graspbox
{
namespace
{
std::uint64_t splitmix64(std::uint64_t& x)
{
  std::uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}
std::uint64_t rotl(std::uint64_t x, int k)
{
  return (x << k) | (x >> (64 - k));
}
} // namespace

Random::Random(std::uint64_t seed)
{
  std::uint64_t x = seed;
  for (auto& s : s_)
    s = splitmix64(x);
}

std::uint64_t Random::next()
{
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Random::uniform()
{
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}
double Random::uniform(double lo, double hi)
{
  return lo + (hi - lo) * uniform();
}

std::uint64_t Random::index(std::uint64_t n)
{
  // Rejection sampling keeps it unbiased.
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t v;
  do
  {
    v = next();
  } while (v >= limit);
  return v % n;
}

double Random::normal()
{
  if (haveSpare_)
  {
    haveSpare_ = false;
    return spare_;
  }
  double u1;
  do
  {
    u1 = uniform();
  } while (u1 <= 0.0);
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2.0 * M_PI * u2);
  haveSpare_ = true;
  return r * std::cos(2.0 * M_PI * u2);
}

Eigen::Vector3d Random::uniformInBox(const Eigen::Vector3d& half)
{
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i)
    v[i] = uniform(-half[i], half[i]);
  return v;
}

Random Random::fork()
{
  return Random(next());
}

} // namespace graspbox
