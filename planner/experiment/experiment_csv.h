#pragma once

#include <string>

#include "planner/experiment/experiment_report.h"

namespace microdex {

/// The per-trial records as CSV (RFC 4180, a header line; numbers in the shortest
/// form that reads back exactly): object, condition, rotation_deg, trial, start_finger_a,
/// start_sample_a, start_finger_b, start_sample_b, status, cost_um, roll_steps,
/// add_steps, readd_steps, remove_steps, gaiting_steps, rotation_deg_reached, expansions.
std::string RecordsCsv(const ExperimentReport& report);

/// The per object, condition and amplitude statistics as CSV, with the keys of the
/// JSON `results` (convergence_ci95 as ci95_lo, ci95_hi); empty fields for no data.
std::string ResultsCsv(const ExperimentReport& report);

/// The paired comparisons as CSV, with the keys of the JSON `paired` (rotation_deg
/// "all" for the pooled rows); empty fields for no data.
std::string PairedCsv(const ExperimentReport& report);

}  // namespace microdex
