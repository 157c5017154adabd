#pragma once

#include "planner/search/graph_search.h"

namespace microdex::baseline {

/// The graph search of commit 31ebe93 (A* with the heuristic d |T - t| plus one
/// gaiting step where the engaged set cannot roll to the goal): plan_bench's baseline.
SearchResult PreviousSearchManipulationGraph(const LazyMaps& maps, const SearchProblem& problem,
                                             const StopCondition& stop);

}  // namespace microdex::baseline
