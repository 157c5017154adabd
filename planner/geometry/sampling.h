#pragma once

#include <vector>

#include "planner/geometry/contour.h"
#include "planner/geometry/vec.h"

namespace microdex {

/// One sample of the discrete regular sampling (docs/model.md sections 2 and 3).
struct Sample {
  double s_um = 0;       ///< curvilinear abscissa, counter-clockwise from vertex 0
  Vec2 point_um;         ///< p_j, object frame
  Vec2 tangent;          ///< t_j, unit, counter-clockwise
  Vec2 normal;           ///< n_j = (t_y, -t_x), outward unit normal
  Vec2 centre_um;        ///< c_j = p_j + r n_j, the finger centre touching here
  int edge = 0;          ///< the contour edge [v_i, v_(i+1)) that holds the sample
  bool vertex = false;   ///< a vertex sample: never touched (paper IV.B.2)
  bool admissible = false;  ///< not a vertex sample and the finger disc stays outside
};

/// What the sampling of a contour takes from the model's parameters (ModelParams
/// converts to it): the requested step, the finger radius, and which vertices are
/// corners and how far around them no finger may touch.
struct SamplingSpec {
  double step_um = 0;              ///< requested step; the actual one is L / S
  double radius_um = 0;            ///< finger radius r
  double corner_deg = 0;           ///< a vertex turning more than this is a corner
  double corner_clearance_um = 0;  ///< samples this close to a corner are vertex samples
};

/// The sampled contour: S samples at step d = L / S, with the finger radius that
/// decided their admissibility.
class SampledContour {
 public:
  /// Samples `contour` with the step, radius, corner angle and clearance of `spec`.
  /// @throws std::invalid_argument when the step gives more than `limits.max_samples`
  /// samples, naming the step and the count.
  SampledContour(Contour contour, const SamplingSpec& spec, const ContourLimits& limits = {});

  const Contour& contour() const { return contour_; }
  const std::vector<Sample>& samples() const { return samples_; }
  const Sample& sample(int j) const { return samples_[j]; }
  int size() const { return static_cast<int>(samples_.size()); }
  /// The actual step d = L / S.
  double step_um() const { return step_um_; }
  double radius_um() const { return radius_um_; }
  /// Sample index `j` taken modulo S (for rolling).
  int Wrap(int j) const { return ((j % size()) + size()) % size(); }

 private:
  Contour contour_;
  std::vector<Sample> samples_;
  double step_um_ = 0;
  double radius_um_ = 0;
};

}  // namespace microdex
