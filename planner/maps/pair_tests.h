#pragma once

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "planner/contact/grasp_model.h"
#include "planner/contact/polar_cone.h"
#include "planner/maps/polar_polygon.h"

namespace microdex::internal {

/// The unit generators G(j) of every sample (e+, e-, then u when sticky), as
/// PolarCone::Cut normalizes them.
class UnitGenerators {
 public:
  explicit UnitGenerators(const GraspModel& model);
  /// G(j): 3 generators with adhesion, else 2.
  std::span<const Vec3> Generators(int j) const { return {all_[j].data(), count_}; }
  /// The friction edges e+, e- of j.
  std::span<const Vec3> Edges(int j) const { return {all_[j].data(), 2}; }

 private:
  std::vector<std::array<Vec3, 3>> all_;
  std::size_t count_ = 2;
};

/// The strict test (MODEL.md section 5) of a pair {lo, hi}, lo < hi, plus a third
/// contact c > hi, decided as GraspModel::InM decides the sorted triple: by the
/// PolarPolygon filter where it is certain, else by PolarCone cut in sorted order.
class StrictPairTest {
 public:
  /// Prepares the pair (not positively spanning by itself) of `model`, which must
  /// outlive the test.
  void Reset(const GraspModel& model, const UnitGenerators& units, int lo, int hi);
  /// Whether G(lo), G(hi), G(c) positively span the wrench space.
  bool SpansWith(int c, PolarPolygon::Scratch& scratch);

 private:
  const GraspModel* model_ = nullptr;
  const UnitGenerators* units_ = nullptr;
  int lo_ = 0, hi_ = 0;
  std::optional<PolarPolygon> polygon_;
  std::unique_ptr<PolarCone> exact_;  // cut by G(lo), G(hi); made on first need
};

/// The test q in cone(friction edges of {lo, hi}) that W(C) membership reduces to
/// (MODEL.md section 4), decided as GraspModel::InW and InD decide it: by the
/// PolarPolygon filter where it is certain, else by PolarCone::ConeContains.
class EdgePairTest {
 public:
  void Reset(const GraspModel& model, const UnitGenerators& units, int lo, int hi);
  /// Whether q is in the cone.
  bool Contains(const Vec3& q) {
    if (polygon_) {
      const Verdict verdict = polygon_->Contains(q);
      if (verdict != Verdict::kUnsure) return verdict == Verdict::kIn;
    }
    return ExactContains(q);
  }

 private:
  bool ExactContains(const Vec3& q);

  const GraspModel* model_ = nullptr;
  int lo_ = 0, hi_ = 0;
  std::optional<PolarPolygon> polygon_;
  std::unique_ptr<PolarCone> exact_;  // cut by the edges of lo, hi; made on first need
};

}  // namespace microdex::internal
