#pragma once

#include <cstdint>
#include <vector>

#include "planner/contact/grasp_model.h"
#include "planner/maps/full_maps.h"
#include "planner/maps/pair_tests.h"

namespace microdex::internal {

/// What the passes of ComputeFullMaps share: read-only while they run, apart from the
/// bits of `out`, which they OR atomically.
struct MapPassInput {
  MapPassInput(const GraspModel& model, FullMaps& out);

  const GraspModel& model;
  FullMaps& out;
  int samples = 0;
  bool sticky = false;
  bool nominal = true;  ///< AdhesionMode::kNominal: D counts every pull-off force
  /// min_margin > 0 or w_ext != 0: the strict test alone does not decide M.
  bool confirm_m = false;
  Vec3 minus_w_ext;
  Vec3 minus_w_ext_sub;
  std::vector<char> admissible;
  /// By pair rank: both samples admissible and their discs clear.
  BitVector admissible_pairs;
};

/// Pass 1, task b: M_1 and I_1 of {b}, and M_2, I_2 and the admissible pairs {a, b}
/// for a < b, by GraspModel directly.
class PairPass {
 public:
  explicit PairPass(MapPassInput& input) : in_(input) {}
  void operator()(int b);

 private:
  MapPassInput& in_;
  std::vector<std::uint64_t> ok_, m_, i_;
};

/// Pass 2, task x: M_3, I_3 and D_3 of every triple {a, x, c}, a < x < c, and with
/// adhesion the D_3 bits of every triple {a, b, x} for removing b. Needs pass 1 done.
class TriplePass {
 public:
  explicit TriplePass(MapPassInput& input);
  void operator()(int x);

 private:
  void PreparePairs(int x);
  void TriplesWithLargest(int x, int c);
  void FillI(int x, int c, std::uint64_t xc, std::uint64_t rank_base);
  void FillD(int x, int c, bool m_xc, std::uint64_t rank_base);
  void RemoveMiddle(int b, int x);

  MapPassInput& in_;
  // Per pair {a, x} of the current task, by a.
  std::vector<StrictPairTest> strict_;  // pairs not in M_2
  std::vector<EdgePairTest> edges_;     // pairs in M_2, with adhesion
  std::vector<Vec3> pull_off_sum_;
  EdgePairTest edges_xc_;
  // Bit rows (a < x or a < b) of the current task.
  std::vector<std::uint64_t> ok_x_, m_x_, i_x_, ok_c_, m_c_, i_c_, ok_b_, valid_, m3_, i3_, d_row_;
};

}  // namespace microdex::internal
