#pragma once

#include <memory>
#include <optional>

#include "planner/contact/grasp_model.h"
#include "planner/contact/polar_cone.h"
#include "planner/maps/polar_polygon.h"

namespace microdex::internal {

/// The strict test (docs/model.md section 5) of a pair {lo, hi}, lo < hi, plus a third
/// contact c > hi, decided exactly as GraspModel::InM decides the sorted triple: the
/// PolarCone of the pair, cut once, then PolarCone::IsZeroWith G(c).
class StrictPairTest {
 public:
  /// Prepares the pair of `model`, which must outlive the test.
  void Reset(const GraspModel& model, int lo, int hi);
  /// Whether G(lo), G(hi), G(c) positively span the wrench space.
  bool SpansWith(int c) const { return cone_.IsZeroWith(model_->UnitGenerators(c)); }

 private:
  const GraspModel* model_ = nullptr;
  PolarCone cone_;  // cut by G(lo), G(hi)
};

/// The test q in cone(friction edges of {lo, hi}) that W(C) membership reduces to
/// (docs/model.md section 4), decided as GraspModel::InW and InD decide it: by the
/// PolarPolygon filter where it is certain, else by PolarCone::ConeContains.
class EdgePairTest {
 public:
  /// Prepares the pair of `model`, which must outlive the test.
  void Reset(const GraspModel& model, int lo, int hi);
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
