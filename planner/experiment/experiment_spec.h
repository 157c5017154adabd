#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "planner/geometry/contour.h"
#include "planner/contact/params.h"

namespace microdex {

/// A condition of a study: the fingers as configured ("sticky", pull_off_uN as given,
/// which must be positive) or the same without adhesion ("non-sticky", pull_off_uN = 0).
enum class Condition { kSticky, kNonSticky };

/// "sticky" or "non-sticky".
std::string ToString(Condition condition);
/// Parses "sticky" or "non-sticky".
/// @throws std::invalid_argument naming the unknown condition and the known ones.
Condition ParseCondition(std::string_view text);
/// Parses a comma-separated list of conditions ("sticky,non-sticky").
/// @throws std::invalid_argument for an empty list, an unknown or repeated condition.
std::vector<Condition> ParseConditions(std::string_view text);
/// Parses a comma-separated list of rotation amplitudes in degrees ("45,90,135,180").
/// @throws std::invalid_argument for an empty list or an entry that is not a finite
/// number, naming it.
std::vector<double> ParseRotations(std::string_view text);

/// A deterministic part of a study: trial units u with u mod count == index.
struct Shard {
  int index = 0;
  int count = 1;
  friend bool operator==(const Shard&, const Shard&) = default;
};

/// Parses "i/N" (0 <= i < N).
/// @throws std::invalid_argument naming the text when it is malformed or out of range.
Shard ParseShard(std::string_view text);

/// One object of a study.
struct ExperimentObject {
  std::string source;  ///< how the user named it ("builtin:arbitrary" or a file path)
  ObjectShape shape;   ///< its name keys the records and the random streams
  ModelParams params;  ///< the sticky condition's parameters (non-sticky: pull-off 0)
};

/// The parameters of `object` under `condition`.
/// @throws std::invalid_argument for the sticky condition when pull_off_uN is not
/// positive, naming the object and the value.
ModelParams ConditionParams(const ExperimentObject& object, Condition condition);

/// The per-plan expansion budget of a study unless set: none, since the exact search
/// decides every plan (a budget would decide answers; see docs/reproduction.md).
inline constexpr std::uint64_t kDefaultMaxExpansions = 0;
/// The memory bound of one plan's search in a study unless set (a limit that protects
/// the process, far above what the studies need; SearchResult::peak_bytes).
inline constexpr std::uint64_t kDefaultMaxSearchBytes = std::uint64_t{4} << 30;
/// The most trials per amplitude a study may ask for.
inline constexpr int kMaxTrials = 1'000'000;
/// The most plans (objects x amplitudes x trials x conditions) a study may ask for.
inline constexpr std::uint64_t kMaxPlans = 100'000'000;

/// A Monte-Carlo study (the paper's section V.D): for each object, rotation amplitude
/// and trial, one initial grasp drawn uniformly from the object's non-sticky I_2 (which
/// every condition admits), planned under every condition.
struct ExperimentSpec {
  std::vector<ExperimentObject> objects;
  std::vector<double> rotations_deg;
  int trials = 50;
  std::uint64_t seed = 1;
  std::vector<Condition> conditions{Condition::kSticky, Condition::kNonSticky};
  std::uint64_t max_expansions = kDefaultMaxExpansions;  ///< per plan; 0: no limit
  Shard shard;
};

/// Checks `spec`.
/// @throws std::invalid_argument naming the bad value: no object, two objects of the same
/// name, no amplitude, an amplitude that is not finite or is repeated, trials outside
/// [1, kMaxTrials], more than kMaxPlans plans, no condition or a repeated one, the sticky condition for an object
/// whose pull_off_uN is 0, a shard out of range, or object parameters that
/// ValidateParams rejects.
void ValidateExperimentSpec(const ExperimentSpec& spec);

}  // namespace microdex
