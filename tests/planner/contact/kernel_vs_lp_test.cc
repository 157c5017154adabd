// Cross-checks the fast kernels of GraspModel (MODEL.md section 5) against a generic
// LP (GLPK, tests/support/glpk_reference.h) on random contact sets.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "planner/contact/grasp_model.h"
#include "planner/contact/polar_cone.h"
#include "planner/io/builtin_objects.h"
#include "tests/support/glpk_reference.h"
#include "tests/support/random_contacts.h"

namespace microdex::test {
namespace {

// A comparison is skipped when a quantity that decides it lies within this of its
// decision boundary; GLPK's own tolerances (about 1e-7) decide those at random.
constexpr double kNearBoundary = 1e-6;
// An exact distance this small puts a point in the set.
constexpr double kInside = 1e-12;

// The answer of exact geometry (facet and face enumeration), or kNear when the set is
// too close to a decision boundary for two implementations to be expected to agree.
enum class Verdict { kFalse, kTrue, kNear };

// A conjunction evaluated in order: false as soon as one term is robustly false,
// near if some term is near and none is false.
class Conjunction {
 public:
  template <typename Term>
  Conjunction& And(Term term) {
    if (verdict_ == Verdict::kFalse) return *this;
    const Verdict v = term();
    if (v != Verdict::kTrue) verdict_ = v;
    return *this;
  }
  Verdict verdict() const { return verdict_; }

 private:
  Verdict verdict_ = Verdict::kTrue;
};

std::vector<Vec3> UnitNonZero(const std::vector<Vec3>& generators) {
  std::vector<Vec3> unit;
  for (const Vec3& g : generators) {
    if (!(g == Vec3{})) unit.push_back(Normalized(g));
  }
  return unit;
}

// The strict test by the exact margin. A flat set (width at most kFlatWidth) has a
// margin of at most 1e-12, below kStrictTolerance by far more than round-off, so it
// is a robust "no" even though its margin is near zero.
Verdict StrictVerdict(const std::vector<Vec3>& generators, double* margin_out) {
  const double margin = HullMargin(UnitNonZero(generators));
  if (margin_out != nullptr) *margin_out = margin;
  if (FlatWidth(generators) <= kFlatWidth) return Verdict::kFalse;
  if (std::abs(margin - kStrictTolerance) < kNearBoundary) return Verdict::kNear;
  return margin > kStrictTolerance ? Verdict::kTrue : Verdict::kFalse;
}

// `q` in W(contacts) by the exact distance to W = sum u_j + cone(e+-_j) (the shifted
// cone is used here only to decide closeness). Inside points are near unless the cube
// of half-side kNearBoundary around them lies in W (then W holds the ball of that
// radius). q = 0 is in every K_j exactly.
Verdict MembershipVerdict(const std::vector<ContactWrenches>& contacts, const Vec3& q,
                          double* distance_out) {
  if (distance_out != nullptr) *distance_out = 0;
  if (q == Vec3{}) return Verdict::kTrue;
  Vec3 apex;
  std::vector<Vec3> edges;
  for (const ContactWrenches& w : contacts) {
    apex = apex + w.pull_off;
    edges.push_back(w.edge_plus);
    edges.push_back(w.edge_minus);
  }
  const Vec3 p = q - apex;
  const double distance = ConeDistance(edges, p);
  if (distance_out != nullptr) *distance_out = distance;
  if (distance > kInside) return distance < kNearBoundary ? Verdict::kNear : Verdict::kFalse;
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      for (double sz : {-1.0, 1.0}) {
        if (ConeDistance(edges, p + kNearBoundary * Vec3{sx, sy, sz}) > kInside) {
          return Verdict::kNear;
        }
      }
    }
  }
  return Verdict::kTrue;
}

std::string Str(const Vec3& v) {
  std::ostringstream out;
  out.precision(17);
  out << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return out.str();
}

std::string Str(std::span<const int> set) {
  std::string s = "{";
  for (std::size_t i = 0; i < set.size(); ++i) s += (i ? ", " : "") + std::to_string(set[i]);
  return s + "}";
}

std::string Num(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", x);
  return text;
}

const char* Str(Verdict v) {
  return v == Verdict::kTrue ? "true" : (v == Verdict::kFalse ? "false" : "near");
}

// Counts per predicate, and the first few disagreements in full.
struct Tally {
  long compared = 0, skipped = 0, true_count = 0, mismatches = 0, geometry_mismatches = 0;
  long false_count() const { return compared - true_count; }
};

class CrossCheck {
 public:
  // Compares the kernel with GLPK unless exact geometry finds the case near a
  // boundary; also counts cases where both agree with each other but not with exact
  // geometry (a slip in the enumerations or in this test). `context` describes the
  // case and is called only for a disagreement.
  template <typename Context>
  void Record(const std::string& predicate, Verdict geometry, bool kernel, bool lp,
              Context context) {
    Tally& t = tallies_[predicate];
    if (geometry == Verdict::kNear) {
      ++t.skipped;
      return;
    }
    ++t.compared;
    t.true_count += lp ? 1 : 0;
    const bool geometry_mismatch = kernel == lp && lp != (geometry == Verdict::kTrue);
    if (kernel == lp && !geometry_mismatch) return;
    ++(geometry_mismatch ? t.geometry_mismatches : t.mismatches);
    if (reports_.size() < 25) {
      reports_.push_back(predicate + ": kernel " + (kernel ? "true" : "false") + ", GLPK " +
                         (lp ? "true" : "false") + ", exact geometry " + Str(geometry) + "; " +
                         context());
    }
  }
  // Prints the tallies and expects no disagreement, and at least `min_each` compared
  // cases of each outcome for every predicate. Returns the compared and skipped totals.
  std::pair<long, long> ExpectAgreement(long min_each) const {
    long compared = 0, skipped = 0;
    for (const auto& [name, t] : tallies_) {
      std::printf(
          "[ kernel vs LP ] %s: compared %ld (true %ld, false %ld), skipped near a boundary "
          "%ld, kernel != GLPK %ld, both != exact geometry %ld\n",
          name.c_str(), t.compared, t.true_count, t.false_count(), t.skipped, t.mismatches,
          t.geometry_mismatches);
      compared += t.compared;
      skipped += t.skipped;
      EXPECT_GT(t.true_count, min_each) << name;
      EXPECT_GT(t.false_count(), min_each) << name;
      EXPECT_EQ(t.mismatches, 0) << name;
      EXPECT_EQ(t.geometry_mismatches, 0) << name;
    }
    for (const std::string& report : reports_) ADD_FAILURE() << report;
    return {compared, skipped};
  }

 private:
  std::map<std::string, Tally> tallies_;
  std::vector<std::string> reports_;
};

struct Config {
  std::string object;
  ModelParams params;
  int samples = 0;
  std::shared_ptr<const GraspModel> model;

  std::string Describe() const {
    std::ostringstream out;
    out.precision(17);
    out << object << " S=" << samples << " mu=" << params.mu << " pull_off=" << params.pull_off_uN
        << " adhesion=" << (params.adhesion == AdhesionMode::kNominal ? "nominal" : "worst_case")
        << " w_ext=" << Str(params.w_ext) << " w_sub=" << Str(params.w_sub);
    return out.str();
  }
};

// A built-in object, or a new random one for "random polygon" and "random curve".
ObjectShape ShapeFor(const std::string& object, std::mt19937_64& rng) {
  if (object == "random polygon") return RandomStarShape(ContourKind::kPolygon, rng);
  if (object == "random curve") return RandomStarShape(ContourKind::kCurve, rng);
  return BuiltinObject(object);
}

// 7 objects (the built-ins and two random ones) x pull-off {0, 0.6, 1.5} x adhesion
// {nominal, worst_case} x w_ext {0, random} x w_sub {0, random}.
std::vector<Config> MakeConfigs(std::mt19937_64& rng) {
  std::vector<Config> configs;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::string> objects = BuiltinObjectNames();
  objects.push_back("random polygon");
  objects.push_back("random curve");
  for (const std::string& object : objects) {
    for (double pull_off : {0.0, 0.6, 1.5}) {
      for (AdhesionMode adhesion : {AdhesionMode::kNominal, AdhesionMode::kWorstCase}) {
        for (int wrenches = 0; wrenches < 4; ++wrenches) {
          const ObjectShape shape = ShapeFor(object, rng);
          const double lc = Contour::Make(shape).characteristic_length_um();
          Config c;
          c.object = object;
          const double mu_choice = unit(rng);
          c.params.mu = mu_choice < 0.3 ? 0.3 : (mu_choice < 0.5 ? 0.26 : 0.1 + 0.7 * unit(rng));
          c.params.pull_off_uN = pull_off;
          c.params.adhesion = adhesion;
          if (wrenches & 1) c.params.w_ext = RandomWrench(1.0, lc, rng);
          if (wrenches & 2) c.params.w_sub = RandomWrench(1.0, lc, rng);
          c.samples = 150 + static_cast<int>(250 * unit(rng));
          c.model = ModelWithSamples(shape, c.params, c.samples);
          configs.push_back(std::move(c));
        }
      }
    }
  }
  return configs;
}

// Verifies that the model computes the wrenches of MODEL.md section 4 (the reference
// computes its own; this keeps a wrench-formula slip from hiding in both).
TEST(KernelVsLpTest, ModelWrenchesMatchTheReferenceFormula) {
  ModelParams params;
  params.pull_off_uN = 1.5;
  params.mu = 0.4;
  params.w_ext = {0.1, -0.2, 30};
  for (const std::string& name : BuiltinObjectNames()) {
    const auto model = ModelWithSamples(BuiltinObject(name), params, 300);
    const LpGraspReference reference(*model);
    for (int j = 0; j < model->samples(); ++j) {
      const ContactWrenches& a = model->wrenches(j);
      const ContactWrenches& b = reference.wrenches(j, true);
      ASSERT_LT(NormL1(a.edge_plus - b.edge_plus), 1e-12) << name << " sample " << j;
      ASSERT_LT(NormL1(a.edge_minus - b.edge_minus), 1e-12) << name << " sample " << j;
      ASSERT_LT(NormL1(a.pull_off - b.pull_off), 1e-12) << name << " sample " << j;
    }
    EXPECT_LT(NormL1(model->external_wrench() + reference.minus_ext()), 1e-15) << name;
  }
}

TEST(KernelVsLpTest, ReferenceStrictTestOnAnalyticSets) {
  const std::vector<Vec3> axes = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                  {0, -1, 0}, {0, 0, 2},  {0, 0, -3}};
  EXPECT_TRUE(LpOriginInterior(axes));
  EXPECT_FALSE(LpOriginInterior(std::vector<Vec3>(axes.begin(), axes.end() - 1)));
  EXPECT_FALSE(LpOriginInterior(std::vector<Vec3>{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}));
  // Planar, with the origin inside their triangle: a positive combination exists but
  // the generators do not span R^3.
  EXPECT_FALSE(LpOriginInterior(std::vector<Vec3>{{1, 0, 0}, {-1, 1, 0}, {-1, -1, 0}}));
}

// Verifies the residual LP on W = {(a, b, -c) : a, b >= 0, 0 <= c <= 1} and a
// Minkowski sum of two such sets; the bound b <= 1 is what makes (0, 0, -1.5) miss.
TEST(KernelVsLpTest, ReferenceResidualOnAnalyticSets) {
  const ContactWrenches one{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}};
  const std::vector<ContactWrenches> single = {one};
  EXPECT_NEAR(LpWrenchResidual(single, {1, 2, -0.5}), 0.0, 1e-12);
  EXPECT_NEAR(LpWrenchResidual(single, {0, 0, -1.5}), 0.5, 1e-12);
  EXPECT_NEAR(LpWrenchResidual(single, {-2, 1, 0.5}), 2.0, 1e-12);
  const std::vector<ContactWrenches> pair = {one, one};
  EXPECT_NEAR(LpWrenchResidual(pair, {0, 0, -1.5}), 0.0, 1e-12);
  EXPECT_NEAR(LpWrenchResidual(pair, {0, 0, -2.75}), 0.75, 1e-12);
}

// Verifies InM, InD (every member), InI and InW of GraspModel against the GLPK
// reference on about 100,000 random admissible sets of 1 to 5 contacts.
TEST(KernelVsLpTest, KernelAgreesWithLpOnRandomContactSets) {
  constexpr int kSetsPerConfig = 600;
  std::mt19937_64 rng(20240611);
  const std::vector<Config> configs = MakeConfigs(rng);
  std::discrete_distribution<int> size_minus_one({10, 30, 30, 15, 15});
  CrossCheck check;
  long sets = 0, not_found = 0;
  for (std::size_t c = 0; c < configs.size(); ++c) {
    const Config& config = configs[c];
    const GraspModel& model = *config.model;
    const LpGraspReference reference(model);
    const bool rest_sticky = config.params.adhesion == AdhesionMode::kNominal;
    for (int n = 0; n < kSetsPerConfig; ++n) {
      std::vector<int> set;
      while (set.empty()) {
        set = RandomAdmissibleSet(model, 1 + size_minus_one(rng), rng);
        not_found += set.empty() ? 1 : 0;
      }
      ++sets;
      auto where = [&] {
        return config.Describe() + ", config " + std::to_string(c) + ", set #" + std::to_string(n) +
               " " + Str(set);
      };
      double margin = 0, ext_distance = 0;
      const Verdict in_m =
          Conjunction()
              .And([&] { return StrictVerdict(reference.Generators(set), &margin); })
              .And([&] {
                return MembershipVerdict(reference.Contacts(set, true), reference.minus_ext(),
                                         &ext_distance);
              })
              .verdict();
      auto m_context = [&] {
        return where() + " margin=" + Num(margin) + " ext_distance=" + Num(ext_distance);
      };
      const LpGraspReference::Answers lp = reference.AllOf(set);
      check.Record("M", in_m, model.InM(set), lp.in_m, m_context);

      double sub_distance = 0;
      const Verdict in_i = Conjunction()
                               .And([&] { return in_m; })
                               .And([&] {
                                 return MembershipVerdict(reference.Contacts(set, true),
                                                          reference.minus_ext_sub(), &sub_distance);
                               })
                               .verdict();
      check.Record("I", in_i, model.InI(set), lp.in_i,
                   [&] { return m_context() + " sub_distance=" + Num(sub_distance); });

      const double lc = model.sampled().contour().characteristic_length_um();
      const Vec3 q = RandomWrench(1.5, lc, rng);
      const Vec3 q_wrench{q.x, q.y, q.z / lc};
      double q_distance = 0;
      const Verdict in_w = MembershipVerdict(reference.Contacts(set, true), q_wrench, &q_distance);
      check.Record("W", in_w, model.InW(set, q_wrench), reference.InW(set, q_wrench, true), [&] {
        return where() + " q=" + Str(q_wrench) + " distance=" + Num(q_distance);
      });

      if (set.size() < 2) continue;
      for (int i = 0; i < static_cast<int>(set.size()); ++i) {
        const std::vector<int> rest = LpGraspReference::Without(set, i);
        double rest_margin = 0, rest_ext = 0, removal_distance = 0;
        const Verdict in_d =
            Conjunction()
                .And([&] { return in_m; })
                .And([&] { return StrictVerdict(reference.Generators(rest), &rest_margin); })
                .And([&] {
                  return MembershipVerdict(reference.Contacts(rest, true), reference.minus_ext(),
                                           &rest_ext);
                })
                .And([&] {
                  return MembershipVerdict(reference.Contacts(rest, rest_sticky),
                                           reference.minus_ext() - reference.RemovedPullOff(set, i),
                                           &removal_distance);
                })
                .verdict();
        check.Record("D", in_d, model.InD(set, i), lp.in_d[i], [&] {
          return m_context() + " removed=" + std::to_string(i) +
                 " rest_margin=" + Num(rest_margin) + " rest_ext_distance=" + Num(rest_ext) +
                 " removal_distance=" + Num(removal_distance);
        });
      }
    }
  }

  const auto [compared, skipped] = check.ExpectAgreement(1000);
  std::printf(
      "[ kernel vs LP ] %ld sets in %zu configurations (%ld draws found no admissible "
      "set); %ld comparisons, %ld skipped (%.3f %%)\n",
      sets, configs.size(), not_found, compared, skipped, 100.0 * skipped / (compared + skipped));
  EXPECT_GE(sets, 100000);
  EXPECT_LT(skipped, 0.05 * (compared + skipped));
}

// Decade histogram of how close compared cases came to their decision boundary.
struct Closeness {
  std::array<long, 4> below{};  // gap below 1e-2, 1e-3, 1e-4, 1e-5
  void Add(double gap) {
    for (int e = 0; e < 4; ++e) below[e] += gap < std::pow(10.0, -2 - e) ? 1 : 0;
  }
  std::string Describe() const {
    return "gap < 1e-2: " + std::to_string(below[0]) + ", < 1e-3: " + std::to_string(below[1]) +
           ", < 1e-4: " + std::to_string(below[2]) + ", < 1e-5: " + std::to_string(below[3]);
  }
};

struct SampledObject {
  std::string name;
  std::shared_ptr<const SampledContour> sampled;
};

std::vector<SampledObject> NearBoundaryObjects(std::mt19937_64& rng) {
  std::vector<SampledObject> objects;
  std::uniform_int_distribution<int> samples(150, 400);
  for (const std::string& name : BuiltinObjectNames()) {
    objects.push_back({name, SampledWithSamples(BuiltinObject(name), {}, samples(rng))});
  }
  for (ContourKind kind : {ContourKind::kPolygon, ContourKind::kCurve}) {
    for (int i = 0; i < 2; ++i) {
      objects.push_back(
          {"random", SampledWithSamples(RandomStarShape(kind, rng), {}, samples(rng))});
    }
  }
  return objects;
}

// The exact margin of the generators of `set` at friction `mu`, from the reference
// wrench formula.
double MarginAtMu(const SampledContour& sampled, std::span<const int> set, double mu,
                  double pull_off_uN) {
  const double lc = sampled.contour().characteristic_length_um();
  std::vector<Vec3> unit;
  for (int j : set) {
    const ContactWrenches w = ReferenceWrenches(sampled.sample(j), mu, pull_off_uN, lc);
    unit.push_back(Normalized(w.edge_plus));
    unit.push_back(Normalized(w.edge_minus));
    if (pull_off_uN > 0) unit.push_back(Normalized(w.pull_off));
  }
  return HullMargin(unit);
}

// Verifies the strict test (InM) and membership (InW) against GLPK on cases made to lie
// close to their decision boundary: friction set within a relative 1e-1 to 1e-5 of the
// value where the set starts to positively span R^3 (found by bisection on the exact
// margin; the cone of G(C) grows with mu), and points of W(C) moved off a face by 1e-1
// to 1e-5. Cases within 1e-6 are skipped as in the random test.
TEST(KernelVsLpTest, KernelAgreesWithLpNearDecisionBoundaries) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::vector<SampledObject> objects = NearBoundaryObjects(rng);
  std::uniform_int_distribution<int> pick_object(0, static_cast<int>(objects.size()) - 1);
  CrossCheck check;
  Closeness strict_closeness, membership_closeness;
  int strict_trials = 0;
  for (int attempt = 0; strict_trials < 3000; ++attempt) {
    ASSERT_LT(attempt, 100000) << "too few sets cross the boundary";
    const SampledObject& object = objects[pick_object(rng)];
    ModelParams params;
    params.pull_off_uN = unit(rng) < 0.5 ? 0.0 : 0.6;
    const GraspModel geometry(object.sampled, params);
    const std::vector<int> set =
        RandomAdmissibleSet(geometry, 2 + static_cast<int>(3 * unit(rng)), rng);
    if (set.empty()) continue;
    auto spans = [&](double mu) {
      return MarginAtMu(*object.sampled, set, mu, params.pull_off_uN) > kStrictTolerance;
    };
    double lo = 0.02, hi = 1.5;
    if (spans(lo) || !spans(hi)) continue;
    for (int step = 0; step < 60; ++step) (spans(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
    ++strict_trials;
    const double offset = std::pow(10.0, -1 - 4 * unit(rng));
    params.mu = hi * (1 + (unit(rng) < 0.5 ? -offset : offset));
    const GraspModel model(object.sampled, params);
    const LpGraspReference reference(model);
    double margin = 0;
    const Verdict verdict = StrictVerdict(reference.Generators(set), &margin);
    if (verdict != Verdict::kNear) strict_closeness.Add(std::abs(margin - kStrictTolerance));
    check.Record("M near boundary", verdict, model.InM(set), reference.InM(set), [&] {
      return object.name + " S=" + std::to_string(model.samples()) + " mu=" + Num(params.mu) +
             " pull_off=" + Num(params.pull_off_uN) + " set " + Str(set) + " margin=" + Num(margin);
    });
  }

  for (int trial = 0; trial < 20000; ++trial) {
    const SampledObject& object = objects[pick_object(rng)];
    ModelParams params;
    params.mu = 0.1 + 0.7 * unit(rng);
    params.pull_off_uN = unit(rng) < 0.3 ? 0.0 : 1.5 * unit(rng);
    const GraspModel model(object.sampled, params);
    const std::vector<int> set =
        RandomAdmissibleSet(model, 1 + static_cast<int>(4 * unit(rng)), rng);
    if (set.empty()) continue;
    const LpGraspReference reference(model);
    const std::vector<ContactWrenches> contacts = reference.Contacts(set, true);
    std::uniform_int_distribution<int> pick_edge(0, 2 * static_cast<int>(set.size()) - 1);
    auto edge = [&](int e) {
      return e % 2 ? contacts[e / 2].edge_minus : contacts[e / 2].edge_plus;
    };
    Vec3 q = model.PullOffSum(set) + (2 * unit(rng)) * edge(pick_edge(rng)) +
             (2 * unit(rng)) * edge(pick_edge(rng));
    const Vec3 direction = Normalized(Vec3{unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5});
    q = q + std::pow(10.0, -1 - 4 * unit(rng)) * direction;
    double distance = 0;
    const Verdict verdict = MembershipVerdict(contacts, q, &distance);
    if (verdict == Verdict::kFalse) membership_closeness.Add(distance);
    check.Record("W near boundary", verdict, model.InW(set, q), reference.InW(set, q, true), [&] {
      return object.name + " S=" + std::to_string(model.samples()) + " mu=" + Num(params.mu) +
             " pull_off=" + Num(params.pull_off_uN) + " set " + Str(set) + " q=" + Str(q) +
             " distance=" + Num(distance);
    });
  }

  check.ExpectAgreement(500);
  std::printf("[ kernel vs LP ] compared strict tests: |margin - 1e-9| %s\n",
              strict_closeness.Describe().c_str());
  std::printf("[ kernel vs LP ] compared outside points: distance to W %s\n",
              membership_closeness.Describe().c_str());
  EXPECT_GT(strict_closeness.below[2], 200);
  EXPECT_GT(membership_closeness.below[2], 200);
}

}  // namespace
}  // namespace microdex::test
