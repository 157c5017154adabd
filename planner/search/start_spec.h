#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace microdex {

/// How the initial grasp of a plan is chosen (docs/model.md section 6, start).
enum class StartMode {
  kBest,      ///< the optimal plan over every admissible two-finger initial grasp at once
  kRandom,    ///< one grasp drawn uniformly from the admissible two-finger grasps
  kExplicit,  ///< the grasp in `StartSpec::contacts`
};

/// One finger of an explicit initial grasp.
struct StartContact {
  int finger = 0;
  int sample = 0;
  friend bool operator==(const StartContact&, const StartContact&) = default;
};

/// The start of a planning request.
struct StartSpec {
  StartMode mode = StartMode::kBest;
  std::uint64_t seed = 0;              ///< kRandom: the seed of the draw
  std::vector<StartContact> contacts;  ///< kExplicit: distinct fingers, in the given order
};

/// Parses "best", "random", "random:SEED" or an explicit grasp "0:123,1:301"
/// (finger:sample pairs). Range checks against the hand and the sampling happen when
/// the request is planned.
/// @throws std::invalid_argument naming the offending text: an entry that is not two
/// non-negative integers separated by ':', a finger given twice, or a bad seed.
StartSpec ParseStartSpec(std::string_view text);

}  // namespace microdex
