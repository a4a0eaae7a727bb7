#pragma once
// A simplicial convex hull in 6-D wrench space grown one point at a time by the beneath-beyond
// method (Preparata & Shamos, "Computational Geometry: An Introduction", 1985, Sec. 3.4; Clarkson &
// Shor 1989): the facets visible from the new point are removed and the horizon ridges are joined
// to it. The expanding-polytope search for the Ferrari-Canny epsilon (ExpandingPolytope.h) grows
// one of these inside conv{w_ij}. Every facet is a 6-vertex simplex with its outward unit normal,
// oriented away from a fixed interior point; degenerate steps (a new facet too thin for an accurate
// normal, or a horizon that is not a closed ridge cycle) are reported, never guessed.
#include "closure/WrenchSpace.h"

#include <queue>

#include <array>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace graspbox
{

/// One simplicial facet: normal . x = offset on it, normal . x < offset inside.
struct HullFacet
{
  std::array<int, 6> vertices{}; ///< column indices into the point matrix
  std::array<int, 6>
    neighbours{};                 ///< neighbours[s]: the facet across the ridge without vertices[s]
  Wrench normal = Wrench::Zero(); ///< unit, pointing out of the hull
  double offset = 0.0;            ///< normal . x on the facet; the origin's signed inside distance
  bool alive = true;
};

class IncrementalHull
{
public:
  enum class Status
  {
    Ok,
    Degenerate ///< a facet too thin for an accurate normal, or an inconsistent horizon
  };

  /// Starts a hull of the columns of points from the simplex of seven affinely independent
  /// columns; the interior point is their centroid. The points stay owned by the caller and must
  /// outlive the use of the hull; scale is their size (e.g. the largest column norm), and the
  /// tolerances below are relative to it. Degenerate when a facet of the simplex is too thin.
  /// May be called again on the same object (its storage is reused). At most 4096 points.
  Status initialise(const WrenchMatrix& points, double scale, const std::array<int, 7>& simplex);

  /// Adds column p, which lies beyond facet `from` (normal . p > offset + visibilityTolerance()):
  /// removes every facet visible from p (a connected set containing `from`) and joins p to the
  /// horizon. Degenerate leaves the hull unusable.
  Status add(int p, int from);

  /// The live facet whose offset is smallest (the one nearest the origin when the origin is
  /// inside); -1 when there are none.
  int nearestFacet();

  const HullFacet& facet(int index) const
  {
    return facets_[static_cast<std::size_t>(index)];
  }
  int liveFacets() const
  {
    return live_;
  }
  /// Facets created so far, including those removed since.
  int createdFacets() const
  {
    return static_cast<int>(facets_.size());
  }
  /// A point is beyond a facet when normal . p - offset exceeds this.
  double visibilityTolerance() const
  {
    return 1e-11 * scale_;
  }

private:
  /// A ridge through the new point, keyed by its four other vertices (sorted, 12 bits each).
  struct SubRidge
  {
    std::uint64_t key = 0;
    int facet = -1; ///< -1: empty slot of the hash table
    int slot = 0;
  };
  /// The hyperplane of f, oriented; uF, uG: the normals of the two facets meeting at the ridge
  /// f shares with them (f.vertices[0..4]), when f joins a horizon ridge to a new point.
  Status makeFacet(HullFacet& f, const Wrench* uF = nullptr, const Wrench* uG = nullptr) const;
  int push(const HullFacet& f);
  void collectVisible(int p, int from);
  Status joinHorizon(int p);
  Status linkSubRidge(std::uint64_t key, int facet, int slot);

  const WrenchMatrix* points_ = nullptr;
  double scale_ = 1.0;
  Wrench interior_ = Wrench::Zero();
  std::vector<HullFacet> facets_;
  std::vector<int> visible_;
  std::vector<int> mark_; ///< per facet: the point whose visibility was last evaluated, + 1
  std::vector<char> isVisible_;
  std::vector<SubRidge> table_; ///< open addressing, a power of two long
  int pending_ = 0;             ///< sub-ridges seen once so far in this step
  /// (offset, facet) of every facet created, smallest offset on top; removed ones are skipped.
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>,
    std::greater<std::pair<double, int>>>
    byOffset_;
  int live_ = 0;
};

} // namespace graspbox
