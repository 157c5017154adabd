#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "planner/contact/grasp_model.h"
#include "planner/experiment/experiment_spec.h"
#include "planner/geometry/sampling.h"
#include "planner/figures/map_figures.h"
#include "planner/maps/d3_share.h"
#include "planner/maps/full_maps.h"
#include "planner/maps/lazy_maps.h"
#include "planner/maps/map_sizes.h"
#include "planner/search/hand_model.h"
#include "planner/search/start_spec.h"

namespace microdex {

/// The most bytes of full maps that one object of a study may hold (both conditions);
/// above it the maps are evaluated lazily and the map figures and D_3 share are left
/// out.
inline constexpr std::uint64_t kMaxStudyMapsBytes = std::uint64_t{1} << 30;

/// The maps of one object under one condition.
struct ConditionMaps {
  std::shared_ptr<const GraspModel> model;
  std::shared_ptr<const FullMaps> full;  ///< up to k = 3, or 2, or null (see kMaxStudyMapsBytes)
  std::shared_ptr<const LazyMaps> lazy;  ///< what the planner queries (answers from `full`)
  std::optional<MapSizes> sizes;         ///< when `full` is set
  std::optional<D3ShareTable> d3_share;  ///< when `full` holds k = 3
};

/// One object of a study, prepared for planning: its samples, hand, maps per condition
/// and the candidate initial grasps.
struct StudyObject {
  std::shared_ptr<const SampledContour> sampled;
  std::shared_ptr<const HandModel> hand;
  /// Indexed by Condition: always non-sticky (the grasps are drawn from it), sticky when
  /// the study has that condition.
  std::array<std::optional<ConditionMaps>, 2> maps;
  /// The candidate initial grasps (docs/model.md section 9, statistics), in a fixed order:
  /// every pair {a < b} of the non-sticky I_2 with fingers (0, 1) for the default hand;
  /// with travel regions, every ordered finger pair (f_a, f_b) that reaches a and b at
  /// rotation 0. Uniform draws over this list are uniform over named grasps.
  std::vector<std::array<StartContact, 2>> grasps;
  /// The removed sample of the D_3 slice figure (Fig. 12): the default of
  /// `DefaultD3RemovedSample` over the sticky maps (else non-sticky); -1 without D_3.
  int d3_slice_sample = -1;
};

/// Samples `object`, builds its hand and the maps of every condition of `conditions`
/// (and non-sticky), computing full maps on `threads` threads when they fit in
/// kMaxStudyMapsBytes, and lists the candidate initial grasps. Polls `stop` (when it
/// stops the map computation, the maps are left lazy) and reports progress.
/// @throws std::invalid_argument for bad parameters or geometry, or when no candidate
/// initial grasp exists, naming the object.
StudyObject PrepareStudyObject(const ExperimentObject& object, std::span<const Condition> conditions,
                               int threads, const StopCondition& stop,
                               const ProgressFn& progress);

}  // namespace microdex
