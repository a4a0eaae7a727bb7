#include "closure/IncrementalHull.h"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace graspbox
{
namespace
{
// A new facet whose last vertex lies closer than this (times the scale) to the affine span of the
// other five would get a normal too inaccurate to trust (error ~ 1e-16 / distance).
constexpr double kThinFacet = 1e-7;

// The unit normal of the hyperplane through six points: Householder QR of the five differences
// to the first (written out for the fixed 6 x 5 size), the normal being Q's last column. The last
// point's difference is reduced last, so the last diagonal entry of R is its distance from the
// span of the other five; any |R_cc| below kThinFacet * scale makes the facet degenerate.
bool hyperplaneNormal(const WrenchMatrix& P, const std::array<int, 6>& v, double scale, Wrench& n)
{
  double a[5][6];
  for (int c = 0; c < 5; ++c)
    for (int r = 0; r < 6; ++r)
      a[c][r] = P(r, v[static_cast<std::size_t>(c + 1)]) - P(r, v[0]);
  double h[5][6]; // Householder vectors, h[c][c..5], with h . h = 2
  for (int c = 0; c < 5; ++c)
  {
    double norm2 = 0.0;
    for (int r = c; r < 6; ++r)
      norm2 += a[c][r] * a[c][r];
    const double norm = std::sqrt(norm2);
    if (!(norm > kThinFacet * scale))
      return false;
    const double alpha = a[c][c] > 0.0 ? -norm : norm;
    // v = x - alpha e_c, scaled so that v . v = 2: |v|^2 = 2 norm (norm + |x_c|).
    const double scaleV = 1.0 / std::sqrt(norm * (norm + std::abs(a[c][c])));
    for (int r = c; r < 6; ++r)
      h[c][r] = a[c][r] * scaleV;
    h[c][c] = (a[c][c] - alpha) * scaleV;
    for (int d = c + 1; d < 5; ++d)
    {
      double dot = 0.0;
      for (int r = c; r < 6; ++r)
        dot += h[c][r] * a[d][r];
      for (int r = c; r < 6; ++r)
        a[d][r] -= dot * h[c][r];
    }
  }
  // n = H_0 H_1 .. H_4 e_5.
  n = Wrench::Unit(5);
  for (int c = 4; c >= 0; --c)
  {
    double dot = 0.0;
    for (int r = c; r < 6; ++r)
      dot += h[c][r] * n[r];
    for (int r = c; r < 6; ++r)
      n[r] -= dot * h[c][r];
  }
  n.normalize();
  return true;
}

// The normal of the facet joining a horizon ridge (v[0..4]) to the new point v[5], from the unit
// normals uF, uG of the two facets that met at the ridge: the ridge's directions are orthogonal to
// both, so when they are not nearly parallel the new normal lies in their plane, orthogonal to
// v[5] - v[0], and |(a, b)| below is v[5]'s distance from the ridge's span. Accepted only when it
// is orthogonal to the ridge's edges to within 1e-13 of the scale (errors inherited from uF and uG
// would show there); otherwise the caller takes the QR above. About a fifth of its cost.
bool ridgeNormal(const WrenchMatrix& P, const std::array<int, 6>& v, const Wrench& uF,
  const Wrench& uG, double scale, Wrench& n)
{
  Wrench e2 = uG - uF.dot(uG) * uF;
  const double sine = e2.norm();
  if (!(sine > 0.05))
    return false;
  e2 /= sine;
  const Wrench r0 = P.col(v[0]);
  const Wrench q = P.col(v[5]) - r0;
  const double a = q.dot(uF), b = q.dot(e2);
  const double distance = std::sqrt(a * a + b * b);
  if (!(distance > kThinFacet * scale))
    return false;
  n = (b * uF - a * e2) / distance;
  for (int i = 1; i < 5; ++i)
    if (!(std::abs(n.dot(P.col(v[static_cast<std::size_t>(i)]) - r0)) <= 1e-13 * scale))
      return false;
  return true;
}

// The five ridge vertices sorted and packed, 12 bits each (columns < 4096): removing one field
// gives the key of the ridge through the new point without that vertex, already sorted.
struct PackedRidge
{
  std::uint64_t packed = 0;
  std::array<int, 5> slotOf{}; ///< slotOf[i]: the facet slot of the i-th smallest vertex
};

PackedRidge packRidge(const std::array<int, 6>& v)
{
  std::array<int, 5> slot = { 0, 1, 2, 3, 4 };
  for (int i = 1; i < 5; ++i) // insertion sort of five slots by vertex
    for (int j = i; j > 0 &&
         v[static_cast<std::size_t>(slot[static_cast<std::size_t>(j)])] <
           v[static_cast<std::size_t>(slot[static_cast<std::size_t>(j - 1)])];
         --j)
      std::swap(slot[static_cast<std::size_t>(j)], slot[static_cast<std::size_t>(j - 1)]);
  PackedRidge r;
  r.slotOf = slot;
  for (int i = 0; i < 5; ++i)
    r.packed = (r.packed << 12) |
      static_cast<std::uint64_t>(v[static_cast<std::size_t>(slot[static_cast<std::size_t>(i)])]);
  return r;
}

// The packed key without the i-th smallest vertex (field 4 - i from the bottom).
std::uint64_t withoutField(std::uint64_t packed, int i)
{
  const int shift = 12 * (4 - i);
  const std::uint64_t low = packed & ((std::uint64_t{ 1 } << shift) - 1);
  return ((packed >> (shift + 12)) << shift) | low;
}
} // namespace

// The hyperplane through f's six vertices (vertices[5] measured last), oriented away from the
// interior point.
IncrementalHull::Status IncrementalHull::makeFacet(
  HullFacet& f, const Wrench* uF, const Wrench* uG) const
{
  Wrench n;
  const bool fromRidge = uF && uG && ridgeNormal(*points_, f.vertices, *uF, *uG, scale_, n);
  if (!fromRidge && !hyperplaneNormal(*points_, f.vertices, scale_, n))
    return Status::Degenerate;
  const Wrench ref = points_->col(f.vertices[0]);
  const double side = n.dot(interior_ - ref);
  if (!(std::abs(side) > 1e-12 * scale_))
    return Status::Degenerate;
  if (side > 0.0)
    n = -n;
  f.normal = n;
  f.offset = n.dot(ref);
  f.alive = true;
  return Status::Ok;
}

IncrementalHull::Status IncrementalHull::initialise(
  const WrenchMatrix& points, double scale, const std::array<int, 7>& simplex)
{
  points_ = &points;
  scale_ = scale > 0.0 ? scale : 1.0;
  facets_.clear();
  mark_.clear();
  isVisible_.clear();
  byOffset_ = {};
  live_ = 0;
  interior_.setZero();
  for (int v : simplex)
    interior_ += points.col(v);
  interior_ /= 7.0;
  // Facet s leaves out simplex[s]; its neighbour across the ridge without simplex[t] is facet t.
  for (int s = 0; s < 7; ++s)
  {
    HullFacet f;
    int slot = 0;
    for (int t = 0; t < 7; ++t)
    {
      if (t == s)
        continue;
      f.vertices[static_cast<std::size_t>(slot)] = simplex[static_cast<std::size_t>(t)];
      f.neighbours[static_cast<std::size_t>(slot)] = t;
      ++slot;
    }
    if (makeFacet(f) != Status::Ok)
      return Status::Degenerate;
    push(f);
  }
  return Status::Ok;
}

int IncrementalHull::push(const HullFacet& f)
{
  const int index = static_cast<int>(facets_.size());
  facets_.push_back(f);
  mark_.push_back(0);
  isVisible_.push_back(0);
  byOffset_.emplace(f.offset, index);
  ++live_;
  return index;
}

int IncrementalHull::nearestFacet()
{
  while (!byOffset_.empty() && !facets_[static_cast<std::size_t>(byOffset_.top().second)].alive)
    byOffset_.pop();
  return byOffset_.empty() ? -1 : byOffset_.top().second;
}

// Breadth-first over the neighbours from `from`: the facets visible from p form a connected set.
void IncrementalHull::collectVisible(int p, int from)
{
  const Wrench x = points_->col(p);
  const double tol = visibilityTolerance();
  visible_.clear();
  visible_.push_back(from);
  mark_[static_cast<std::size_t>(from)] = p + 1;
  isVisible_[static_cast<std::size_t>(from)] = 1;
  for (std::size_t q = 0; q < visible_.size(); ++q)
  {
    const HullFacet& f = facets_[static_cast<std::size_t>(visible_[q])];
    for (int g : f.neighbours)
    {
      const auto gi = static_cast<std::size_t>(g);
      if (mark_[gi] == p + 1)
        continue;
      mark_[gi] = p + 1;
      const HullFacet& h = facets_[gi];
      const bool sees = h.normal.dot(x) - h.offset > tol;
      isVisible_[gi] = sees ? 1 : 0;
      if (sees)
        visible_.push_back(g);
    }
  }
}

// One new facet per horizon ridge (a visible facet's ridge shared with a facet not visible):
// the ridge's five vertices and p, with p in the slot of the vertex it replaces, moved last.
IncrementalHull::Status IncrementalHull::joinHorizon(int p)
{
  int horizon = 0;
  for (int fi : visible_)
    for (int g : facets_[static_cast<std::size_t>(fi)].neighbours)
      horizon += isVisible_[static_cast<std::size_t>(g)] ? 0 : 1;
  if (horizon == 0)
    return Status::Degenerate;
  std::size_t size = 64;
  while (size < static_cast<std::size_t>(10 * horizon))
    size *= 2;
  table_.assign(size, SubRidge{});
  pending_ = 0;
  for (int fi : visible_)
  {
    for (int s = 0; s < 6; ++s)
    {
      const HullFacet& old = facets_[static_cast<std::size_t>(fi)];
      const int g = old.neighbours[static_cast<std::size_t>(s)];
      if (isVisible_[static_cast<std::size_t>(g)])
        continue;
      HullFacet n;
      n.vertices = old.vertices;
      std::swap(n.vertices[static_cast<std::size_t>(s)], n.vertices[5]);
      n.vertices[5] = p;
      n.neighbours.fill(-1);
      n.neighbours[5] = g;
      if (makeFacet(n, &old.normal, &facets_[static_cast<std::size_t>(g)].normal) != Status::Ok)
        return Status::Degenerate;
      const int ni = push(n); // invalidates `old`
      for (int& a : facets_[static_cast<std::size_t>(g)].neighbours)
        if (a == fi)
          a = ni;
      const PackedRidge ridge = packRidge(n.vertices);
      for (int i = 0; i < 5; ++i)
        if (linkSubRidge(withoutField(ridge.packed, i), ni,
              ridge.slotOf[static_cast<std::size_t>(i)]) != Status::Ok)
          return Status::Degenerate;
    }
  }
  return pending_ == 0 ? Status::Ok : Status::Degenerate;
}

// The new facets meet each other across ridges through p: each such ridge (p and four horizon
// vertices) must be shared by exactly two new facets, else the horizon is not a closed cycle.
// The first facet to name a ridge waits in the hash table; the second links both.
IncrementalHull::Status IncrementalHull::linkSubRidge(std::uint64_t key, int facet, int slot)
{
  const std::size_t mask = table_.size() - 1;
  std::size_t i = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 40) & mask;
  for (;; i = (i + 1) & mask)
  {
    SubRidge& e = table_[i];
    if (e.facet == -1)
    {
      e = SubRidge{ key, facet, slot };
      ++pending_;
      return Status::Ok;
    }
    if (e.key != key)
      continue;
    if (e.facet < 0) // already matched twice: a third facet on one ridge
      return Status::Degenerate;
    facets_[static_cast<std::size_t>(e.facet)].neighbours[static_cast<std::size_t>(e.slot)] = facet;
    facets_[static_cast<std::size_t>(facet)].neighbours[static_cast<std::size_t>(slot)] = e.facet;
    e.facet = -2;
    --pending_;
    return Status::Ok;
  }
}

IncrementalHull::Status IncrementalHull::add(int p, int from)
{
  collectVisible(p, from);
  for (int fi : visible_)
  {
    facets_[static_cast<std::size_t>(fi)].alive = false;
    --live_;
  }
  const Status s = joinHorizon(p);
  for (int fi : visible_)
    isVisible_[static_cast<std::size_t>(fi)] = 0;
  return s;
}

} // namespace graspbox
