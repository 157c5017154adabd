#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "planner/experiment/experiment_spec.h"
#include "planner/search/plan.h"
#include "planner/search/start_spec.h"

namespace microdex {

/// The outcome of one plan of a study: every statistic is computed from these.
struct TrialRecord {
  std::string object;  ///< the object's name
  Condition condition = Condition::kSticky;
  double rotation_deg = 0;
  int trial = 0;
  std::array<StartContact, 2> start;  ///< the initial grasp (finger, sample), drawn per trial
  /// found (converged), no_path (proven), timeout (the expansion budget was hit),
  /// invalid_start or cancelled.
  PlanStatus status = PlanStatus::kNoPath;
  double cost_um = 0;  ///< 0 unless found
  int roll_steps = 0;
  int add_steps = 0;
  int readd_steps = 0;
  int remove_steps = 0;
  int gaiting_steps = 0;
  double rotation_deg_reached = 0;
  std::uint64_t expansions = 0;

  friend bool operator==(const TrialRecord&, const TrialRecord&) = default;
};

/// The spelling of a record's status: found, no_path, budget_hit, invalid_start,
/// cancelled (a timeout of a study plan is always the expansion budget).
std::string RecordStatusName(PlanStatus status);
/// The inverse of `RecordStatusName`.
/// @throws std::invalid_argument naming an unknown status.
PlanStatus ParseRecordStatus(const std::string& name);

}  // namespace microdex
