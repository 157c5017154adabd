#pragma once

#include <string>

#include "planner/experiment/experiment_report.h"
#include "planner/figures/canvas.h"

namespace microdex {

/// The paper's Fig. 13 / 14 for one object of a study: per rotation amplitude and
/// condition, the distribution of the costs of the converged trials (a box from the
/// first to the third quartile with the median, whiskers to the extremes, the mean as a
/// black dot, every trial as a small point) and the convergence rate with its 95 %
/// Wilson interval above the box. Sticky in blue, non-sticky in yellow, as in Fig. 11.
/// @throws std::invalid_argument when `object` is not part of the study.
Figure CostDistributionFigure(const ExperimentReport& report, const std::string& object,
                              const std::string& title);

}  // namespace microdex
