#pragma once

#include <string>
#include <vector>

#include "planner/experiment/experiment_spec.h"
#include "planner/experiment/run_experiment.h"
#include "planner/figures/canvas.h"

namespace microdex {

/// A map figure of a study: the object it shows and the suffix of its file name
/// (written as <file stem of the object><suffix>.png and .svg).
struct StudyFigure {
  std::string object;
  std::string suffix;
  Figure figure;
};

/// The map figures of a complete run (the paper's Fig. 11 and 12), for every object
/// whose full maps the run holds under both conditions: the M_2 overlay of sticky
/// against non-sticky and, with D_3, the slice at the object's `d3_slice_sample`.
/// The figures draw from `run`, which must outlive them.
std::vector<StudyFigure> StudyMapFigures(const ExperimentRun& run, const ExperimentSpec& spec);

}  // namespace microdex
