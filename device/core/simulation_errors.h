#pragma once

#include <cstdint>

namespace microdex::device {

/// The error sources of a simulated execution (issue 6, defaults from the paper's
/// setup): the true finger radius is `finger_radius_scale` times the planned one; the
/// stage-to-world calibration is off by a scale of `1 + calibration_scale_error` and a
/// rotation of `calibration_rotation_deg` about the stage origin; each move lands
/// within a Gaussian repeatability of `repeatability_fraction_of_radius` times the
/// planned radius (the paper's 1.5 um on 0.5 mm fingers is 0.3 %); `seed` drives the
/// noise.
struct SimulationErrors {
  double finger_radius_scale = 1.02;
  double calibration_scale_error = 0.005;
  double calibration_rotation_deg = 0.2;
  double repeatability_fraction_of_radius = 0.003;
  std::uint64_t seed = 1;

  /// No error at all: true radius = planned, perfect calibration, exact stage.
  static SimulationErrors None() { return {1.0, 0.0, 0.0, 0.0, 1}; }
};

}  // namespace microdex::device
