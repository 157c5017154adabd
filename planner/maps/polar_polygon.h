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

/// The polar cone {y : y.g <= 0 for every g} of the unit friction edges of a pair of
/// contacts, as a spherical convex polygon (its extreme rays in cyclic order), built
/// once per pair so that W(C) membership (docs/model.md section 4) on the pair takes a few
/// dot products.
///
/// It is a filter in front of PolarCone, not a replacement: it decides only where q
/// lies at least kCertainDistance from the cone boundary, so that both agree there,
/// and answers kUnsure otherwise.
class PolarPolygon {
 public:
  static constexpr int kMaxGenerators = 4;
  static constexpr int kMaxVertices = kMaxGenerators;  // one per generator plane

  /// The polygon of `unit_generators` (at most kMaxGenerators), or nullopt when it is
  /// not a well-conditioned polygon (a full-dimensional pointed cone): use PolarCone.
  static std::optional<PolarPolygon> Make(std::span<const Vec3> unit_generators);

  /// Whether `q` lies in the cone of the generators: kIn or kOut when q is at least
  /// kCertainDistance inside or outside.
  Verdict Contains(const Vec3& q) const {
    // q is in the cone exactly when q . r <= 0 for every extreme ray r of the polar.
    double most = Dot(q, vertex_[0]);
    for (int i = 1; i < count_; ++i) most = std::max(most, Dot(q, vertex_[i]));
    if (most <= -kCertainDistance) return Verdict::kIn;
    if (most >= kCertainDistance) return Verdict::kOut;
    return Verdict::kUnsure;
  }

  /// The distance from q to the cone's boundary (uN) that Contains needs to decide.
  static constexpr double kCertainDistance = 1e-6;

 private:
  std::array<Vec3, kMaxVertices> vertex_{};  // unit rays in cyclic order; count_ used
  int count_ = 0;
};

}  // namespace microdex::internal
