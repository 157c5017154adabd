#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "planner/experiment/experiment_spec.h"
#include "planner/experiment/statistics.h"
#include "planner/experiment/trial_record.h"

namespace microdex {

/// What a study is over, in the order that records and results are listed: objects
/// (by name), rotation amplitudes, trials, conditions.
struct StudyLayout {
  std::vector<std::string> objects;
  std::vector<double> rotations_deg;
  int trials = 0;
  std::vector<Condition> conditions;
};

/// The layout of `spec`.
StudyLayout LayoutOf(const ExperimentSpec& spec);

/// The statistics of one object, condition and amplitude (docs/formats.md, Experiment
/// JSON `results`). Costs and step counts are over the converged (found) trials.
struct ConditionSummary {
  std::string object;
  Condition condition = Condition::kSticky;
  double rotation_deg = 0;
  std::uint64_t trials = 0;
  std::uint64_t converged = 0;
  std::uint64_t no_path = 0;
  std::uint64_t budget_hit = 0;
  std::uint64_t invalid_start = 0;
  double convergence_rate = 0;
  Interval convergence_ci95;  ///< Wilson, z = kZ95
  SampleStats cost_um;
  double gaiting_steps_mean = 0;
  double roll_steps_mean = 0;
  double expansions_mean = 0;  ///< over all trials
  std::uint64_t expansions_max = 0;
};

/// The paired comparison of one object (docs/model.md section 9, the paper's "about 40 %
/// cheaper") over the trials that converged in both conditions: the differences
/// (non-sticky - sticky) of their costs, the relative savings (non-sticky - sticky) /
/// non-sticky, and the saving of the mean costs 1 - mean(sticky) / mean(non-sticky).
struct PairedSummary {
  std::string object;
  std::optional<double> rotation_deg;  ///< none: all amplitudes pooled
  std::uint64_t pairs = 0;
  SampleStats cost_difference_um;
  SampleStats relative_saving;
  double saving_of_means = 0;
};

/// Every statistic of a study.
struct ExperimentSummary {
  std::vector<ConditionSummary> results;  ///< by object, condition, amplitude
  std::vector<PairedSummary> paired;      ///< by object, then amplitude, then pooled
};

/// Sorts `records` into the layout's order (object, amplitude, trial, condition).
/// @throws std::invalid_argument for a record whose object, amplitude, condition or
/// trial is not in `layout`, or for two records of the same key, naming it.
void SortRecords(const StudyLayout& layout, std::vector<TrialRecord>& records);

/// The statistics of `records`, sorted as SortRecords leaves them (groups with no
/// records are listed with zero trials). Paired comparisons need both conditions.
ExperimentSummary Summarize(const StudyLayout& layout, std::span<const TrialRecord> records);

}  // namespace microdex
