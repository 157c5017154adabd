#include "planner/experiment/experiment_csv.h"

#include <initializer_list>
#include <string_view>

#include "planner/base/number_text.h"

namespace microdex {
namespace {

std::string Number(double value) { return NumberText(value); }

std::string Number(std::uint64_t value) { return std::to_string(value); }
std::string Number(int value) { return std::to_string(value); }

std::string OrEmpty(bool present, double value) { return present ? Number(value) : ""; }

// RFC 4180: a field with a comma, quote or line break is quoted, quotes doubled.
std::string Field(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

void AppendRow(std::string& out, std::initializer_list<std::string> fields) {
  bool first = true;
  for (const std::string& f : fields) {
    if (!first) out += ',';
    out += f;
    first = false;
  }
  out += "\r\n";
}

}  // namespace

std::string RecordsCsv(const ExperimentReport& report) {
  std::string out;
  AppendRow(out, {"object", "condition", "rotation_deg", "trial", "start_finger_a", "start_sample_a",
                  "start_finger_b", "start_sample_b", "status", "cost_um", "roll_steps", "add_steps",
                  "readd_steps", "remove_steps", "gaiting_steps", "rotation_deg_reached", "expansions"});
  for (const TrialRecord& r : report.records) {
    AppendRow(out, {Field(r.object), ToString(r.condition), Number(r.rotation_deg), Number(r.trial),
                    Number(r.start[0].finger), Number(r.start[0].sample), Number(r.start[1].finger),
                    Number(r.start[1].sample), RecordStatusName(r.status), Number(r.cost_um),
                    Number(r.roll_steps), Number(r.add_steps), Number(r.readd_steps),
                    Number(r.remove_steps), Number(r.gaiting_steps), Number(r.rotation_deg_reached),
                    Number(r.expansions)});
  }
  return out;
}

std::string ResultsCsv(const ExperimentReport& report) {
  std::string out;
  AppendRow(out, {"object", "condition", "rotation_deg", "trials", "converged", "no_path", "budget_hit",
                  "invalid_start", "convergence_rate", "ci95_lo", "ci95_hi", "cost_mean_um",
                  "cost_sd_um", "cost_min_um", "cost_q1_um", "cost_median_um", "cost_q3_um",
                  "cost_max_um", "gaiting_steps_mean", "roll_steps_mean", "expansions_mean",
                  "expansions_max"});
  for (const ConditionSummary& s : report.summary.results) {
    const SampleStats& c = s.cost_um;
    const bool any = c.count > 0;
    AppendRow(out, {Field(s.object), ToString(s.condition), Number(s.rotation_deg), Number(s.trials),
                    Number(s.converged), Number(s.no_path), Number(s.budget_hit),
                    Number(s.invalid_start), Number(s.convergence_rate),
                    Number(s.convergence_ci95.lo), Number(s.convergence_ci95.hi),
                    OrEmpty(any, c.mean), OrEmpty(c.count > 1, c.sd), OrEmpty(any, c.min),
                    OrEmpty(any, c.q1), OrEmpty(any, c.median), OrEmpty(any, c.q3),
                    OrEmpty(any, c.max), OrEmpty(any, s.gaiting_steps_mean),
                    OrEmpty(any, s.roll_steps_mean), Number(s.expansions_mean),
                    Number(s.expansions_max)});
  }
  return out;
}

std::string PairedCsv(const ExperimentReport& report) {
  std::string out;
  AppendRow(out, {"object", "rotation_deg", "pairs", "cost_difference_mean_um", "cost_difference_sd_um",
                  "relative_saving_mean", "relative_saving_sd", "saving_of_means"});
  for (const PairedSummary& p : report.summary.paired) {
    const bool any = p.pairs > 0, spread = p.pairs > 1;
    AppendRow(out, {Field(p.object), p.rotation_deg ? Number(*p.rotation_deg) : "all", Number(p.pairs),
                    OrEmpty(any, p.cost_difference_um.mean), OrEmpty(spread, p.cost_difference_um.sd),
                    OrEmpty(any, p.relative_saving.mean), OrEmpty(spread, p.relative_saving.sd),
                    OrEmpty(any, p.saving_of_means)});
  }
  return out;
}

}  // namespace microdex
