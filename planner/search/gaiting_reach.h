#pragma once

#include <cstdint>
#include <vector>

#include "planner/geometry/sampling.h"
#include "planner/search/gaiting_path.h"
#include "planner/search/hand_model.h"

namespace microdex {

/// Whether a finger alone (no other finger engaged) has a gaiting path between its home
/// and each sample (docs/model.md section 7), per finger and rotation index `t`: the
/// answers of `AloneGaitingPaths`, one flood fill of the gaiting grid per row, computed
/// on first use and kept for the plan. Other fingers only add obstacles, so `MayGait`
/// false proves that no add or remove of that finger at that sample and rotation has a
/// gaiting path, whatever the other fingers (SearchHooks::may_gait). Used by the search
/// to drop such steps without a path query, and by its heuristic (coverage_bound.h).
class GaitingReach {
 public:
  /// For rotations `t * dtheta_rad`, `t_min <= t <= t_max`; `sampled`, `hand` and
  /// `cache` (the plan's, for the distance grid it shares) must outlive it.
  GaitingReach(const SampledContour& sampled, const HandModel& hand, double dtheta_rad, int t_min,
               int t_max, double clearance_um, GaitingCache& cache);

  /// Whether finger `finger` at `sample` has an alone gaiting path at rotation index
  /// `t`. Computes the finger's row at `t` on first use and keeps it.
  bool MayGait(int finger, int sample, int t);

 private:
  std::vector<std::uint8_t> Flood(int finger, int t);

  const SampledContour& sampled_;
  const HandModel& hand_;
  double dtheta_rad_;
  int t_min_;
  int t_max_;
  double clearance_um_;
  GaitingCache& cache_;
  // Per (finger, t - t_min): one byte per sample (1: a path), empty until computed.
  std::vector<std::vector<std::uint8_t>> rows_;
  std::vector<std::uint8_t> detach_clear_;  // shared by the rows (AloneGaitingPaths)
};

}  // namespace microdex
