#include "planner/search/gaiting_reach.h"

#include "planner/search/gaiting_path.h"

namespace microdex {
GaitingReach::GaitingReach(const SampledContour& sampled, const HandModel& hand,
                           double dtheta_rad, int t_min, int t_max, double clearance_um,
                           GaitingCache& cache)
    : sampled_(sampled),
      hand_(hand),
      dtheta_rad_(dtheta_rad),
      t_min_(t_min),
      t_max_(t_max),
      clearance_um_(clearance_um),
      cache_(cache),
      rows_(static_cast<std::size_t>(hand.fingers()) * (static_cast<std::size_t>(t_max) - t_min + 1)) {}

bool GaitingReach::MayGait(int finger, int sample, int t) {
  if (hand_.unlimited()) return true;
  std::vector<std::uint8_t>& row =
      rows_[static_cast<std::size_t>(finger) * (t_max_ - t_min_ + 1) + (t - t_min_)];
  if (row.empty()) row = Flood(finger, t);
  return row[sample] != 0;
}

std::vector<std::uint8_t> GaitingReach::Flood(int finger, int t) {
  return AloneGaitingPaths(sampled_, hand_, finger, t * dtheta_rad_, clearance_um_, detach_clear_, cache_);
}

}  // namespace microdex
