#include "tests/support/glpk_reference.h"

#include <glpk.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace microdex::test {
namespace {

using LpPtr = std::unique_ptr<glp_prob, decltype(&glp_delete_prob)>;

// One column of an LP: its coefficients in the rows that `LoadColumns` lays out.
struct Column {
  Vec3 coefficients;
  int bound_type = GLP_LO;
  double lower = 0;
  double upper = 0;
};

double Component(const Vec3& v, int c) { return c == 0 ? v.x : (c == 1 ? v.y : v.z); }

// Runs the primal simplex with GLPK's default tolerances, quietly.
void Solve(glp_prob* lp) {
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.presolve = GLP_OFF;
  const int ret = glp_simplex(lp, &parm);
  if (ret != 0) throw std::runtime_error("glp_simplex failed with code " + std::to_string(ret));
}

// Adds `columns`, each with its coefficients in rows `first_row + c` (c = 0, 1, 2) and,
// when `mirror_row` > 0, also in rows `mirror_row + c`.
void LoadColumns(glp_prob* lp, const std::vector<Column>& columns, int first_row, int mirror_row,
                 std::vector<int>& ia, std::vector<int>& ja, std::vector<double>& ar) {
  const int first_col = glp_add_cols(lp, static_cast<int>(columns.size()));
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const int col = first_col + static_cast<int>(i);
    glp_set_col_bnds(lp, col, columns[i].bound_type, columns[i].lower, columns[i].upper);
    for (int c = 0; c < 3; ++c) {
      const double a = Component(columns[i].coefficients, c);
      if (a == 0) continue;
      ia.push_back(first_row + c), ja.push_back(col), ar.push_back(a);
      if (mirror_row > 0) ia.push_back(mirror_row + c), ja.push_back(col), ar.push_back(a);
    }
  }
}

}  // namespace

ContactWrenches ReferenceWrenches(const Sample& sample, double mu, double pull_off_uN,
                                  double lc_um) {
  const Vec2 p = sample.point_um;
  auto wrench = [&](Vec2 f) { return Vec3{f.x, f.y, (p.x * f.y - p.y * f.x) / lc_um}; };
  const Vec2 inward = -sample.normal;
  return {wrench(inward + mu * sample.tangent), wrench(inward - mu * sample.tangent),
          wrench(pull_off_uN * sample.normal)};
}

double FlatWidth(std::span<const Vec3> generators) {
  std::vector<Vec3> unit;
  for (const Vec3& g : generators) {
    if (!(g == Vec3{})) unit.push_back(Normalized(g));
  }
  Vec3 normal;
  double best = 0;
  for (std::size_t i = 0; i < unit.size(); ++i) {
    for (std::size_t j = i + 1; j < unit.size(); ++j) {
      const Vec3 c = Cross(unit[i], unit[j]);
      if (Norm(c) > best) best = Norm(c), normal = c;
    }
  }
  if (best == 0) return 0;
  normal = Normalized(normal);
  double width = 0;
  for (const Vec3& u : unit) width = std::max(width, std::abs(Dot(normal, u)));
  return width;
}

// MODEL.md section 5, the strict test. For a finite set G, the origin is interior to
// conv(G) exactly when (a) G spans R^3 and (b) 0 = sum lambda_i g_i with every
// lambda_i > 0. If: by (a) any y is sum mu_i g_i; adding t * lambda with t large makes
// every weight positive, so cone(G) = R^3, and a point of the boundary of conv(G) or
// outside it would have a supporting y != 0 with y.g <= 0 for all g, i.e. y outside
// cone(G). Only if: an interior origin spans R^3, and -eps g_i in conv(G) writes 0 as
// a non-negative combination in which g_i weighs eps; summing over i gives (b).
// Weights are homogeneous, so (b) is the feasibility of {lambda_i >= 1,
// sum lambda_i g_i = 0}; (a) is FlatWidth > kFlatWidth, which matches the model's
// tolerance: a flatter hull lies in a slab of half-width below 1e-12, so its margin
// is below kStrictTolerance. With GLPK's tolerances (about 1e-7) the LP answer is
// exact except for sets whose margin lies within about 1e-7 of zero.
bool LpOriginInterior(std::span<const Vec3> generators) {
  std::vector<Column> columns;
  for (const Vec3& g : generators) {
    if (!(g == Vec3{})) columns.push_back({Normalized(g), GLP_LO, 1.0, 0.0});
  }
  if (FlatWidth(generators) <= kFlatWidth) return false;
  LpPtr lp(glp_create_prob(), &glp_delete_prob);
  glp_add_rows(lp.get(), 3);
  for (int r = 1; r <= 3; ++r) glp_set_row_bnds(lp.get(), r, GLP_FX, 0.0, 0.0);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  LoadColumns(lp.get(), columns, 1, 0, ia, ja, ar);
  glp_load_matrix(lp.get(), static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  Solve(lp.get());
  return glp_get_prim_stat(lp.get()) == GLP_FEAS;
}

// min t  s.t.  q_c - t <= sum_j (a+_j e+_j + a-_j e-_j + b_j u_j)_c <= q_c + t,
// a+-_j >= 0, 0 <= b_j <= 1, t >= 0: rows 1-3 carry "- t <= q", rows 4-6 "+ t >= q".
double LpWrenchResidual(std::span<const ContactWrenches> contacts, const Vec3& q) {
  std::vector<Column> columns;
  for (const ContactWrenches& w : contacts) {
    columns.push_back({w.edge_plus, GLP_LO, 0.0, 0.0});
    columns.push_back({w.edge_minus, GLP_LO, 0.0, 0.0});
    if (!(w.pull_off == Vec3{})) columns.push_back({w.pull_off, GLP_DB, 0.0, 1.0});
  }
  LpPtr lp(glp_create_prob(), &glp_delete_prob);
  glp_set_obj_dir(lp.get(), GLP_MIN);
  glp_add_rows(lp.get(), 6);
  for (int c = 0; c < 3; ++c) {
    glp_set_row_bnds(lp.get(), 1 + c, GLP_UP, 0.0, Component(q, c));
    glp_set_row_bnds(lp.get(), 4 + c, GLP_LO, Component(q, c), 0.0);
  }
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  LoadColumns(lp.get(), columns, 1, 4, ia, ja, ar);
  const int t = glp_add_cols(lp.get(), 1);
  glp_set_col_bnds(lp.get(), t, GLP_LO, 0.0, 0.0);
  glp_set_obj_coef(lp.get(), t, 1.0);
  for (int c = 0; c < 3; ++c) {
    ia.push_back(1 + c), ja.push_back(t), ar.push_back(-1.0);
    ia.push_back(4 + c), ja.push_back(t), ar.push_back(1.0);
  }
  glp_load_matrix(lp.get(), static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  Solve(lp.get());
  if (glp_get_status(lp.get()) != GLP_OPT) {
    throw std::runtime_error("membership LP not solved to optimality, status " +
                             std::to_string(glp_get_status(lp.get())));
  }
  return glp_get_obj_val(lp.get());
}

LpGraspReference::LpGraspReference(const GraspModel& model) : model_(model) {
  const ModelParams& params = model.params();
  const double lc = model.sampled().contour().characteristic_length_um();
  for (const Sample& s : model.sampled().samples()) {
    sticky_.push_back(ReferenceWrenches(s, params.mu, params.pull_off_uN, lc));
    plain_.push_back(ReferenceWrenches(s, params.mu, 0.0, lc));
  }
  const Vec3 ext{params.w_ext.x, params.w_ext.y, params.w_ext.z / lc};
  const Vec3 sub{params.w_sub.x, params.w_sub.y, params.w_sub.z / lc};
  minus_ext_ = -ext;
  minus_ext_sub_ = -ext - sub;
}

std::vector<Vec3> LpGraspReference::Generators(std::span<const int> set) const {
  std::vector<Vec3> g;
  for (int j : set) {
    g.push_back(sticky_[j].edge_plus);
    g.push_back(sticky_[j].edge_minus);
    if (!(sticky_[j].pull_off == Vec3{})) g.push_back(sticky_[j].pull_off);
  }
  return g;
}

std::vector<ContactWrenches> LpGraspReference::Contacts(std::span<const int> set,
                                                        bool sticky) const {
  std::vector<ContactWrenches> contacts;
  for (int j : set) contacts.push_back(wrenches(j, sticky));
  return contacts;
}

Vec3 LpGraspReference::RemovedPullOff(std::span<const int> set, int removed) const {
  return sticky_[set[removed]].pull_off;
}

std::vector<int> LpGraspReference::Without(std::span<const int> set, int removed) {
  if (removed < 0 || removed >= static_cast<int>(set.size())) {
    throw std::invalid_argument("removed member " + std::to_string(removed) +
                                " is outside a set of " + std::to_string(set.size()));
  }
  std::vector<int> rest(set.begin(), set.end());
  rest.erase(rest.begin() + removed);
  return rest;
}

bool LpGraspReference::StrictTest(std::span<const int> set) const {
  return LpOriginInterior(Generators(set));
}

bool LpGraspReference::InW(std::span<const int> set, const Vec3& q, bool sticky) const {
  // 0 is in every K_j (a+ = a- = b = 0), hence in W(set).
  if (q == Vec3{}) return true;
  return LpWrenchResidual(Contacts(set, sticky), q) <= kMembershipTolerance;
}

bool LpGraspReference::InM(std::span<const int> set) const {
  if (!model_.IsAdmissibleSet(set) || !StrictTest(set)) return false;
  const double min_margin = model_.params().min_margin;
  if (min_margin > 0 && model_.Margin(set) < min_margin) return false;
  return InW(set, minus_ext_, true);
}

bool LpGraspReference::InD(std::span<const int> set, int removed) const {
  Without(set, removed);  // validates `removed`
  return set.size() >= 2 && InM(set) && RemovableFromM(set, removed);
}

LpGraspReference::Answers LpGraspReference::AllOf(std::span<const int> set) const {
  Answers answers;
  answers.in_d.assign(set.size(), false);
  answers.in_m = InM(set);
  if (!answers.in_m) return answers;
  answers.in_i = InW(set, minus_ext_sub_, true);
  if (set.size() < 2) return answers;
  for (std::size_t i = 0; i < set.size(); ++i) {
    answers.in_d[i] = RemovableFromM(set, static_cast<int>(i));
  }
  return answers;
}

bool LpGraspReference::RemovableFromM(std::span<const int> set, int removed) const {
  const std::vector<int> rest = Without(set, removed);
  if (!InM(rest)) return false;
  // MODEL.md section 5, D_k (eq. 9).
  const bool rest_sticky = model_.params().adhesion == AdhesionMode::kNominal;
  return InW(rest, minus_ext_ - RemovedPullOff(set, removed), rest_sticky);
}

bool LpGraspReference::InI(std::span<const int> set) const {
  return InM(set) && InW(set, minus_ext_sub_, true);
}

}  // namespace microdex::test
