// CollisionModel on FCL 0.7.
//
// FCL 0.7's mesh-versus-primitive distance is not used: its nearest points come back in the
// pair's own order (mesh first) and, for spheres, in local frames, and penetration leaves the
// distance uninitialised. So a distance query is either primitive-primitive (signed, GJK/EPA) or
// mesh-mesh (the primitive tessellated), whose results FCL gives in world frame and argument order.
// A link mesh that is convex (geometry/Mesh.h isConvex) counts as a primitive for distances.
#include "collision/CollisionModel.h"

#include "collision/MeshInside.h"
#include "geometry/PatchBoxes.h"
#include "util/Error.h"

#include <fcl/fcl.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <future>
#include <map>
#include <mutex>
#include <set>
#include <tuple>

namespace graspbox
{

namespace
{

using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

std::shared_ptr<Bvh> makeBvh(const Mesh& mesh);

/// A BVH built on first use: a primitive's tessellation (collide() and convex-convex distances use
/// the FCL shape, so most links of an arm never need theirs; building every one took most of a
/// cold plan, about 40 ms of the built-in robot's 50 ms) and the object's exact mesh (built on a
/// background thread from before the OCPs on, CollisionModel::prebuildDistanceGeometry).
/// Shared by a model's copies; std::call_once makes the first use on any thread build it exactly
/// once, and a use while another thread builds it waits for that.
class LazyBvh
{
public:
  explicit LazyBvh(std::shared_ptr<const Mesh> mesh)
    : mesh_(std::move(mesh))
  {
  }
  /// One already built.
  explicit LazyBvh(std::shared_ptr<Bvh> built)
  {
    std::call_once(once_, [&] { bvh_ = std::move(built); });
    ready_ = true;
  }
  const Bvh* get() const
  {
    std::call_once(once_, [this] { bvh_ = makeBvh(*mesh_); });
    ready_ = true;
    return bvh_.get();
  }
  bool ready() const
  {
    return ready_;
  }
  /// True for the first caller only: that prebuild queues it, later ones leave it to that one.
  bool claim() const
  {
    return !queued_.exchange(true);
  }

private:
  std::shared_ptr<const Mesh> mesh_;
  mutable std::once_flag once_;
  mutable std::shared_ptr<Bvh> bvh_;
  mutable std::atomic<bool> ready_{ false };
  mutable std::atomic<bool> queued_{ false };
};

/// Background builds a model started (prebuildDistanceGeometry); a copy starts with none, and
/// destroying the model waits for them (std::async's futures do).
struct BackgroundBuilds
{
  std::vector<std::future<void>> tasks;
  BackgroundBuilds() = default;
  BackgroundBuilds(const BackgroundBuilds&)
  {
  }
  BackgroundBuilds& operator=(const BackgroundBuilds&)
  {
    return *this;
  }
  BackgroundBuilds(BackgroundBuilds&&) = default;
  BackgroundBuilds& operator=(BackgroundBuilds&&) = default;
};

/// A closed mesh's inside test (MeshInsideGrid), built on first use and then shared by every
/// copy of the shape, on any thread (std::call_once).
class LazyInsideGrid
{
public:
  bool inside(const Mesh& mesh, const Eigen::Vector3d& p) const
  {
    std::call_once(once_, [&] { grid_ = std::make_unique<MeshInsideGrid>(mesh); });
    return grid_->inside(mesh, p);
  }

private:
  mutable std::once_flag once_;
  mutable std::unique_ptr<MeshInsideGrid> grid_;
};

/// One piece of geometry in its owner's frame (a link, an obstacle, the object).
struct Shape
{
  std::shared_ptr<fcl::CollisionGeometryd> native;         // FCL shape or BVH; null: bvh's
  bool primitive = false;                                  // native is convex: signed GJK distance
  bool convexMesh = false;                                 // a convex mesh: collide() takes bvh
  std::shared_ptr<const LazyBvh> bvh;                      // triangle mesh of the geometry
  Mesh mesh;                                               // the same triangles, geometry frame
  bool closed = false;                                     // mesh bounds a solid (inside tests)
  std::shared_ptr<const LazyInsideGrid> inside;            // when closed: its inside test
  Eigen::AlignedBox3d bounds;                              // of mesh, when closed (inside tests)
  Eigen::Isometry3d local = Eigen::Isometry3d::Identity(); // geometry frame in owner frame
  Eigen::Vector3d sphereCentre = Eigen::Vector3d::Zero();  // a sphere enclosing the geometry,
  double sphereRadius = 0.0;                               // geometry frame (surface bounds)
};

/// The sphere around a mesh's bounds' centre through its farthest vertex.
void encloseMesh(Shape& s)
{
  s.sphereCentre = s.mesh.bounds().center();
  s.sphereRadius = 0.0;
  for (const Eigen::Vector3d& v : s.mesh.vertices)
    s.sphereRadius = std::max(s.sphereRadius, (v - s.sphereCentre).norm());
}

std::shared_ptr<Bvh> makeBvh(const Mesh& mesh)
{
  std::vector<fcl::Vector3d> pts(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> tris;
  tris.reserve(mesh.triangles.size());
  for (const Eigen::Vector3i& t : mesh.triangles)
    tris.emplace_back(t[0], t[1], t[2]);
  auto bvh = std::make_shared<Bvh>();
  bvh->beginModel(static_cast<int>(tris.size()), static_cast<int>(pts.size()));
  bvh->addSubModel(pts, tris);
  bvh->endModel();
  bvh->computeLocalAABB();
  return bvh;
}

void requireMesh(const Mesh& mesh, const std::string& what)
{
  if (mesh.empty())
    throw InvalidArgument("CollisionModel: " + what + " has no triangles");
  if (!mesh.allFinite())
    throw InvalidArgument("CollisionModel: " + what + " has non-finite vertices");
  const int n = static_cast<int>(mesh.vertices.size());
  for (const Eigen::Vector3i& t : mesh.triangles)
    if ((t.array() < 0).any() || (t.array() >= n).any())
      throw InvalidArgument("CollisionModel: " + what + " has a triangle index out of range");
}

/// A triangle mesh; its BVH built now, or on first use when `lazy`.
Shape meshShape(const Mesh& mesh, const std::string& what, bool lazy = false)
{
  requireMesh(mesh, what);
  Shape s;
  s.mesh = mesh;
  if (lazy)
    s.bvh = std::make_shared<const LazyBvh>(std::make_shared<const Mesh>(mesh));
  else
  {
    auto bvh = makeBvh(mesh);
    s.bvh = std::make_shared<const LazyBvh>(bvh);
    s.native = bvh;
  }
  s.closed = isClosed(mesh);
  if (s.closed)
  {
    s.bounds = mesh.bounds();
    s.inside = std::make_shared<const LazyInsideGrid>();
  }
  encloseMesh(s);
  return s;
}

Shape convexShape(const Mesh& mesh, const std::string& what)
{
  Shape s = meshShape(mesh, what, true);
  auto verts =
    std::make_shared<std::vector<fcl::Vector3d>>(mesh.vertices.begin(), mesh.vertices.end());
  auto faces = std::make_shared<std::vector<int>>();
  faces->reserve(4 * mesh.triangles.size());
  for (const Eigen::Vector3i& t : mesh.triangles)
  {
    faces->push_back(3);
    faces->insert(faces->end(), { t[0], t[1], t[2] });
  }
  s.native = std::make_shared<fcl::Convexd>(verts, static_cast<int>(mesh.triangles.size()), faces);
  s.native->computeLocalAABB();
  s.primitive = true;
  return s;
}

/// The lazy BVH of a primitive's tessellation, one per distinct primitive in the process: the
/// tessellation and so its BVH depend only on the kind and the dimensions (the origin is kept
/// apart), and a hand's fingers repeat the same few spheres and cylinders. Entries live as long
/// as a shape holds them.
std::shared_ptr<const LazyBvh> primitiveBvh(const Geometry& g, const Mesh& tessellation)
{
  using Key = std::tuple<int, double, double, double, double, double>;
  static std::mutex mutex;
  static std::map<Key, std::weak_ptr<const LazyBvh>> shared;
  const Key key{ static_cast<int>(g.kind), g.size.x(), g.size.y(), g.size.z(), g.radius, g.length };
  std::lock_guard<std::mutex> lock(mutex);
  std::weak_ptr<const LazyBvh>& slot = shared[key];
  std::shared_ptr<const LazyBvh> bvh = slot.lock();
  if (!bvh)
  {
    bvh = std::make_shared<const LazyBvh>(std::make_shared<const Mesh>(tessellation));
    slot = bvh;
  }
  return bvh;
}

/// Primitive geometries become FCL shapes (and a tessellation for mesh-mesh distances).
Shape geometryShape(const Geometry& g, const std::string& what)
{
  Shape s;
  switch (g.kind)
  {
    case Geometry::Kind::Box:
      s.native = std::make_shared<fcl::Boxd>(g.size.x(), g.size.y(), g.size.z());
      break;
    case Geometry::Kind::Cylinder:
      s.native = std::make_shared<fcl::Cylinderd>(g.radius, g.length);
      break;
    case Geometry::Kind::Sphere:
      s.native = std::make_shared<fcl::Sphered>(g.radius);
      break;
    case Geometry::Kind::Mesh:
      if (!g.mesh)
        throw InvalidArgument("CollisionModel: " + what + " is a mesh geometry without a mesh");
      // A convex mesh (a fingertip's cap, a hull) is a convex shape: GJK against the object's
      // convex pieces and the primitives instead of a BVH traversal, ten times faster.
      // Yes/no collision queries keep its BVH, whose bounding volumes answer far pairs at once
      // where GJK would scan every vertex.
      s = isConvex(*g.mesh) ? convexShape(*g.mesh, what) : meshShape(*g.mesh, what);
      s.convexMesh = s.primitive;
      s.local = g.origin;
      return s;
  }
  s.mesh = g.toMesh();
  requireMesh(s.mesh, what);
  s.bvh = primitiveBvh(g, s.mesh);
  s.closed = true;
  s.bounds = s.mesh.bounds();
  s.inside = std::make_shared<const LazyInsideGrid>();
  s.primitive = true;
  s.native->computeLocalAABB();
  s.local = g.origin;
  // The primitive itself, not its tessellation, whose faces lie inside it.
  s.sphereRadius = g.kind == Geometry::Kind::Box ? 0.5 * g.size.norm()
    : g.kind == Geometry::Kind::Sphere           ? g.radius
                                                 : std::hypot(g.radius, 0.5 * g.length);
  return s;
}

Eigen::Vector3d triangleNormal(const Mesh& m, int t)
{
  const Eigen::Vector3i& f = m.triangles[t];
  const Eigen::Vector3d n =
    (m.vertices[f[1]] - m.vertices[f[0]]).cross(m.vertices[f[2]] - m.vertices[f[0]]);
  const double len = n.norm();
  return len > 0.0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
}

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0)
    return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3)
    return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
    return a + ab * (d1 / (d1 - d3));
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6)
    return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
    return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

/// Triangle of m nearest to p (geometry frame); brute force.
int nearestTriangle(const Mesh& m, const Eigen::Vector3d& p)
{
  int best = -1;
  double bestD = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
  {
    const Eigen::Vector3i& f = m.triangles[t];
    const double d =
      (closestOnTriangle(p, m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]) - p)
        .squaredNorm();
    if (d < bestD)
    {
      bestD = d;
      best = static_cast<int>(t);
    }
  }
  return best;
}

/// Whether the solid of `inner` (at Ti) lies inside the closed mesh of `outer` (at To), judged by
/// one vertex; meaningful only when their surfaces do not intersect.
bool containedIn(
  const Shape& inner, const Eigen::Isometry3d& Ti, const Shape& outer, const Eigen::Isometry3d& To)
{
  if (!outer.closed || inner.mesh.vertices.empty())
    return false;
  const Eigen::Vector3d p = To.inverse() * (Ti * inner.mesh.vertices.front());
  // A point outside the closed mesh's bounds is outside it; only points within need the count.
  return outer.bounds.contains(p) &&
    (outer.inside ? outer.inside->inside(outer.mesh, p) : insideMesh(outer.mesh, p));
}

struct Raw
{
  double d = std::numeric_limits<double>::infinity();
  Eigen::Vector3d pa = Eigen::Vector3d::Zero(), pb = Eigen::Vector3d::Zero();
  int triB = -1;
  bool beyond = false; // mesh-mesh beyond upTo: d is that bound, no points
};

/// Distance between shape a at Ta and shape b at Tb (world poses of the geometry frames); a
/// mesh-mesh pair exactly only up to `upTo` (DistanceRequest::exactUpTo).
Raw pairDistance(const Shape& a, const Eigen::Isometry3d& Ta, const Shape& b,
  const Eigen::Isometry3d& Tb, double upTo = std::numeric_limits<double>::infinity())
{
  Raw r;
  if (a.primitive && b.primitive)
  {
    // Geometry + transform queries, not fcl::CollisionObject: constructing one recomputes the
    // geometry's local AABB every time (a third of a path plan's collision time).
    const auto* ga = a.native.get();
    const auto* gb = b.native.get();
    // Unsigned GJK first: libccd's EPA (used for signed distances) can trip an assertion inside
    // Debian's FCL 0.7 on penetrating convex pairs and abort the process. Only when the shapes
    // overlap is the penetration depth asked for, from FCL's own GJK/EPA solver (GST_INDEP).
    fcl::DistanceRequestd req(true, false);
    // libccd's GJK stops early at the default 1e-6 (errors of ~1e-4 m on a 482-vertex hull).
    req.distance_tolerance = 1e-9;
    fcl::DistanceResultd res;
    fcl::distance(ga, Ta, gb, Tb, req, res);
    if (!(res.min_distance > 0.0))
    {
      // Overlapping: the depth and contact point from a collision query (libccd's MPR).
      fcl::CollisionRequestd creq(1, true);
      fcl::CollisionResultd cres;
      fcl::collide(ga, Ta, gb, Tb, creq, cres);
      if (cres.numContacts() > 0)
      {
        const fcl::Contactd& c = cres.getContact(0);
        const double depth = std::max(c.penetration_depth, 1e-12);
        r.d = -depth;
        // FCL's contact normal points from a to b; the deepest points lie half a depth either side.
        r.pa = c.pos + 0.5 * depth * c.normal;
        r.pb = c.pos - 0.5 * depth * c.normal;
      }
      else
      {
        r.d = -1e-12; // touching: never report a gap
        r.pa = res.nearest_points[0];
        r.pb = res.nearest_points[1];
      }
      return r;
    }
    r.d = res.min_distance;
    r.pa = res.nearest_points[0];
    r.pb = res.nearest_points[1];
    return r;
  }
  fcl::DistanceRequestd req(true, false);
  // FCL's traversal starts from the result's distance and drops volume pairs beyond it; a result
  // never updated (no primitive pair nearer than upTo) keeps no objects.
  fcl::DistanceResultd res(std::isinf(upTo) ? std::numeric_limits<double>::max() : upTo);
  fcl::distance(a.bvh->get(), Ta, b.bvh->get(), Tb, req, res);
  r.beyond = res.o1 == nullptr;
  r.d = std::max(0.0, res.min_distance);
  r.pa = res.nearest_points[0];
  r.pb = res.nearest_points[1];
  r.triB = static_cast<int>(res.b2);
  if (r.d > 0.0 && (containedIn(a, Ta, b, Tb) || containedIn(b, Tb, a, Ta)))
    r.d = -r.d;
  return r;
}

/// The geometry collide() takes: the FCL shape, or the mesh's BVH (built if it is not yet).
const fcl::CollisionGeometryd* collisionGeometry(const Shape& s)
{
  return s.native && !s.convexMesh ? s.native.get() : s.bvh->get();
}

bool pairCollides(const Shape& a, const Eigen::Isometry3d& Ta, const Shape& b,
  const Eigen::Isometry3d& Tb, bool containment)
{
  fcl::CollisionRequestd req;
  fcl::CollisionResultd res;
  fcl::collide(collisionGeometry(a), Ta, collisionGeometry(b), Tb, req, res);
  if (res.isCollision())
    return true;
  // Two convex shapes cannot contain one another without GJK seeing it; meshes can.
  if (containment && !(a.primitive && !a.convexMesh && b.primitive && !b.convexMesh))
    return containedIn(a, Ta, b, Tb) || containedIn(b, Tb, a, Ta);
  return false;
}

/// Outward normal of b's surface at the nearest point (world), per the header's rule.
Eigen::Vector3d surfaceNormal(const Shape& b, const Eigen::Isometry3d& Tb, const Raw& r)
{
  if (r.triB >= 0 && r.triB < static_cast<int>(b.mesh.triangles.size()))
    return Tb.linear() * triangleNormal(b.mesh, r.triB);
  const Eigen::Vector3d diff = r.pa - r.pb;
  const double len = diff.norm();
  if (len > 1e-9)
    return r.d >= 0.0 ? Eigen::Vector3d(diff / len) : Eigen::Vector3d(-diff / len);
  const int t = nearestTriangle(b.mesh, Tb.inverse() * r.pb);
  return t >= 0 ? Eigen::Vector3d(Tb.linear() * triangleNormal(b.mesh, t))
                : Eigen::Vector3d::Zero();
}

struct Obstacle
{
  std::string name;
  Shape shape;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity(); // owner frame in the world
};

/// Boxes around patches of the object's triangles (geometry/PatchBoxes.h), built on first use
/// and shared by the model's copies (std::call_once, as LazyBvh).
class LazySurfaceCover
{
public:
  static constexpr int kPatchTriangles = 64;

  explicit LazySurfaceCover(std::shared_ptr<const Mesh> mesh)
    : mesh_(std::move(mesh))
  {
  }
  const std::vector<Shape>& boxes() const
  {
    std::call_once(once_, [this] { build(); });
    return boxes_;
  }
  /// True for the first caller only (CollisionModel::prebuildDistanceGeometry, as LazyBvh).
  bool claim() const
  {
    return !queued_.exchange(true);
  }

private:
  void build() const
  {
    PatchLimits limits;
    limits.maxTriangles = kPatchTriangles;
    for (const PatchBox& b : patchBoxes(*mesh_, limits))
    {
      Geometry g;
      g.kind = Geometry::Kind::Box;
      g.size = 2.0 * b.halfExtents;
      g.origin = b.pose;
      boxes_.push_back(geometryShape(g, "object surface patch"));
    }
    mesh_.reset();
  }
  mutable std::shared_ptr<const Mesh> mesh_;
  mutable std::once_flag once_;
  mutable std::vector<Shape> boxes_;
  mutable std::atomic<bool> queued_{ false };
};

struct ObjectShapes
{
  Shape mesh;
  std::vector<Shape> pieces;
  bool piecesEncloseMesh = false;
  std::shared_ptr<const LazySurfaceCover> cover; ///< null for a small mesh
};

} // namespace

struct CollisionModel::Impl
{
  std::shared_ptr<const RobotModel> robot;
  /// Built once per robot and shared by copies.
  std::shared_ptr<const std::vector<std::vector<Shape>>> links;
  std::vector<Obstacle> obstacles;
  std::shared_ptr<const ObjectShapes> object; ///< null: no object
  Eigen::Isometry3d objectPose = Eigen::Isometry3d::Identity();
  std::set<std::pair<int, int>> allowed;
  mutable std::mutex backgroundMutex;
  mutable BackgroundBuilds background;

  Impl() = default;
  Impl(const Impl& o)
    : robot(o.robot)
    , links(o.links)
    , obstacles(o.obstacles)
    , object(o.object)
    , objectPose(o.objectPose)
    , allowed(o.allowed)
  {
  }

  const std::vector<Shape>& shapes(int link) const
  {
    return (*links)[link];
  }

  void checkLink(int link, const char* fn) const
  {
    if (link < 0 || link >= static_cast<int>(links->size()))
      throw InvalidArgument(std::string("CollisionModel::") + fn + ": link index " +
        std::to_string(link) + " out of range");
  }

  void checkPoses(const LinkPoses& poses, const char* fn) const
  {
    if (poses.size() != links->size())
      throw InvalidArgument(std::string("CollisionModel::") + fn + ": " +
        std::to_string(poses.size()) + " link poses for " + std::to_string(links->size()) +
        " links");
  }

  /// Smallest distance from the link to a set of shapes sharing one owner pose.
  DistanceResult distanceTo(const LinkPoses& poses, int link,
    const std::vector<const Shape*>& targets, const Eigen::Isometry3d& ownerPose, bool pieces,
    double upTo = std::numeric_limits<double>::infinity()) const
  {
    DistanceResult best;
    const std::vector<Shape>& own = shapes(link);
    for (std::size_t g = 0; g < own.size(); ++g)
    {
      const Shape& ls = own[g];
      const Eigen::Isometry3d Ta = poses[link] * ls.local;
      for (std::size_t k = 0; k < targets.size(); ++k)
      {
        const Shape& ts = *targets[k];
        const Eigen::Isometry3d Tb = ownerPose * ts.local;
        const Raw r = pairDistance(ls, Ta, ts, Tb, upTo);
        if (r.d < best.distance)
          take(best, r, ts, Tb, static_cast<int>(g), pieces ? static_cast<int>(k) : -1);
      }
    }
    return best;
  }

  static void take(DistanceResult& best, const Raw& r, const Shape& target,
    const Eigen::Isometry3d& Tb, int geometry, int piece)
  {
    best = DistanceResult();
    best.distance = r.d;
    best.linkGeometry = geometry;
    best.objectPiece = piece;
    best.beyond = r.beyond;
    if (r.beyond)
      return;
    best.pointOnLink = r.pa;
    best.pointOnObject = r.pb;
    best.objectNormal = surfaceNormal(target, Tb, r);
    best.objectTriangle = r.triB;
  }

  /// distanceTo the object's mesh, for an object whose convex pieces enclose its mesh: a
  /// geometry's distance to the pieces bounds its distance to the mesh from below, so the
  /// geometries are measured on the mesh in the order of their bounds and, once a bound exceeds
  /// the nearest mesh distance found, the rest are skipped. The same answer (the first geometry on
  /// a tie) with fewer mesh queries, which cost ten times the pieces' on a scanned object.
  DistanceResult meshDistanceBounded(const LinkPoses& poses, int link, double upTo) const
  {
    const std::vector<Shape>& own = shapes(link);
    const Shape& mesh = object->mesh;
    const Eigen::Isometry3d Tm = objectPose * mesh.local;
    std::vector<std::pair<double, int>> bounds;
    for (std::size_t g = 0; g < own.size(); ++g)
    {
      const Eigen::Isometry3d Ta = poses[link] * own[g].local;
      double bound = std::numeric_limits<double>::infinity();
      for (const Shape& piece : object->pieces)
        bound = std::min(bound, pairDistance(own[g], Ta, piece, objectPose * piece.local).d);
      bounds.emplace_back(
        std::isnan(bound) ? -std::numeric_limits<double>::infinity() : bound, static_cast<int>(g));
    }
    std::sort(bounds.begin(), bounds.end());
    constexpr double kHullSlack = 1e-9; // m: a hull's facets may pass this close inside its points
    DistanceResult best;
    for (const auto& [bound, g] : bounds)
    {
      if (bound - kHullSlack > best.distance)
        break;
      // Exactly only up to the nearest found: a farther geometry comes back beyond it, unused.
      const Raw r =
        pairDistance(own[g], poses[link] * own[g].local, mesh, Tm, std::min(upTo, best.distance));
      if (r.d < best.distance || (r.d == best.distance && !r.beyond && g < best.linkGeometry))
        take(best, r, mesh, Tm, g, -1);
    }
    return best;
  }

  /// linkObjectSurfaceBound: the (geometry, patch box) pairs in the order of their enclosing
  /// spheres' distance, measured until a sphere bound reaches the nearest box distance found; a
  /// search stopped early returns the smaller of what it found and the next sphere bound, which
  /// bounds every pair not measured.
  double surfaceBound(const LinkPoses& poses, int link, double enough) const
  {
    constexpr double kGjkSlack = 1e-9; // m: GJK stops this close above the true distance
    const std::vector<Shape>& boxes = object->cover->boxes();
    const std::vector<Shape>& own = shapes(link);
    const Eigen::Isometry3d toObject = objectPose.inverse();
    std::vector<Eigen::Isometry3d> Ta(own.size());
    std::vector<std::tuple<double, int, int>> order; // sphere bound, geometry, box
    for (std::size_t g = 0; g < own.size(); ++g)
    {
      Ta[g] = poses[link] * own[g].local;
      const Eigen::Vector3d c = toObject * (Ta[g] * own[g].sphereCentre);
      for (int b = 0; b < static_cast<int>(boxes.size()); ++b)
        order.emplace_back(
          (c - boxes[b].local.translation()).norm() - own[g].sphereRadius - boxes[b].sphereRadius,
          static_cast<int>(g), b);
    }
    // A heap, not a sort: a query usually measures a few of the hundreds of pairs.
    const auto later = [](const auto& x, const auto& y) { return x > y; };
    std::make_heap(order.begin(), order.end(), later);
    double best = std::numeric_limits<double>::infinity();
    while (!order.empty())
    {
      std::pop_heap(order.begin(), order.end(), later);
      const auto [lower, g, b] = order.back();
      order.pop_back();
      if (lower >= best)
        break;
      best = std::min(best, pairDistance(own[g], Ta[g], boxes[b], objectPose * boxes[b].local).d);
      if (best - kGjkSlack <= enough)
        return std::min(best, order.empty() ? best : std::get<0>(order.front())) - kGjkSlack;
    }
    return best - kGjkSlack;
  }

  /// Whether any geometry of the link touches `other` (owner pose `To`).
  bool linkVsShape(
    const LinkPoses& poses, int link, const Shape& other, const Eigen::Isometry3d& To) const
  {
    for (const Shape& ls : shapes(link))
      if (pairCollides(ls, poses[link] * ls.local, other, To * other.local, true))
        return true;
    return false;
  }

  bool linkVsLink(const LinkPoses& poses, int a, int b) const
  {
    for (const Shape& sb : shapes(b))
      if (linkVsShape(poses, a, sb, poses[b]))
        return true;
    return false;
  }

  bool linkVsObject(const LinkPoses& poses, int link) const
  {
    return object && linkVsShape(poses, link, object->mesh, objectPose);
  }
};

CollisionModel::CollisionModel(std::shared_ptr<const RobotModel> robot)
  : impl_(std::make_unique<Impl>())
{
  if (!robot)
    throw InvalidArgument("CollisionModel: null robot model");
  impl_->robot = std::move(robot);
  const auto& links = impl_->robot->links();
  auto shapes = std::make_shared<std::vector<std::vector<Shape>>>(links.size());
  for (std::size_t l = 0; l < links.size(); ++l)
    for (std::size_t g = 0; g < links[l].collisions.size(); ++g)
      (*shapes)[l].push_back(geometryShape(
        links[l].collisions[g], "link '" + links[l].name + "' collision " + std::to_string(g)));
  impl_->links = std::move(shapes);
}

CollisionModel::~CollisionModel() = default;
CollisionModel::CollisionModel(const CollisionModel& other)
  : impl_(std::make_unique<Impl>(*other.impl_))
{
}
CollisionModel& CollisionModel::operator=(const CollisionModel& other)
{
  if (this != &other)
    impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
CollisionModel::CollisionModel(CollisionModel&&) noexcept = default;
CollisionModel& CollisionModel::operator=(CollisionModel&&) noexcept = default;

const RobotModel& CollisionModel::robot() const
{
  return *impl_->robot;
}

int CollisionModel::linkCount() const
{
  return static_cast<int>(impl_->links->size());
}

bool CollisionModel::linkHasGeometry(int link) const
{
  impl_->checkLink(link, "linkHasGeometry");
  return !impl_->shapes(link).empty();
}

int CollisionModel::addObstacle(
  const std::string& name, const Mesh& mesh, const Eigen::Isometry3d& pose)
{
  if (!pose.matrix().allFinite())
    throw InvalidArgument("CollisionModel::addObstacle: non-finite pose");
  impl_->obstacles.push_back({ name, meshShape(mesh, "obstacle '" + name + "'"), pose });
  return static_cast<int>(impl_->obstacles.size()) - 1;
}

int CollisionModel::addObstacle(
  const std::string& name, const Geometry& shape, const Eigen::Isometry3d& pose)
{
  if (!pose.matrix().allFinite() || !shape.origin.matrix().allFinite())
    throw InvalidArgument("CollisionModel::addObstacle: non-finite pose");
  impl_->obstacles.push_back({ name, geometryShape(shape, "obstacle '" + name + "'"), pose });
  return static_cast<int>(impl_->obstacles.size()) - 1;
}

void CollisionModel::setObstaclePose(int obstacle, const Eigen::Isometry3d& pose)
{
  if (obstacle < 0 || obstacle >= obstacleCount())
    throw InvalidArgument("CollisionModel::setObstaclePose: obstacle index out of range");
  if (!pose.matrix().allFinite())
    throw InvalidArgument("CollisionModel::setObstaclePose: non-finite pose");
  impl_->obstacles[obstacle].pose = pose;
}

int CollisionModel::obstacleCount() const
{
  return static_cast<int>(impl_->obstacles.size());
}

const std::string& CollisionModel::obstacleName(int obstacle) const
{
  if (obstacle < 0 || obstacle >= obstacleCount())
    throw InvalidArgument("CollisionModel::obstacleName: obstacle index out of range");
  return impl_->obstacles[obstacle].name;
}

void CollisionModel::clearObstacles()
{
  impl_->obstacles.clear();
}

void CollisionModel::setObject(const Mesh& mesh, const std::vector<Mesh>& convexPieces,
  const Eigen::Isometry3d& pose, bool piecesEncloseMesh)
{
  if (!pose.matrix().allFinite())
    throw InvalidArgument("CollisionModel::setObject: non-finite pose");
  auto object = std::make_shared<ObjectShapes>();
  object->mesh = meshShape(mesh, "object mesh", true);
  for (std::size_t i = 0; i < convexPieces.size(); ++i)
    object->pieces.push_back(
      convexShape(convexPieces[i], "object convex piece " + std::to_string(i)));
  object->piecesEncloseMesh = piecesEncloseMesh && !object->pieces.empty();
  if (static_cast<int>(mesh.triangles.size()) > kSurfaceCoverMinTriangles)
    object->cover = std::make_shared<const LazySurfaceCover>(std::make_shared<const Mesh>(mesh));
  impl_->object = std::move(object);
  impl_->objectPose = pose;
}

void CollisionModel::setObjectPose(const Eigen::Isometry3d& pose)
{
  if (!impl_->object)
    throw InvalidArgument("CollisionModel::setObjectPose: the model has no object");
  if (!pose.matrix().allFinite())
    throw InvalidArgument("CollisionModel::setObjectPose: non-finite pose");
  impl_->objectPose = pose;
}

bool CollisionModel::hasObject() const
{
  return impl_->object != nullptr;
}

int CollisionModel::objectPieceCount() const
{
  return impl_->object ? static_cast<int>(impl_->object->pieces.size()) : 0;
}

bool CollisionModel::objectPiecesEncloseMesh() const
{
  return impl_->object && impl_->object->piecesEncloseMesh;
}

bool CollisionModel::objectHasSurfaceCover() const
{
  return impl_->object && impl_->object->cover;
}

double CollisionModel::linkObjectSurfaceBound(const LinkPoses& poses, int link, double enough) const
{
  impl_->checkLink(link, "linkObjectSurfaceBound");
  impl_->checkPoses(poses, "linkObjectSurfaceBound");
  if (!objectHasSurfaceCover())
    return std::numeric_limits<double>::infinity();
  return impl_->surfaceBound(poses, link, enough);
}

void CollisionModel::clearObject()
{
  impl_->object.reset();
}

void CollisionModel::prebuildDistanceGeometry(const std::vector<int>& links) const
{
  std::vector<std::function<void()>> todo;
  for (int l : links)
    impl_->checkLink(l, "prebuildDistanceGeometry");
  // The object first (the palm poses' collision checks need it before the fingers close); each
  // BVH queued by one prebuild only, so that a copy's or a second call's do not compete.
  auto add = [&todo](const std::shared_ptr<const LazyBvh>& b)
  {
    if (b && !b->ready() && b->claim())
      todo.push_back([b] { b->get(); });
  };
  if (impl_->object)
    add(impl_->object->mesh.bvh);
  // Then its surface cover (the fingers' first exact phase needs it).
  if (impl_->object && impl_->object->cover && impl_->object->cover->claim())
    todo.push_back([c = impl_->object->cover] { c->boxes(); });
  for (int l : links)
    for (const Shape& s : impl_->shapes(l))
      add(s.bvh);
  if (todo.empty())
    return;
  std::lock_guard<std::mutex> lock(impl_->backgroundMutex);
  auto& tasks = impl_->background.tasks;
  tasks.erase(std::remove_if(tasks.begin(), tasks.end(),
                [](const std::future<void>& f)
                { return f.wait_for(std::chrono::seconds(0)) == std::future_status::ready; }),
    tasks.end());
  try
  {
    tasks.push_back(std::async(std::launch::async,
      [todo]
      {
        for (const std::function<void()>& build : todo)
          build();
      }));
  }
  catch (const std::system_error&)
  {
    // No thread to be had: the queries build what they need themselves.
  }
}

DistanceResult CollisionModel::linkObjectDistance(
  const LinkPoses& poses, int link, const DistanceRequest& request) const
{
  impl_->checkLink(link, "linkObjectDistance");
  impl_->checkPoses(poses, "linkObjectDistance");
  if (!impl_->object)
    return {};
  const bool pieces = request.useConvexPieces && !impl_->object->pieces.empty();
  if (!pieces && impl_->object->piecesEncloseMesh && impl_->shapes(link).size() > 1)
    return impl_->meshDistanceBounded(poses, link, request.exactUpTo);
  std::vector<const Shape*> targets;
  if (pieces)
    for (const Shape& s : impl_->object->pieces)
      targets.push_back(&s);
  else
    targets.push_back(&impl_->object->mesh);
  return impl_->distanceTo(poses, link, targets, impl_->objectPose, pieces,
    pieces ? std::numeric_limits<double>::infinity() : request.exactUpTo);
}

bool CollisionModel::linkCollidesObject(const LinkPoses& poses, int link) const
{
  impl_->checkLink(link, "linkCollidesObject");
  impl_->checkPoses(poses, "linkCollidesObject");
  return impl_->linkVsObject(poses, link);
}

DistanceResult CollisionModel::linkObstacleDistance(
  const LinkPoses& poses, int link, int obstacle) const
{
  impl_->checkLink(link, "linkObstacleDistance");
  impl_->checkPoses(poses, "linkObstacleDistance");
  if (obstacle < 0 || obstacle >= obstacleCount())
    throw InvalidArgument("CollisionModel::linkObstacleDistance: obstacle index out of range");
  const Obstacle& o = impl_->obstacles[obstacle];
  return impl_->distanceTo(poses, link, { &o.shape }, o.pose, false);
}

bool CollisionModel::linksCollide(const LinkPoses& poses, int a, int b) const
{
  impl_->checkLink(a, "linksCollide");
  impl_->checkLink(b, "linksCollide");
  impl_->checkPoses(poses, "linksCollide");
  if (a == b)
    return false;
  return impl_->linkVsLink(poses, a, b);
}

void CollisionModel::setAllowedPairs(const std::vector<std::pair<int, int>>& pairs)
{
  std::set<std::pair<int, int>> next;
  for (const auto& [a, b] : pairs)
  {
    impl_->checkLink(a, "setAllowedPairs");
    impl_->checkLink(b, "setAllowedPairs");
    next.emplace(std::min(a, b), std::max(a, b));
  }
  impl_->allowed = std::move(next);
}

void CollisionModel::allowPair(int a, int b)
{
  impl_->checkLink(a, "allowPair");
  impl_->checkLink(b, "allowPair");
  impl_->allowed.emplace(std::min(a, b), std::max(a, b));
}

bool CollisionModel::isAllowed(int a, int b) const
{
  return impl_->allowed.count({ std::min(a, b), std::max(a, b) }) > 0;
}

CollisionReport CollisionModel::checkRobot(
  const LinkPoses& poses, const CollisionCheckRequest& request) const
{
  impl_->checkPoses(poses, "checkRobot");
  CollisionReport report;
  const auto& links = impl_->robot->links();
  const int nl = static_cast<int>(links.size());
  auto hit = [&](const std::string& a, const std::string& b)
  {
    report.inCollision = true;
    report.pairs.emplace_back(a, b);
    return request.stopAtFirst;
  };
  if (request.self)
    for (int a = 0; a < nl; ++a)
      for (int b = a + 1; b < nl; ++b)
      {
        if (impl_->shapes(a).empty() || impl_->shapes(b).empty() || isAllowed(a, b))
          continue;
        if (impl_->linkVsLink(poses, a, b) && hit(links[a].name, links[b].name))
          return report;
      }
  if (request.environment)
    for (int l = 0; l < nl; ++l)
      for (const Obstacle& o : impl_->obstacles)
        if (!impl_->shapes(l).empty() && impl_->linkVsShape(poses, l, o.shape, o.pose) &&
          hit(links[l].name, o.name))
          return report;
  if (request.object && impl_->object)
  {
    std::set<int> excluded(request.objectExcludedLinks.begin(), request.objectExcludedLinks.end());
    for (int l = 0; l < nl; ++l)
      if (!excluded.count(l) && !impl_->shapes(l).empty() && impl_->linkVsObject(poses, l) &&
        hit(links[l].name, "object"))
        return report;
  }
  return report;
}

} // namespace graspbox
