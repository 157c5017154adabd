#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "planner/geometry/vec.h"

namespace microdex {

/// Outcome of a planning request (OMPL's PlannerStatus is the model). "No path" is
/// a normal answer, proven over the finite graph of docs/model.md section 6.
enum class PlanStatus {
  kFound,         ///< an optimal plan
  kNoPath,        ///< proven: no plan exists in the bounded graph
  kInvalidStart,  ///< the explicit start is not in I_k (or violates the hand)
  kTimeout,       ///< a time or expansion budget ran out first
  kCancelled,     ///< the caller cancelled
};

/// The JSON spelling of a status: found, no_path, invalid_start, timeout, cancelled.
std::string ToString(PlanStatus status);

/// What a step of a plan does.
enum class StepAction { kStart, kRoll, kAdd, kRemove };

/// The JSON spelling of an action: start, roll, add, remove.
std::string ToString(StepAction action);

/// One engaged finger after a step.
struct PlanContact {
  int finger = 0;
  int sample = 0;
  double s_um = 0;  ///< curvilinear abscissa of the sample
};

/// One step of a plan (docs/formats.md, plan JSON).
struct PlanStep {
  StepAction action = StepAction::kStart;
  int finger = -1;          ///< the finger added or removed; -1 for start and roll
  int rotation_index = 0;   ///< t after the step
  double rotation_deg = 0;  ///< t * dtheta, in degrees
  std::vector<PlanContact> contacts;                 ///< engaged fingers, by finger
  std::vector<std::optional<Vec2>> fingers_object_um;  ///< centre per finger, or none if free
  std::vector<std::optional<Vec2>> fingers_world_um;   ///< same, world frame
  std::vector<Vec2> path_world_um;  ///< gaiting waypoints (add/remove), world frame
  double cost_um = 0;
};

/// A planning result (docs/formats.md, plan JSON).
struct Plan {
  PlanStatus status = PlanStatus::kNoPath;
  std::string stop_reason;  ///< for kTimeout: "time", "expansions" or "memory"
  std::string reason;       ///< kInvalidStart (or kNoPath before any search): why, in words
  double cost_um = 0;
  int goal_index = 0;
  double rotation_step_deg = 0;
  double rotation_deg_requested = 0;
  double rotation_deg_reached = 0;
  int samples = 0;
  double step_um = 0;
  int roll_steps = 0;
  int add_steps = 0;     ///< adds of a finger other than the last removed (cost C_a)
  int readd_steps = 0;   ///< adds of the last removed finger (cost C_ar)
  int remove_steps = 0;  ///< removes (cost C_r)
  int gaiting_steps = 0; ///< add_steps + readd_steps + remove_steps
  double min_margin = 0;
  double max_contact_drift_um = 0;
  std::uint64_t expansions = 0;
  std::uint64_t search_peak_bytes = 0;  ///< the search's peak memory (SearchResult::peak_bytes)
  double seconds = 0;
  std::vector<PlanStep> steps;
};

}  // namespace microdex
