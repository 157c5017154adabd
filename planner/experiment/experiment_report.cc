#include "planner/experiment/experiment_report.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "planner/io/config_file.h"

namespace microdex {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "microdex-experiment";

json ShareJson(const D3Share& share) {
  return {{"compatible", share.compatible}, {"removable", share.removable}, {"fraction", share.fraction()}};
}

// docs/model.md section 5 (reported sizes) and the paper's V.C.1 share of D_3 among M_2.
json MapsJson(const ConditionMaps& maps, const StudyObject& study) {
  if (!maps.full) return {{"full", false}};
  const MapSizes& sizes = *maps.sizes;
  json out = {{"full", true},
              {"max_k", maps.full->max_k},
              {"M", {{"2", sizes.M[2]}}},
              {"I", {{"2", sizes.I[2]}}}};
  if (maps.full->max_k >= 3) {
    out["M"]["3"] = sizes.M[3];
    out["D"] = {{"3", sizes.D[3]}};
    out["d3_among_m2"] = ShareJson(maps.d3_share->total);
    if (study.d3_slice_sample >= 0) {
      json slice = ShareJson(maps.d3_share->per_sample[study.d3_slice_sample]);
      slice["removed_sample"] = study.d3_slice_sample;
      slice["removed_s_um"] = study.sampled->sample(study.d3_slice_sample).s_um;
      out["d3_slice"] = slice;
    }
  }
  return out;
}

json ObjectJson(const ExperimentObject& object, const StudyObject& study) {
  int admissible = 0;
  for (const Sample& sample : study.sampled->samples()) admissible += sample.admissible;
  json maps = json::object();
  for (const Condition c : {Condition::kSticky, Condition::kNonSticky}) {
    const auto& condition_maps = study.maps[static_cast<int>(c)];
    if (condition_maps) maps[ToString(c)] = MapsJson(*condition_maps, study);
  }
  return {{"name", object.shape.name},
          {"source", object.source},
          {"params", ParamsToJson(object.params)},
          {"samples", study.sampled->size()},
          {"step_um", study.sampled->step_um()},
          {"admissible_samples", admissible},
          {"initial_grasps", study.grasps.size()},
          {"maps", maps}};
}

json StudyJson(const ExperimentSpec& spec, const ExperimentRun& run) {
  json conditions = json::array();
  for (const Condition c : spec.conditions) conditions.push_back(ToString(c));
  json objects = json::array();
  for (std::size_t i = 0; i < spec.objects.size(); ++i) {
    objects.push_back(ObjectJson(spec.objects[i], run.objects[i]));
  }
  return {{"seed", spec.seed},
          {"trials", spec.trials},
          {"rotations_deg", spec.rotations_deg},
          {"conditions", conditions},
          {"max_expansions", spec.max_expansions},
          {"objects", objects}};
}

json Nullable(bool present, double value) { return present ? json(value) : json(nullptr); }

json ResultJson(const ConditionSummary& s) {
  const SampleStats& c = s.cost_um;
  const bool any = c.count > 0;
  return {{"object", s.object},
          {"condition", ToString(s.condition)},
          {"rotation_deg", s.rotation_deg},
          {"trials", s.trials},
          {"converged", s.converged},
          {"no_path", s.no_path},
          {"budget_hit", s.budget_hit},
          {"invalid_start", s.invalid_start},
          {"convergence_rate", s.convergence_rate},
          {"convergence_ci95", {s.convergence_ci95.lo, s.convergence_ci95.hi}},
          {"cost_mean_um", Nullable(any, c.mean)},
          {"cost_sd_um", Nullable(c.count > 1, c.sd)},
          {"cost_min_um", Nullable(any, c.min)},
          {"cost_q1_um", Nullable(any, c.q1)},
          {"cost_median_um", Nullable(any, c.median)},
          {"cost_q3_um", Nullable(any, c.q3)},
          {"cost_max_um", Nullable(any, c.max)},
          {"gaiting_steps_mean", Nullable(any, s.gaiting_steps_mean)},
          {"roll_steps_mean", Nullable(any, s.roll_steps_mean)},
          {"expansions_mean", s.expansions_mean},
          {"expansions_max", s.expansions_max}};
}

json PairedJson(const PairedSummary& p) {
  const bool any = p.pairs > 0, spread = p.pairs > 1;
  return {{"object", p.object},
          {"rotation_deg", p.rotation_deg ? json(*p.rotation_deg) : json("all")},
          {"pairs", p.pairs},
          {"cost_difference_mean_um", Nullable(any, p.cost_difference_um.mean)},
          {"cost_difference_sd_um", Nullable(spread, p.cost_difference_um.sd)},
          {"relative_saving_mean", Nullable(any, p.relative_saving.mean)},
          {"relative_saving_sd", Nullable(spread, p.relative_saving.sd)},
          {"saving_of_means", Nullable(any, p.saving_of_means)}};
}

json RecordJson(const TrialRecord& r) {
  return {{"object", r.object},
          {"condition", ToString(r.condition)},
          {"rotation_deg", r.rotation_deg},
          {"trial", r.trial},
          {"start", {{{"finger", r.start[0].finger}, {"sample", r.start[0].sample}},
                     {{"finger", r.start[1].finger}, {"sample", r.start[1].sample}}}},
          {"status", RecordStatusName(r.status)},
          {"cost_um", r.cost_um},
          {"roll_steps", r.roll_steps},
          {"add_steps", r.add_steps},
          {"readd_steps", r.readd_steps},
          {"remove_steps", r.remove_steps},
          {"gaiting_steps", r.gaiting_steps},
          {"rotation_deg_reached", r.rotation_deg_reached},
          {"expansions", r.expansions}};
}

TrialRecord RecordFromJson(const json& j) {
  TrialRecord r;
  r.object = j.at("object").get<std::string>();
  r.condition = ParseCondition(j.at("condition").get<std::string>());
  r.rotation_deg = j.at("rotation_deg").get<double>();
  r.trial = j.at("trial").get<int>();
  const json& start = j.at("start");
  if (!start.is_array() || start.size() != 2) {
    throw std::invalid_argument("a record's start must list two contacts, got " + start.dump());
  }
  for (int i = 0; i < 2; ++i) {
    r.start[i] = {start[i].at("finger").get<int>(), start[i].at("sample").get<int>()};
  }
  r.status = ParseRecordStatus(j.at("status").get<std::string>());
  r.cost_um = j.at("cost_um").get<double>();
  r.roll_steps = j.at("roll_steps").get<int>();
  r.add_steps = j.at("add_steps").get<int>();
  r.readd_steps = j.at("readd_steps").get<int>();
  r.remove_steps = j.at("remove_steps").get<int>();
  r.gaiting_steps = j.at("gaiting_steps").get<int>();
  r.rotation_deg_reached = j.at("rotation_deg_reached").get<double>();
  r.expansions = j.at("expansions").get<std::uint64_t>();
  return r;
}

StudyLayout LayoutFromStudy(const json& study) {
  StudyLayout layout;
  for (const json& object : study.at("objects")) layout.objects.push_back(object.at("name").get<std::string>());
  layout.rotations_deg = study.at("rotations_deg").get<std::vector<double>>();
  layout.trials = study.at("trials").get<int>();
  for (const json& c : study.at("conditions")) layout.conditions.push_back(ParseCondition(c.get<std::string>()));
  return layout;
}

std::string ShardText(const std::optional<Shard>& shard) {
  return shard ? std::to_string(shard->index) + "/" + std::to_string(shard->count) : "whole study";
}

// The record's trial unit must belong to `shard`.
void CheckInShard(const StudyLayout& layout, const Shard& shard, const TrialRecord& r) {
  const int object = static_cast<int>(
      std::find(layout.objects.begin(), layout.objects.end(), r.object) - layout.objects.begin());
  const int amplitude = static_cast<int>(
      std::find(layout.rotations_deg.begin(), layout.rotations_deg.end(), r.rotation_deg) -
      layout.rotations_deg.begin());
  if (!InShard(shard, object, amplitude, r.trial, static_cast<int>(layout.rotations_deg.size()),
               layout.trials)) {
    throw std::invalid_argument("the record of object '" + r.object + "', trial " +
                                std::to_string(r.trial) + " does not belong to shard " +
                                ShardText(shard));
  }
}

std::uint64_t ExpectedRecords(const StudyLayout& layout) {
  return static_cast<std::uint64_t>(layout.objects.size()) * layout.rotations_deg.size() *
         layout.trials * layout.conditions.size();
}

}  // namespace

ExperimentReport MakeExperimentReport(const ExperimentSpec& spec, const ExperimentRun& run) {
  if (!run.complete) throw std::invalid_argument("the experiment run was stopped before it ended");
  ExperimentReport report;
  report.study = StudyJson(spec, run);
  if (spec.shard.count > 1) report.shard = spec.shard;
  report.layout = LayoutOf(spec);
  report.records = run.records;
  SortRecords(report.layout, report.records);
  report.summary = Summarize(report.layout, report.records);
  report.timing = run.timing;
  return report;
}

json ExperimentReportToJson(const ExperimentReport& report) {
  json results = json::array(), paired = json::array(), records = json::array();
  for (const ConditionSummary& s : report.summary.results) results.push_back(ResultJson(s));
  for (const PairedSummary& p : report.summary.paired) paired.push_back(PairedJson(p));
  for (const TrialRecord& r : report.records) records.push_back(RecordJson(r));
  json out = {{"format", kFormat},
              {"version", kExperimentJsonVersion},
              {"study", report.study},
              {"results", results},
              {"paired", paired},
              {"records", records},
              {"timing", {{"wall_seconds", report.timing.wall_seconds},
                          {"maps_seconds", report.timing.maps_seconds},
                          {"plan_seconds", report.timing.plan_seconds},
                          {"parts", report.parts}}}};
  if (report.shard) out["shard"] = {{"index", report.shard->index}, {"count", report.shard->count}};
  return out;
}

ExperimentReport ParseExperimentReport(const json& j, const std::string& what) {
  try {
    if (!j.is_object() || j.value("format", "") != kFormat) {
      throw std::invalid_argument("not an Experiment JSON (no \"format\": \"" + std::string(kFormat) + "\")");
    }
    if (j.at("version") != kExperimentJsonVersion) {
      throw std::invalid_argument("Experiment JSON version " + j.at("version").dump() +
                                  " is not supported (expected " +
                                  std::to_string(kExperimentJsonVersion) + ")");
    }
    ExperimentReport report;
    report.study = j.at("study");
    report.layout = LayoutFromStudy(report.study);
    if (j.contains("shard")) {
      Shard shard{j.at("shard").at("index").get<int>(), j.at("shard").at("count").get<int>()};
      if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count) {
        throw std::invalid_argument("shard " + ShardText(shard) + " is out of range");
      }
      if (shard.count > 1) report.shard = shard;
    }
    for (const json& record : j.at("records")) report.records.push_back(RecordFromJson(record));
    SortRecords(report.layout, report.records);
    for (const TrialRecord& r : report.records) CheckInShard(report.layout, report.shard.value_or(Shard{}), r);
    if (!report.shard && report.records.size() != ExpectedRecords(report.layout)) {
      throw std::invalid_argument("a whole study needs " + std::to_string(ExpectedRecords(report.layout)) +
                                  " records, got " + std::to_string(report.records.size()));
    }
    report.summary = Summarize(report.layout, report.records);
    const json& timing = j.at("timing");
    report.timing = {timing.at("wall_seconds").get<double>(), timing.at("maps_seconds").get<double>(),
                     timing.at("plan_seconds").get<double>()};
    report.parts = timing.at("parts").get<int>();
    return report;
  } catch (const std::exception& e) {
    throw std::invalid_argument(what + ": " + e.what());
  }
}

ExperimentReport MergeExperimentReports(std::span<const ExperimentReport> shards) {
  if (shards.empty()) throw std::invalid_argument("merge needs at least one shard");
  if (shards.size() == 1 && !shards[0].shard) return shards[0];
  const ExperimentReport& first = shards[0];
  std::vector<bool> seen;
  for (const ExperimentReport& shard : shards) {
    if (!shard.shard) {
      throw std::invalid_argument("a whole study cannot be merged with shards; give only the shard files");
    }
    const int count = first.shard ? first.shard->count : 0;
    if (shard.shard->count != count) {
      throw std::invalid_argument("shards " + ShardText(first.shard) + " and " + ShardText(shard.shard) +
                                  " split the study into different numbers of parts");
    }
    if (shard.study != first.study) {
      std::string key;
      for (const auto& [name, value] : first.study.items()) {
        if (!shard.study.contains(name) || shard.study.at(name) != value) {
          key = name;
          break;
        }
      }
      throw std::invalid_argument("shard " + ShardText(shard.shard) + " belongs to another study than shard " +
                                  ShardText(first.shard) + " (they differ in \"" + key + "\")");
    }
    seen.resize(count);
    if (seen[shard.shard->index]) {
      throw std::invalid_argument("shard " + ShardText(shard.shard) + " is given twice");
    }
    seen[shard.shard->index] = true;
  }
  for (std::size_t i = 0; i < seen.size(); ++i) {
    if (!seen[i]) {
      throw std::invalid_argument("shard " + std::to_string(i) + "/" + std::to_string(seen.size()) +
                                  " is missing");
    }
  }
  ExperimentReport merged;
  merged.study = first.study;
  merged.layout = first.layout;
  merged.parts = 0;
  for (const ExperimentReport& shard : shards) {
    merged.records.insert(merged.records.end(), shard.records.begin(), shard.records.end());
    merged.timing.wall_seconds += shard.timing.wall_seconds;
    merged.timing.maps_seconds += shard.timing.maps_seconds;
    merged.timing.plan_seconds += shard.timing.plan_seconds;
    merged.parts += shard.parts;
  }
  SortRecords(merged.layout, merged.records);
  if (merged.records.size() != ExpectedRecords(merged.layout)) {
    throw std::invalid_argument("the shards hold " + std::to_string(merged.records.size()) +
                                " records, but the study has " +
                                std::to_string(ExpectedRecords(merged.layout)));
  }
  merged.summary = Summarize(merged.layout, merged.records);
  return merged;
}

}  // namespace microdex
