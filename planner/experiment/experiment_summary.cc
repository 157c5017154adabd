#include "planner/experiment/experiment_summary.h"

#include <algorithm>
#include <stdexcept>
#include <tuple>

#include "planner/base/number_text.h"

namespace microdex {
namespace {

template <typename T>
int IndexIn(const std::vector<T>& list, const T& value, const std::string& what) {
  const auto it = std::find(list.begin(), list.end(), value);
  if (it == list.end()) throw std::invalid_argument(what + " is not part of the study");
  return static_cast<int>(it - list.begin());
}

// The position of a record in the layout's order.
std::tuple<int, int, int, int> KeyOf(const StudyLayout& layout, const TrialRecord& r) {
  const int object = IndexIn(layout.objects, r.object, "object '" + r.object + "'");
  const int rotation =
      IndexIn(layout.rotations_deg, r.rotation_deg, "rotation amplitude " + NumberText(r.rotation_deg));
  const int condition = IndexIn(layout.conditions, r.condition, "condition '" + ToString(r.condition) + "'");
  if (r.trial < 0 || r.trial >= layout.trials) {
    throw std::invalid_argument("trial " + std::to_string(r.trial) + " is out of range [0, " +
                                std::to_string(layout.trials) + ")");
  }
  return {object, rotation, r.trial, condition};
}

std::string RecordName(const TrialRecord& r) {
  return "object '" + r.object + "', " + ToString(r.condition) + ", rotation " +
         NumberText(r.rotation_deg) + ", trial " + std::to_string(r.trial);
}

ConditionSummary SummarizeGroup(const std::string& object, Condition condition, double rotation,
                                const std::vector<const TrialRecord*>& group) {
  ConditionSummary s;
  s.object = object;
  s.condition = condition;
  s.rotation_deg = rotation;
  s.trials = group.size();
  std::vector<double> costs;
  double gaiting = 0, roll = 0, expansions = 0;
  for (const TrialRecord* r : group) {
    s.converged += r->status == PlanStatus::kFound;
    s.no_path += r->status == PlanStatus::kNoPath;
    s.budget_hit += r->status == PlanStatus::kTimeout;
    s.invalid_start += r->status == PlanStatus::kInvalidStart;
    expansions += static_cast<double>(r->expansions);
    s.expansions_max = std::max(s.expansions_max, r->expansions);
    if (r->status != PlanStatus::kFound) continue;
    costs.push_back(r->cost_um);
    gaiting += r->gaiting_steps;
    roll += r->roll_steps;
  }
  s.convergence_rate = s.trials > 0 ? static_cast<double>(s.converged) / static_cast<double>(s.trials) : 0;
  s.convergence_ci95 = WilsonInterval(s.converged, s.trials);
  s.cost_um = Describe(costs);
  if (s.converged > 0) {
    s.gaiting_steps_mean = gaiting / static_cast<double>(s.converged);
    s.roll_steps_mean = roll / static_cast<double>(s.converged);
  }
  if (s.trials > 0) s.expansions_mean = expansions / static_cast<double>(s.trials);
  return s;
}

// Paired costs (sticky, non-sticky) of the trials that converged in both conditions.
PairedSummary SummarizePairs(const std::string& object, std::optional<double> rotation,
                             const std::vector<std::pair<double, double>>& pairs) {
  PairedSummary p;
  p.object = object;
  p.rotation_deg = rotation;
  p.pairs = pairs.size();
  std::vector<double> differences, savings;
  double sticky_sum = 0, non_sticky_sum = 0;
  for (const auto& [sticky, non_sticky] : pairs) {
    differences.push_back(non_sticky - sticky);
    // A zero-cost pair (a rotation that rounds to no step) saves nothing.
    savings.push_back(non_sticky > 0 ? (non_sticky - sticky) / non_sticky : 0.0);
    sticky_sum += sticky;
    non_sticky_sum += non_sticky;
  }
  p.cost_difference_um = Describe(differences);
  p.relative_saving = Describe(savings);
  if (non_sticky_sum > 0) p.saving_of_means = 1 - sticky_sum / non_sticky_sum;
  return p;
}

}  // namespace

StudyLayout LayoutOf(const ExperimentSpec& spec) {
  StudyLayout layout;
  for (const ExperimentObject& object : spec.objects) layout.objects.push_back(object.shape.name);
  layout.rotations_deg = spec.rotations_deg;
  layout.trials = spec.trials;
  layout.conditions = spec.conditions;
  return layout;
}

void SortRecords(const StudyLayout& layout, std::vector<TrialRecord>& records) {
  std::vector<std::pair<std::tuple<int, int, int, int>, std::size_t>> keys;
  keys.reserve(records.size());
  for (std::size_t i = 0; i < records.size(); ++i) keys.emplace_back(KeyOf(layout, records[i]), i);
  std::sort(keys.begin(), keys.end());
  for (std::size_t i = 1; i < keys.size(); ++i) {
    if (keys[i].first == keys[i - 1].first) {
      throw std::invalid_argument("two records of " + RecordName(records[keys[i].second]));
    }
  }
  std::vector<TrialRecord> sorted;
  sorted.reserve(records.size());
  for (const auto& key : keys) sorted.push_back(std::move(records[key.second]));
  records = std::move(sorted);
}

ExperimentSummary Summarize(const StudyLayout& layout, std::span<const TrialRecord> records) {
  const int rotations = static_cast<int>(layout.rotations_deg.size());
  const int conditions = static_cast<int>(layout.conditions.size());
  // groups[(object * conditions + condition) * rotations + rotation]
  std::vector<std::vector<const TrialRecord*>> groups(layout.objects.size() * conditions * rotations);
  for (const TrialRecord& r : records) {
    const auto [object, rotation, trial, condition] = KeyOf(layout, r);
    groups[(static_cast<std::size_t>(object) * conditions + condition) * rotations + rotation]
        .push_back(&r);
  }
  ExperimentSummary summary;
  for (std::size_t o = 0; o < layout.objects.size(); ++o) {
    for (int c = 0; c < conditions; ++c) {
      for (int a = 0; a < rotations; ++a) {
        summary.results.push_back(SummarizeGroup(layout.objects[o], layout.conditions[c],
                                                 layout.rotations_deg[a],
                                                 groups[(o * conditions + c) * rotations + a]));
      }
    }
  }
  const auto sticky = std::find(layout.conditions.begin(), layout.conditions.end(), Condition::kSticky);
  const auto non_sticky =
      std::find(layout.conditions.begin(), layout.conditions.end(), Condition::kNonSticky);
  if (sticky == layout.conditions.end() || non_sticky == layout.conditions.end()) return summary;
  const std::size_t cs = sticky - layout.conditions.begin();
  const std::size_t cn = non_sticky - layout.conditions.begin();
  for (std::size_t o = 0; o < layout.objects.size(); ++o) {
    std::vector<std::pair<double, double>> pooled;
    for (int a = 0; a < rotations; ++a) {
      const auto& gs = groups[(o * conditions + cs) * rotations + a];
      const auto& gn = groups[(o * conditions + cn) * rotations + a];
      std::vector<std::pair<double, double>> pairs;
      // Both groups are in trial order; pair records of the same trial.
      std::size_t j = 0;
      for (const TrialRecord* s : gs) {
        while (j < gn.size() && gn[j]->trial < s->trial) ++j;
        if (j == gn.size() || gn[j]->trial != s->trial) continue;
        if (s->status == PlanStatus::kFound && gn[j]->status == PlanStatus::kFound) {
          pairs.emplace_back(s->cost_um, gn[j]->cost_um);
        }
      }
      summary.paired.push_back(SummarizePairs(layout.objects[o], layout.rotations_deg[a], pairs));
      pooled.insert(pooled.end(), pairs.begin(), pairs.end());
    }
    summary.paired.push_back(SummarizePairs(layout.objects[o], std::nullopt, pooled));
  }
  return summary;
}

}  // namespace microdex
