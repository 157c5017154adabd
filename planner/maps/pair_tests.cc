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
  cone_ = PolarCone();
  model.CutGenerators(cone_, lo);
  model.CutGenerators(cone_, hi);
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
