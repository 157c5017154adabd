#pragma once

#include <optional>
#include <span>
#include <vector>

#include <nlohmann/json.hpp>

#include "planner/experiment/experiment_spec.h"
#include "planner/experiment/experiment_summary.h"
#include "planner/experiment/run_experiment.h"
#include "planner/experiment/trial_record.h"

namespace microdex {

/// The version of the Experiment JSON that this code writes and reads.
inline constexpr int kExperimentJsonVersion = 1;

/// A study's result as written and read (docs/formats.md, Experiment JSON): the study
/// (the spec and the facts of each object, kept as JSON), the shard, the records, the
/// statistics recomputed from the records, and timing. Everything but `timing` depends
/// only on the spec, so that two runs, or a merge of shards and the whole run, write
/// identical JSON once "timing" is left out.
struct ExperimentReport {  // NOLINT(bugprone-exception-escape): clang-tidy 14 flags its implicit members
  nlohmann::json study;
  std::optional<Shard> shard;  ///< none for a whole study (a shard 0/1 is whole)
  StudyLayout layout;
  std::vector<TrialRecord> records;  ///< in the layout's order
  ExperimentSummary summary;
  ExperimentTiming timing;  ///< after a merge: sums over the parts
  int parts = 1;            ///< how many runs `timing` sums over
};

/// The report of a complete run of `spec`.
/// @throws std::invalid_argument when `run` is incomplete.
ExperimentReport MakeExperimentReport(const ExperimentSpec& spec, const ExperimentRun& run);

/// The Experiment JSON: {"format": "microdex-experiment", "version", "study", "shard"
/// (shards only), "results", "paired", "records", "timing"}.
nlohmann::json ExperimentReportToJson(const ExperimentReport& report);

/// Reads an Experiment JSON back, recomputing every statistic from its records.
/// @throws std::invalid_argument naming `what` (e.g. the file) and the problem: not an
/// Experiment JSON, another version, a malformed member, or a record outside the study
/// or its shard.
ExperimentReport ParseExperimentReport(const nlohmann::json& json, const std::string& what);

/// Combines the shards 0/N .. (N-1)/N of one study into the report of the whole study
/// (exactly what the unsharded run gives, but for timing, which is summed).
/// @throws std::invalid_argument for no input, shards of different studies or shard
/// counts, a shard given twice or missing, a whole study among shards, or records
/// that are missing or repeated.
ExperimentReport MergeExperimentReports(std::span<const ExperimentReport> shards);

}  // namespace microdex
