#pragma once

#include "planner/geometry/sampling.h"

namespace microdex {

/// The contour's curvature at sample `j` (1/um, positive where convex), estimated as
/// the polyline's turning within (s_j - d/2, s_j + d/2] divided by the step d. It is
/// exactly zero on straight edges: no polygon corner falls in that window of an
/// admissible sample, since the sample nearest a corner is a vertex sample.
double SampleCurvature(const SampledContour& sampled, int j);

/// How far a contact at sample `j` truly moves along the contour in one rolling step
/// (MODEL.md section 6): dtheta / (kappa + 1/r) with dtheta = d / r. The model moves it
/// by d; the difference is the drift that plans report.
double RollAdvanceUm(const SampledContour& sampled, int j);

}  // namespace microdex
