#pragma once

#include <array>
#include <string>
#include <vector>

#include "planner/geometry/sampling.h"
#include "planner/figures/canvas.h"
#include "planner/contact/params.h"
#include "planner/search/hand_model.h"
#include "planner/search/plan.h"

namespace microdex {

/// One side of a comparison of two plans of the same rotation: its label ("sticky",
/// "non-sticky", a configuration's name), the plan, and the parameters, sampling and
/// hand it was planned with.
struct ComparedPlan {
  std::string label;
  Plan plan;
  ModelParams params;
  SampledContour sampled;
  HandModel hand;
};

/// The rows of the comparison table: a header row ("", the two labels), then status,
/// cost, rolls, adds, re-adds, removes, gaiting steps, smallest margin, largest contact
/// drift and expansions, each with the two plans' values as `plan` prints them ("-"
/// where a plan was not found).
std::vector<std::array<std::string, 3>> ComparisonRows(const ComparedPlan& first,
                                                       const ComparedPlan& second);

/// The table as text, one row a line, columns padded to their widest cell.
std::string ComparisonTableText(const std::vector<std::array<std::string, 3>>& rows);

/// The two storyboards side by side (each as StoryboardFigure draws it, titled with
/// its label and parameters; "no plan" and the status where a plan was not found),
/// a title naming the object and both labels, and the comparison table below.
/// @throws std::invalid_argument as StoryboardFigure does.
Figure ComparisonFigure(const std::string& object_name, const ComparedPlan& first,
                        const ComparedPlan& second);

}  // namespace microdex
