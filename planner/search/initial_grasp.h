#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "planner/maps/lazy_maps.h"
#include "planner/search/graph_search.h"
#include "planner/search/hand_model.h"
#include "planner/search/start_spec.h"

namespace microdex {

/// An explicit start as a node at t = 0, and why it is not an admissible initial grasp
/// (empty when it is).
struct StartCheck {
  GraphState state;
  std::string reason;
};

/// Checks an explicit start (docs/model.md section 6, start): distinct admissible samples,
/// discs clear, the set in I_k, every finger in its travel region at rotation 0.
/// @throws std::invalid_argument for an empty start, an unknown finger or a sample out
/// of range, naming the value.
StartCheck CheckExplicitStart(const LazyMaps& maps, const HandModel& hand,
                              std::span<const StartContact> contacts);

/// A two-finger initial grasp drawn uniformly with `seed`: a set of I_2 with a uniform
/// naming (the default hand) or a uniform named grasp whose fingers reach (a hand with
/// travel regions); nullopt when there is none.
std::optional<GraphState> DrawRandomStart(const LazyMaps& maps, const HandModel& hand,
                                          std::uint64_t seed);

}  // namespace microdex
