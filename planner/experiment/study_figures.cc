#include "planner/experiment/study_figures.h"

#include <fmt/format.h>

#include "planner/figures/map_figures.h"
#include "planner/figures/parameters_text.h"

namespace microdex {
std::vector<StudyFigure> StudyMapFigures(const ExperimentRun& run, const ExperimentSpec& spec) {
  std::vector<StudyFigure> figures;
  for (std::size_t i = 0; i < spec.objects.size(); ++i) {
    const StudyObject& study = run.objects[i];
    const auto& sticky = study.maps[static_cast<int>(Condition::kSticky)];
    const auto& non_sticky = study.maps[static_cast<int>(Condition::kNonSticky)];
    if (!sticky || !sticky->full || !non_sticky->full) continue;
    const std::string& name = spec.objects[i].shape.name;
    const std::string parameters = "; " + ParametersText(spec.objects[i].params);
    figures.push_back({name, "_m2_overlay",
                       M2OverlayFigure(*sticky->full, *non_sticky->full,
                                       "M_2 of " + name + ": sticky vs non-sticky" + parameters)});
    if (study.d3_slice_sample >= 0 && sticky->d3_share) {
      const int removed = study.d3_slice_sample;
      const std::string title =
          name + ": D_3 at s = " + fmt::format("{:.1f}", study.sampled->sample(removed).s_um) + " um (" +
          fmt::format("{:.1f}", 100 * sticky->d3_share->per_sample[removed].fraction()) + " % of M_2)" +
          parameters;
      figures.push_back({name, "_d3_slice_" + std::to_string(removed),
                         D3SliceFigure(*sticky->full, &*non_sticky->full, removed, title)});
    }
  }
  return figures;
}

}  // namespace microdex
