#pragma once

#include <array>
#include <memory>
#include <span>
#include <vector>

#include "planner/contact/polar_cone.h"
#include "planner/geometry/sampling.h"
#include "planner/contact/params.h"

namespace microdex {

/// The wrenches of one contact (docs/model.md section 4), in (uN, uN, uN) with torques
/// divided by L_c.
struct ContactWrenches {
  Vec3 edge_plus;   ///< wrench of e+ = v + mu t
  Vec3 edge_minus;  ///< wrench of e- = v - mu t
  Vec3 pull_off;    ///< wrench of u = f_po n (zero for a non-sticky finger)
};

/// The wrench of force `f_uN` applied at `p_um`, torque divided by `lc_um`.
Vec3 WrenchOf(Vec2 f_uN, Vec2 p_um, double lc_um);

/// The contact model of one sampled object under one set of parameters: the
/// predicates M_k, D_k, I_k of docs/model.md section 5 on sets of sample indices, and the
/// grasp margin. Sets are given as distinct sample indices in any order.
class GraspModel {
 public:
  /// @throws std::invalid_argument for bad parameters (see `ValidateParams`).
  GraspModel(std::shared_ptr<const SampledContour> sampled, const ModelParams& params);

  const SampledContour& sampled() const { return *sampled_; }
  const ModelParams& params() const { return params_; }
  int samples() const { return sampled_->size(); }
  bool sticky() const { return params_.pull_off_uN > 0; }
  /// The wrenches of a contact at sample `j`.
  const ContactWrenches& wrenches(int j) const { return wrenches_[j]; }

  /// True when the finger discs at samples `a` and `b` do not overlap:
  /// |c_a - c_b| >= 2 r + gap.
  bool DiscsClear(int a, int b) const;
  /// Geometric admissibility (docs/model.md section 3): every sample admissible, all
  /// distinct, no two discs overlapping.
  bool IsAdmissibleSet(std::span<const int> set) const;

  /// The unit generators G(j) of a contact at `j`, normalized once as
  /// PolarCone::Cut would: e+, e-, and u when sticky.
  std::span<const Vec3> UnitGenerators(int j) const { return {units_[j].data(), unit_count_}; }
  /// The unit friction edges e+, e- of `j`.
  std::span<const Vec3> UnitEdges(int j) const { return {units_[j].data(), 2}; }
  /// Cuts `cone` by the unit generators G(j) of a contact at `j` (e+, e-, and u
  /// when sticky): the strict test.
  void CutGenerators(PolarCone& cone, int j) const;
  /// Cuts `cone` by the friction edges e+, e- of `j` only: for W(C) membership.
  void CutEdges(PolarCone& cone, int j) const;
  /// The sum of the pull-off wrenches of `set` (the apex of W(set)).
  Vec3 PullOffSum(std::span<const int> set) const;

  /// M_k: admissible, strict test, margin at least `min_margin`, and -w_ext in W(C).
  bool InM(std::span<const int> set) const;
  /// D_k for removing the member `set[removed]` (eq. 9), with `adhesion` as set.
  bool InD(std::span<const int> set, int removed) const;
  /// I_k: in M_k and -w_ext - w_sub in W(C) (eq. 10).
  bool InI(std::span<const int> set) const;
  /// The grasp margin of `set` (docs/model.md section 8), exact.
  double Margin(std::span<const int> set) const;
  /// `q` in W(set) = sum of pull-off wrenches + cone(edges), with the tolerance of
  /// docs/model.md section 5.
  bool InW(std::span<const int> set, const Vec3& q) const;
  /// The external wrench w_ext as a wrench (torque divided by L_c).
  const Vec3& external_wrench() const { return w_ext_; }
  /// The substrate pull-off wrench w_sub as a wrench (torque divided by L_c).
  const Vec3& substrate_wrench() const { return w_sub_; }

 private:
  std::shared_ptr<const SampledContour> sampled_;
  ModelParams params_;
  std::vector<ContactWrenches> wrenches_;
  std::vector<std::array<Vec3, 3>> units_;  // e+, e-, u of each sample, normalized
  std::size_t unit_count_ = 2;
  Vec3 w_ext_;  // wrenches with torque / L_c
  Vec3 w_sub_;
  double min_clear_sq_um2_ = 0;
};

}  // namespace microdex
