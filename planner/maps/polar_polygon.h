#pragma once

#include <algorithm>
#include <array>
#include <optional>
#include <span>

#include "planner/geometry/vec.h"

namespace microdex::internal {

/// A certified decision of the fast filter, or kUnsure when the set lies too close to
/// a boundary for the filter to know how the exact kernel (PolarCone) decides.
enum class Verdict { kIn, kOut, kUnsure };

/// The polar cone {y : y.g <= 0 for every g} of the unit generators of a pair of
/// contacts, as a spherical convex polygon (its extreme rays in cyclic order and the
/// generator each edge lies on), built once per pair so that the tests of MODEL.md
/// section 5 on a pair plus a third contact take a few dot products.
///
/// It is a filter in front of PolarCone, not a replacement: it decides only where the
/// answer is far from the model's tolerances (a margin of 1e-7 inside, a point of the
/// polar cone 1e-7 deep outside, q kCertainDistance from the cone boundary), so that
/// both agree there, and answers kUnsure otherwise.
class PolarPolygon {
 public:
  static constexpr int kMaxGenerators = 6;
  static constexpr int kMaxVertices = 10;  // one per generator plane, plus 3 cuts

  static constexpr int kMaxProbes = 2 * kMaxGenerators + 1;

  /// A spherical polygon by its rays (not normalized; `norm2` holds their squared
  /// lengths): edge i runs from vertex i to vertex i + 1 on the plane of the unit
  /// `edge_normal[i]`. Entries past `count` are unused.
  struct Ring {
    std::array<Vec3, kMaxVertices> vertex;
    std::array<double, kMaxVertices> norm2;
    std::array<Vec3, kMaxVertices> edge_normal;
    int count = 0;
  };
  /// Working storage of StrictWith, made once per thread and reused.
  struct Scratch {
    std::array<Ring, 2> rings;
  };

  /// The polygon of `unit_generators` (at most kMaxGenerators), or nullopt when it is
  /// not a well-conditioned polygon (a full-dimensional pointed cone): use PolarCone.
  static std::optional<PolarPolygon> Make(std::span<const Vec3> unit_generators);

  /// The strict test of the pair plus `unit_third` (unit generators, at most 3): kIn
  /// when together they positively span R^3 with a margin far above kStrictTolerance.
  Verdict StrictWith(std::span<const Vec3> unit_third, Scratch& scratch) const;

  /// Whether `q` lies in the cone of the generators (the polygon of a pair's friction
  /// edges): kIn or kOut when q is at least kCertainDistance inside or outside.
  Verdict Contains(const Vec3& q) const {
    // q is in the cone exactly when q . r <= 0 for every extreme ray r of the polar.
    double most = Dot(q, ring_.vertex[0]);
    for (int i = 1; i < ring_.count; ++i) most = std::max(most, Dot(q, ring_.vertex[i]));
    if (most <= -kCertainDistance) return Verdict::kIn;
    if (most >= kCertainDistance) return Verdict::kOut;
    return Verdict::kUnsure;
  }

  /// The distance from q to the cone's boundary (uN) that Contains needs to decide.
  static constexpr double kCertainDistance = 1e-6;

 private:
  static Verdict Emptied(const Ring& ring);

  Ring ring_{};
  std::array<Vec3, kMaxGenerators> generators_{};
  int generator_count_ = 0;
  // Unit points of the polygon at least kCertainDepth inside every generator: a
  // third contact that leaves one of them inside its own constraints too is out.
  std::array<Vec3, kMaxProbes> probes_{};
  int probe_count_ = 0;
};

}  // namespace microdex::internal
