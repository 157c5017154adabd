#include "planner/contact/grasp_model.h"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace microdex {
namespace {

// Relative slack on the finger-overlap test, so that discs exactly 2r + gap apart
// (common on straight edges) are decided the same way despite round-off.
constexpr double kClearanceSlack = 1e-9;

constexpr int kMaxContacts = PolarCone::kMaxCuts / 3;

void CheckSetSize(std::span<const int> set) {
  if (set.empty() || static_cast<int>(set.size()) > kMaxContacts) {
    throw std::invalid_argument("a contact set needs 1 to " + std::to_string(kMaxContacts) +
                                " contacts, got " + std::to_string(set.size()));
  }
}

}  // namespace

Vec3 WrenchOf(Vec2 f_uN, Vec2 p_um, double lc_um) {
  return {f_uN.x, f_uN.y, Cross(p_um, f_uN) / lc_um};
}

GraspModel::GraspModel(std::shared_ptr<const SampledContour> sampled, const ModelParams& params)
    : sampled_(std::move(sampled)), params_(params) {
  ValidateParams(params_);
  const double lc = sampled_->contour().characteristic_length_um();
  // docs/model.md section 4: e+- = v +- mu t with v = -n the inward normal; u = f_po n.
  wrenches_.reserve(sampled_->size());
  units_.reserve(sampled_->size());
  for (const Sample& s : sampled_->samples()) {
    const Vec2 v = -s.normal;
    ContactWrenches w;
    w.edge_plus = WrenchOf(v + params_.mu * s.tangent, s.point_um, lc);
    w.edge_minus = WrenchOf(v - params_.mu * s.tangent, s.point_um, lc);
    w.pull_off = WrenchOf(params_.pull_off_uN * s.normal, s.point_um, lc);
    wrenches_.push_back(w);
    units_.push_back({Normalized(w.edge_plus), Normalized(w.edge_minus), Normalized(w.pull_off)});
  }
  unit_count_ = sticky() ? 3 : 2;
  // Torques of the external and substrate wrenches are given in uN um.
  w_ext_ = {params_.w_ext.x, params_.w_ext.y, params_.w_ext.z / lc};
  w_sub_ = {params_.w_sub.x, params_.w_sub.y, params_.w_sub.z / lc};
  const double clear = 2 * params_.radius_um + params_.gap_um;
  min_clear_sq_um2_ = clear * clear * (1 - kClearanceSlack);
}

bool GraspModel::DiscsClear(int a, int b) const {
  const Vec2 d = sampled_->sample(a).centre_um - sampled_->sample(b).centre_um;
  return Dot(d, d) >= min_clear_sq_um2_;
}

bool GraspModel::IsAdmissibleSet(std::span<const int> set) const {
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (set[i] < 0 || set[i] >= samples() || !sampled_->sample(set[i]).admissible) return false;
    for (std::size_t j = 0; j < i; ++j) {
      if (set[i] == set[j] || !DiscsClear(set[i], set[j])) return false;
    }
  }
  return true;
}

void GraspModel::CutGenerators(PolarCone& cone, int j) const {
  for (const Vec3& unit : UnitGenerators(j)) cone.CutUnit(unit);
}

void GraspModel::CutEdges(PolarCone& cone, int j) const {
  for (const Vec3& unit : UnitEdges(j)) cone.CutUnit(unit);
}

Vec3 GraspModel::PullOffSum(std::span<const int> set) const {
  Vec3 sum;
  for (int j : set) sum = sum + wrenches_[j].pull_off;
  return sum;
}

bool GraspModel::InW(std::span<const int> set, const Vec3& q) const {
  // docs/model.md section 4: K_j = u_j + cone(e+, e-), so W(C) = sum u_j + cone(edges).
  PolarCone cone;
  for (int j : set) CutEdges(cone, j);
  return cone.ConeContains(q - PullOffSum(set));
}

bool GraspModel::InM(std::span<const int> set) const {
  CheckSetSize(set);
  if (!IsAdmissibleSet(set)) return false;
  PolarCone cone;  // docs/model.md section 5: the strict test
  for (int j : set) CutGenerators(cone, j);
  if (!cone.IsZero()) return false;
  if (params_.min_margin > 0 && Margin(set) < params_.min_margin) return false;
  return w_ext_ == Vec3{} || InW(set, -w_ext_);
}

bool GraspModel::InD(std::span<const int> set, int removed) const {
  CheckSetSize(set);
  if (removed < 0 || removed >= static_cast<int>(set.size())) {
    throw std::invalid_argument("removed member " + std::to_string(removed) +
                                " is outside a set of " + std::to_string(set.size()));
  }
  if (set.size() < 2 || !InM(set)) return false;
  std::array<int, kMaxContacts> rest{};
  int count = 0;
  for (int i = 0; i < static_cast<int>(set.size()); ++i) {
    if (i != removed) rest[count++] = set[i];
  }
  const std::span<const int> remaining(rest.data(), count);
  if (!InM(remaining)) return false;
  // docs/model.md section 5, D_k (eq. 9): the rest resists -w_ext - w_po,i.
  const Vec3 q = -w_ext_ - wrenches_[set[removed]].pull_off;
  if (params_.adhesion == AdhesionMode::kNominal) return InW(remaining, q);
  PolarCone edges;  // worst case: the remaining fingers hold by friction alone
  for (int j : remaining) CutEdges(edges, j);
  return edges.ConeContains(q);
}

bool GraspModel::InI(std::span<const int> set) const {
  return InM(set) && (w_ext_ + w_sub_ == Vec3{} || InW(set, -w_ext_ - w_sub_));
}

double GraspModel::Margin(std::span<const int> set) const {
  CheckSetSize(set);
  std::array<Vec3, PolarCone::kMaxCuts> unit{};
  int count = 0;
  for (int j : set) {
    for (const Vec3& u : UnitGenerators(j)) unit[count++] = u;
  }
  return HullMargin(std::span<const Vec3>(unit.data(), count));
}

}  // namespace microdex
