#pragma once

#include <span>
#include <vector>

#include "planner/contact/grasp_model.h"

namespace microdex::test {

/// Generators closer than this to a plane through the origin count as flat (rank at
/// most 2) in `LpOriginInterior`; see `FlatWidth`.
inline constexpr double kFlatWidth = 1e-12;

/// The wrenches of a contact at `sample` (MODEL.md section 4), computed here from the
/// sample's geometry, independently of `GraspModel`.
ContactWrenches ReferenceWrenches(const Sample& sample, double mu, double pull_off_uN,
                                  double lc_um);

/// The largest distance of the unit-normalized `generators` from the plane through
/// the origin spanned by their most independent pair (0 when no two are independent).
/// It bounds the grasp margin from above: the hull lies in a slab of this half-width.
double FlatWidth(std::span<const Vec3> generators);

/// GLPK's answer to the strict test of MODEL.md section 5: whether the origin is
/// interior to conv(generators). Zero generators are ignored.
bool LpOriginInterior(std::span<const Vec3> generators);

/// GLPK's min over w in W of max_c |w_c - q_c|, where W is the Minkowski sum over
/// `contacts` of K_j = {a+ e+ + a- e- + b u : a+, a- >= 0, 0 <= b <= 1} (MODEL.md
/// section 4), solved with the bounds on b explicit.
double LpWrenchResidual(std::span<const ContactWrenches> contacts, const Vec3& q);

/// The predicates M_k, D_k, I_k of MODEL.md section 5 built from `LpOriginInterior`
/// and `LpWrenchResidual` alone, plus the geometric admissibility and (only when
/// `min_margin > 0`) the margin of the given model, which are not what it checks.
/// The model must outlive this object.
class LpGraspReference {
 public:
  explicit LpGraspReference(const GraspModel& model);

  /// The wrenches of a contact at sample `j`, with pull-off when `sticky`.
  const ContactWrenches& wrenches(int j, bool sticky) const {
    return sticky ? sticky_[j] : plain_[j];
  }
  /// -w_ext, and -w_ext - w_sub, as wrenches (torque divided by L_c).
  const Vec3& minus_ext() const { return minus_ext_; }
  const Vec3& minus_ext_sub() const { return minus_ext_sub_; }
  /// The generators G(set) with every finger sticky as the parameters say.
  std::vector<Vec3> Generators(std::span<const int> set) const;
  /// The contact wrenches of `set`, with pull-off when `sticky`.
  std::vector<ContactWrenches> Contacts(std::span<const int> set, bool sticky) const;
  /// The pull-off wrench of the member `set[removed]` that D_k removes (eq. 9).
  Vec3 RemovedPullOff(std::span<const int> set, int removed) const;
  /// `set` without the member at position `removed`.
  static std::vector<int> Without(std::span<const int> set, int removed);

  /// The strict test of `set` by LP.
  bool StrictTest(std::span<const int> set) const;
  /// `q` in W(set), fingers sticky when `sticky`: the LP residual is at most
  /// `kMembershipTolerance`.
  bool InW(std::span<const int> set, const Vec3& q, bool sticky) const;

  bool InM(std::span<const int> set) const;
  /// D_k for removing `set[removed]`; in `kWorstCase` adhesion the remaining fingers
  /// hold by friction alone.
  bool InD(std::span<const int> set, int removed) const;
  /// Every predicate of `set` at once, deciding M_k(set) once: M_k, I_k, and D_k for
  /// each member (element i for removing `set[i]`; all false when k < 2).
  struct Answers {
    bool in_m = false;
    bool in_i = false;
    std::vector<bool> in_d;
  };
  Answers AllOf(std::span<const int> set) const;
  bool InI(std::span<const int> set) const;

 private:
  // D_k for `set[removed]` once `set` is known to be in M_k.
  bool RemovableFromM(std::span<const int> set, int removed) const;

  const GraspModel& model_;
  std::vector<ContactWrenches> sticky_;
  std::vector<ContactWrenches> plain_;
  Vec3 minus_ext_;
  Vec3 minus_ext_sub_;
};

}  // namespace microdex::test
