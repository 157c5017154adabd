#pragma once

#include <cstdint>

#include "planner/maps/lazy_maps.h"
#include "planner/search/graph_search.h"
#include "planner/search/hand_model.h"
#include "planner/search/plan.h"
#include "planner/search/start_spec.h"
#include "planner/maps/stop_condition.h"

namespace microdex {

/// A rotation request (docs/model.md section 6).
struct PlanRequest {
  double rotate_deg = 90.0;          ///< counter-clockwise positive
  StartSpec start;                   ///< best by default
  std::uint64_t max_expansions = 0;  ///< 0: no limit
  std::uint64_t max_search_bytes = 0;  ///< the search's memory bound; 0: no limit
  bool check_gaiting = true;         ///< every add and remove needs a gaiting path (section 7)
  double gaiting_clearance_um = 0;   ///< the clearance of section 7
};

/// Plans the optimal in-hand rotation (least cost, then fewest gaiting steps) over the
/// maps of `maps` with hand `hand`, polling `stop`. Outcomes are values: found,
/// no_path (proven over the bounded graph), invalid_start (with `Plan::reason`),
/// timeout (`stop_reason` "time", "expansions" or "memory") or cancelled.
/// @throws std::invalid_argument for bad input, naming the value: a rotation that is
/// not a finite number, an explicit start with an unknown finger or a sample out of
/// range, or a hand whose finger count differs from the model's.
Plan PlanRotation(const LazyMaps& maps, const HandModel& hand, const PlanRequest& request,
                  const StopCondition& stop = {});

namespace internal {

/// A graph search with the contract of `SearchManipulationGraph`.
using GraphSearchFn = SearchResult (*)(const LazyMaps&, const SearchProblem&,
                                       const StopCondition&);

/// `PlanRotation` with another graph search: how plan_bench runs the previous search
/// as its baseline.
Plan PlanRotationWith(GraphSearchFn search, const LazyMaps& maps, const HandModel& hand,
                      const PlanRequest& request, const StopCondition& stop);

}  // namespace internal

}  // namespace microdex
