#include "planner/experiment/study_object.h"

#include <stdexcept>

namespace microdex {
namespace {

// docs/model.md section 5: the full maps of `model` up to the largest k that fits `budget`
// bytes (null when not even k = 2 does).
std::shared_ptr<const FullMaps> ComputeFitting(const GraspModel& model, std::uint64_t budget,
                                               int threads, const StopCondition& stop,
                                               const ProgressFn& progress) {
  for (int k = kMaxFullK; k >= 2; --k) {
    if (FullMapsBytes(model, k) > budget) continue;
    auto full = std::make_shared<FullMaps>();
    if (ComputeFullMaps(model, k, threads, stop, progress, *full) != MapStatus::kComplete) {
      return nullptr;
    }
    return full;
  }
  return nullptr;
}

ConditionMaps MakeConditionMaps(std::shared_ptr<const SampledContour> sampled,
                                const ModelParams& params, std::uint64_t budget, int threads,
                                const StopCondition& stop, const ProgressFn& progress) {
  ConditionMaps maps;
  maps.model = std::make_shared<const GraspModel>(std::move(sampled), params);
  maps.full = ComputeFitting(*maps.model, budget, threads, stop, progress);
  maps.lazy = std::make_shared<const LazyMaps>(maps.model, maps.full);
  if (maps.full) {
    maps.sizes = CountSizes(*maps.full);
    if (maps.full->max_k >= 3) maps.d3_share = ComputeD3Share(*maps.full);
  }
  return maps;
}

// docs/model.md section 9 (statistics): the candidate two-finger initial grasps.
std::vector<std::array<StartContact, 2>> CandidateGrasps(const LazyMaps& non_sticky,
                                                         const HandModel& hand) {
  const GraspModel& model = non_sticky.model();
  const SampledContour& sampled = model.sampled();
  std::vector<std::array<StartContact, 2>> grasps;
  for (int a = 0; a < sampled.size(); ++a) {
    if (!sampled.sample(a).admissible) continue;
    for (int b = a + 1; b < sampled.size(); ++b) {
      if (!sampled.sample(b).admissible || !model.DiscsClear(a, b)) continue;
      const std::array<int, 2> set{a, b};
      if (!non_sticky.InI(set)) continue;
      if (hand.unlimited()) {
        grasps.push_back({StartContact{0, a}, StartContact{1, b}});
        continue;
      }
      for (int fa = 0; fa < hand.fingers(); ++fa) {
        if (!hand.Reaches(fa, sampled.sample(a).centre_um, 0.0)) continue;
        for (int fb = 0; fb < hand.fingers(); ++fb) {
          if (fb != fa && hand.Reaches(fb, sampled.sample(b).centre_um, 0.0)) {
            grasps.push_back({StartContact{fa, a}, StartContact{fb, b}});
          }
        }
      }
    }
  }
  return grasps;
}

}  // namespace

StudyObject PrepareStudyObject(const ExperimentObject& object, std::span<const Condition> conditions,
                               int threads, const StopCondition& stop,
                               const ProgressFn& progress) {
  const ModelParams& params = object.params;
  ValidateParams(params);
  StudyObject study;
  study.sampled = std::make_shared<const SampledContour>(Contour::Make(object.shape), params);
  study.hand = std::make_shared<const HandModel>(params.hand, params.fingers,
                                                 study.sampled->contour(), params.radius_um,
                                                 params.object_position_um);
  bool with_sticky = false;
  for (const Condition c : conditions) with_sticky |= c == Condition::kSticky;
  const std::uint64_t budget = with_sticky ? kMaxStudyMapsBytes / 2 : kMaxStudyMapsBytes;
  const auto segment = [&](double lo, double hi) -> ProgressFn {
    if (!progress) return {};
    return [&progress, lo, hi](double f) { progress(lo + f * (hi - lo)); };
  };
  const double split = with_sticky ? 0.5 : 1.0;
  study.maps[static_cast<int>(Condition::kNonSticky)] =
      MakeConditionMaps(study.sampled, ConditionParams(object, Condition::kNonSticky), budget,
                        threads, stop, segment(0, split));
  if (with_sticky) {
    study.maps[static_cast<int>(Condition::kSticky)] =
        MakeConditionMaps(study.sampled, ConditionParams(object, Condition::kSticky), budget,
                          threads, stop, segment(split, 1));
  }
  const ConditionMaps& non_sticky = *study.maps[static_cast<int>(Condition::kNonSticky)];
  study.grasps = CandidateGrasps(*non_sticky.lazy, *study.hand);
  if (study.grasps.empty()) {
    throw std::invalid_argument("object '" + object.shape.name +
                                "' has no two-finger initial grasp in the non-sticky I_2 that "
                                "the hand reaches");
  }
  const ConditionMaps& figure_maps =
      with_sticky ? *study.maps[static_cast<int>(Condition::kSticky)] : non_sticky;
  if (figure_maps.d3_share) {
    study.d3_slice_sample = DefaultD3RemovedSample(*figure_maps.d3_share, *study.sampled);
  }
  return study;
}

}  // namespace microdex
