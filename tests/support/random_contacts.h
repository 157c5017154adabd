#pragma once

#include <memory>
#include <random>
#include <vector>

#include "planner/contact/grasp_model.h"
#include "planner/geometry/contour.h"
#include "planner/geometry/sampling.h"
#include "planner/contact/params.h"

namespace microdex::test {

/// A random star-shaped object around the origin (so never self-intersecting): a
/// polygon of 5 to 9 vertices 30 to 120 um from the centre, or a curve of 400 points
/// with a smooth random radius between 25 and 95 um.
ObjectShape RandomStarShape(ContourKind kind, std::mt19937_64& rng);

/// `shape` sampled under `params` with the step chosen so that the contour has
/// `samples` samples (`params.step_um` is ignored).
std::shared_ptr<const SampledContour> SampledWithSamples(const ObjectShape& shape,
                                                         ModelParams params, int samples);

/// A grasp model of `shape` under `params`, with the step chosen so that the contour
/// has `samples` samples (`params.step_um` is ignored).
std::shared_ptr<const GraspModel> ModelWithSamples(const ObjectShape& shape, ModelParams params,
                                                   int samples);

/// A uniformly random geometrically admissible set of `k` distinct samples, or an
/// empty vector when 1000 draws found none.
std::vector<int> RandomAdmissibleSet(const GraspModel& model, int k, std::mt19937_64& rng);

/// A random wrench (fx_uN, fy_uN, torque_uN_um), forces up to `force_uN` per
/// component and torque up to `force_uN * lc_um`.
Vec3 RandomWrench(double force_uN, double lc_um, std::mt19937_64& rng);

}  // namespace microdex::test
