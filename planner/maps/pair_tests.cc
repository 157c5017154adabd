#include "planner/maps/pair_tests.h"

#include <algorithm>
#include <array>

namespace microdex::internal {
namespace {

std::optional<PolarPolygon> PolygonOf(std::span<const Vec3> first, std::span<const Vec3> second) {
  std::array<Vec3, PolarPolygon::kMaxGenerators> all{};
  std::copy(first.begin(), first.end(), all.begin());
  std::copy(second.begin(), second.end(), all.begin() + first.size());
  return PolarPolygon::Make(std::span<const Vec3>(all.data(), first.size() + second.size()));
}

}  // namespace

void StrictPairTest::Reset(const GraspModel& model, int lo, int hi) {
  model_ = &model;
  lo_ = lo;
  hi_ = hi;
  polygon_ = PolygonOf(model.UnitGenerators(lo), model.UnitGenerators(hi));
  exact_.reset();
}

bool StrictPairTest::SpansWith(int c, PolarPolygon::Scratch& scratch) {
  if (polygon_) {
    const Verdict verdict = polygon_->StrictWith(model_->UnitGenerators(c), scratch);
    if (verdict != Verdict::kUnsure) return verdict == Verdict::kIn;
  }
  if (!exact_) {
    exact_ = std::make_unique<PolarCone>();
    model_->CutGenerators(*exact_, lo_);
    model_->CutGenerators(*exact_, hi_);
  }
  return exact_->IsZeroWith(model_->UnitGenerators(c));
}

void EdgePairTest::Reset(const GraspModel& model, int lo, int hi) {
  model_ = &model;
  lo_ = lo;
  hi_ = hi;
  polygon_ = PolygonOf(model.UnitEdges(lo), model.UnitEdges(hi));
  exact_.reset();
}

bool EdgePairTest::ExactContains(const Vec3& q) {
  if (!exact_) {
    exact_ = std::make_unique<PolarCone>();
    model_->CutEdges(*exact_, lo_);
    model_->CutEdges(*exact_, hi_);
  }
  return exact_->ConeContains(q);
}

}  // namespace microdex::internal
