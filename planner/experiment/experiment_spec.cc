#include "planner/experiment/experiment_spec.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "planner/base/number_text.h"

namespace microdex {
namespace {

// The comma-separated entries of `text`, without surrounding blanks; empty entries kept.
std::vector<std::string_view> SplitList(std::string_view text) {
  std::vector<std::string_view> out;
  while (true) {
    const std::size_t comma = text.find(',');
    std::string_view entry = text.substr(0, comma);
    while (!entry.empty() && entry.front() == ' ') entry.remove_prefix(1);
    while (!entry.empty() && entry.back() == ' ') entry.remove_suffix(1);
    out.push_back(entry);
    if (comma == std::string_view::npos) return out;
    text.remove_prefix(comma + 1);
  }
}

bool ParseInt(std::string_view text, int& out) {
  const auto result = std::from_chars(text.data(), text.data() + text.size(), out);
  return result.ec == std::errc() && result.ptr == text.data() + text.size() && !text.empty();
}

}  // namespace

std::string ToString(Condition condition) {
  return condition == Condition::kSticky ? "sticky" : "non-sticky";
}

Condition ParseCondition(std::string_view text) {
  if (text == "sticky") return Condition::kSticky;
  if (text == "non-sticky") return Condition::kNonSticky;
  throw std::invalid_argument("unknown condition '" + std::string(text) +
                              "' (known: sticky, non-sticky)");
}

std::vector<Condition> ParseConditions(std::string_view text) {
  if (text.find_first_not_of(' ') == std::string_view::npos) {
    throw std::invalid_argument("the list of conditions is empty (known: sticky, non-sticky)");
  }
  std::vector<Condition> out;
  for (const std::string_view entry : SplitList(text)) {
    const Condition condition = ParseCondition(entry);
    if (std::find(out.begin(), out.end(), condition) != out.end()) {
      throw std::invalid_argument("condition '" + std::string(entry) + "' is given twice");
    }
    out.push_back(condition);
  }
  return out;
}

std::vector<double> ParseRotations(std::string_view text) {
  if (text.find_first_not_of(' ') == std::string_view::npos) {
    throw std::invalid_argument("the list of rotation amplitudes is empty (e.g. 45,90,135,180)");
  }
  std::vector<double> out;
  for (const std::string_view entry : SplitList(text)) {
    double value = 0;
    const auto result = std::from_chars(entry.data(), entry.data() + entry.size(), value);
    if (entry.empty() || result.ec != std::errc() || result.ptr != entry.data() + entry.size() ||
        !std::isfinite(value)) {
      throw std::invalid_argument("rotation amplitude '" + std::string(entry) +
                                  "' is not a finite number of degrees");
    }
    out.push_back(value);
  }
  return out;
}

Shard ParseShard(std::string_view text) {
  const std::size_t slash = text.find('/');
  Shard shard;
  if (slash == std::string_view::npos || !ParseInt(text.substr(0, slash), shard.index) ||
      !ParseInt(text.substr(slash + 1), shard.count)) {
    throw std::invalid_argument("shard must be i/N with integers 0 <= i < N, got '" +
                                std::string(text) + "'");
  }
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count) {
    throw std::invalid_argument("shard " + std::string(text) +
                                " is out of range: it needs N >= 1 and 0 <= i < N");
  }
  return shard;
}

ModelParams ConditionParams(const ExperimentObject& object, Condition condition) {
  ModelParams params = object.params;
  if (condition == Condition::kNonSticky) {
    params.pull_off_uN = 0;
  } else if (!(params.pull_off_uN > 0)) {
    throw std::invalid_argument("condition 'sticky' needs pull_off_uN > 0, got " +
                                NumberText(params.pull_off_uN) + " for object '" + object.shape.name +
                                "' (set pull_off_uN in the configuration)");
  }
  return params;
}

void ValidateExperimentSpec(const ExperimentSpec& spec) {
  if (spec.rotations_deg.empty()) {
    throw std::invalid_argument("an experiment needs at least one rotation amplitude");
  }
  for (auto it = spec.rotations_deg.begin(); it != spec.rotations_deg.end(); ++it) {
    if (!std::isfinite(*it)) {
      throw std::invalid_argument("rotation amplitude must be finite, got " + NumberText(*it));
    }
    if (std::find(spec.rotations_deg.begin(), it, *it) != it) {
      throw std::invalid_argument("rotation amplitude " + NumberText(*it) + " is given twice");
    }
  }
  if (spec.trials < 1 || spec.trials > kMaxTrials) {
    throw std::invalid_argument("trials must be in [1, " + std::to_string(kMaxTrials) + "], got " +
                                std::to_string(spec.trials));
  }
  if (spec.conditions.empty()) {
    throw std::invalid_argument("an experiment needs at least one condition (sticky, non-sticky)");
  }
  for (auto it = spec.conditions.begin(); it != spec.conditions.end(); ++it) {
    if (std::find(spec.conditions.begin(), it, *it) != it) {
      throw std::invalid_argument("condition '" + ToString(*it) + "' is given twice");
    }
  }
  if (spec.shard.count < 1 || spec.shard.index < 0 || spec.shard.index >= spec.shard.count) {
    throw std::invalid_argument("shard " + std::to_string(spec.shard.index) + "/" +
                                std::to_string(spec.shard.count) +
                                " is out of range: it needs N >= 1 and 0 <= i < N");
  }
  if (spec.objects.empty()) throw std::invalid_argument("an experiment needs at least one object");
  const std::uint64_t plans = static_cast<std::uint64_t>(spec.objects.size()) *
                              spec.rotations_deg.size() * spec.trials * spec.conditions.size();
  if (plans > kMaxPlans) {
    throw std::invalid_argument("the experiment asks for " + std::to_string(plans) +
                                " plans, more than the limit of " + std::to_string(kMaxPlans));
  }
  std::set<std::string> names;
  for (const ExperimentObject& object : spec.objects) {
    if (!names.insert(object.shape.name).second) {
      throw std::invalid_argument("two objects are named '" + object.shape.name +
                                  "'; object names key the records and must differ");
    }
    ValidateParams(object.params);
    for (const Condition condition : spec.conditions) ConditionParams(object, condition);
  }
}

}  // namespace microdex
