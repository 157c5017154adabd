#pragma once

#include <cstdint>
#include <vector>

#include "planner/geometry/sampling.h"
#include "planner/search/gaiting_path.h"
#include "planner/search/hand_model.h"

namespace microdex {

/// A cheap necessary condition of a gaiting path with no other finger engaged
/// (docs/model.md section 7): whether finger `finger`'s detach point at a sample lies
/// in the same connected part of its free space as its home, at rotation index `t`.
///
/// The free space of a finger alone is its travel region minus the object grown by
/// `r + clearance`. Over the gaiting grid of `internal::GaitingSpace`, a node's cell
/// (the points nearer to it than to any other node) *may* hold a free point when the
/// node's distance to the object is at least `r + clearance - cell / sqrt 2` and the
/// cell touches the region; a flood fill over such cells from the home's cell
/// (8-connected: a curve passes from cell to cell through an edge or a corner) then
/// holds every free curve from the home. So `MayGait` false proves that no add or
/// remove of that finger at that sample and rotation has a gaiting path, whatever the
/// other fingers (they only add obstacles). Used by the search to drop such steps
/// without a path query, and by its heuristic (coverage_bound.h).
class GaitingReach {
 public:
  /// For rotations `t * dtheta_rad`, `t_min <= t <= t_max`; `sampled`, `hand` and
  /// `cache` (the plan's, for the distance grid it shares) must outlive it.
  GaitingReach(const SampledContour& sampled, const HandModel& hand, double dtheta_rad, int t_min,
               int t_max, double clearance_um, GaitingCache& cache);

  /// Whether finger `finger` at `sample` may have an alone gaiting path at rotation
  /// index `t`: false is a proof that it has none. Computes the finger's flood fill at
  /// `t` on first use and keeps its answer for every sample.
  bool MayGait(int finger, int sample, int t);

  /// The memory the answers kept so far hold.
  std::size_t bytes() const { return bytes_; }

 private:
  std::vector<std::uint8_t> Flood(int finger, int t);

  const SampledContour& sampled_;
  const HandModel& hand_;
  double dtheta_rad_;
  int t_min_;
  int t_max_;
  double clearance_um_;
  GaitingCache& cache_;
  // Per (finger, t - t_min): one byte per sample (1 may gait), empty until computed.
  std::vector<std::vector<std::uint8_t>> rows_;
  std::vector<std::uint8_t> detach_clear_;  // shared by the rows (AloneGaitingPaths)
  std::size_t bytes_ = 0;
};

}  // namespace microdex
