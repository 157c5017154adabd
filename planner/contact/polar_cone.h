#pragma once

#include <array>
#include <span>

#include "planner/geometry/vec.h"

namespace microdex {

/// Tolerance of the strict equilibrium test: the grasp margin must exceed it
/// (docs/model.md section 5, tolerances).
inline constexpr double kStrictTolerance = 1e-9;
/// Tolerance of `q in W(C)`: a point of W(C) within this of q in every coordinate.
inline constexpr double kMembershipTolerance = 1e-9;

/// The polar cone P = {y : y.g <= 0 for every generator g} of a set of wrench
/// generators, built by successive cuts. It is the fast kernel of docs/model.md section 5:
/// the generators positively span R^3 (the strict test) exactly when P shrinks to
/// {0}, and a point q lies in cone(generators) exactly when q.r <= 0 for every
/// extreme ray r of P. A cone can be built for a pair of contacts once and then
/// copied and cut by the generators of each third contact.
///
/// Cuts are decided with `kStrictTolerance` on unit vectors, so sets on a boundary
/// are decided as "not spanning" the same way every time.
class PolarCone {
 public:
  /// The largest number of cuts a cone takes (5 contacts of 3 generators).
  static constexpr int kMaxCuts = 15;

  /// The polar of the empty set: all of R^3.
  PolarCone() = default;

  /// Intersects P with {y : y.g <= 0}. `g` need not be normalized; a zero `g` is
  /// ignored.
  void Cut(const Vec3& g) {
    if (!IsZero()) CutUnit(Normalized(g));
  }
  /// Cut for a `unit_g` already normalized as `Normalized` does (or zero, ignored).
  void CutUnit(const Vec3& unit_g);

  /// True when P is {0} up to the tolerance: the generators cut so far positively
  /// span R^3 (the origin is interior to their convex hull).
  bool IsZero() const { return state_ == State::kZero; }
  /// Whether P would be {0} after `CutUnit` of each of `unit_generators` in order
  /// (at most kMaxCutsWith, e.g. the generators of one more contact), decided
  /// exactly as those cuts decide it but without changing or copying P.
  bool IsZeroWith(std::span<const Vec3> unit_generators) const;
  /// The most generators IsZeroWith takes.
  static constexpr int kMaxCutsWith = 3;
  /// The most extreme rays P keeps.
  static constexpr int kMaxRays = kMaxCuts + 3;

  /// True when `q` lies in cone(generators cut so far) up to `kMembershipTolerance`.
  bool ConeContains(const Vec3& q) const;

 private:
  enum class State { kPending, kRays, kZero };
  void BuildFromPending();
  void ClipRays(const Vec3& unit_g);

  // What the tests read comes first, so that they touch few cache lines.
  State state_ = State::kPending;
  int ray_count_ = 0;
  // The extreme rays of P (unit), in cyclic order, when state_ == kRays.
  std::array<Vec3, kMaxRays> rays_{};
  int pending_count_ = 0;
  // Unit generators received before three independent ones were found.
  std::array<Vec3, kMaxCuts> pending_{};
};

/// The grasp margin of a set of unit generators: the radius of the largest
/// origin-centred ball inside their convex hull (Ferrari-Canny extended with
/// adhesion, docs/model.md section 8); zero or negative when the origin is not interior.
/// Exact (facet enumeration), for at most `PolarCone::kMaxCuts` points.
double HullMargin(std::span<const Vec3> unit_generators);

/// The Euclidean distance from `q` to cone(generators) (exact, by enumerating the
/// faces of the cone), for at most `PolarCone::kMaxCuts` generators.
double ConeDistance(std::span<const Vec3> generators, const Vec3& q);

}  // namespace microdex
