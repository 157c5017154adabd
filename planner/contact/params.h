#pragma once

#include <string>
#include <vector>

#include "planner/geometry/sampling.h"
#include "planner/geometry/vec.h"

namespace microdex {

/// How adhesion enters the maps (docs/model.md section 5, options).
enum class AdhesionMode {
  kNominal,    ///< every finger sticks with `pull_off_uN`
  kWorstCase,  ///< D_k counts only the removed finger as sticky (paper VI.C)
};

/// One finger's base: the travel region of its centre in the world frame (an
/// axis-aligned box, as an XY stage gives) and its home position.
struct FingerBase {
  Vec2 home_um;
  Vec2 region_min_um;
  Vec2 region_max_um;
};

/// The hand: no travel limits (`bases` empty) or one base per finger.
struct HandSpec {
  std::string preset = "default";  ///< "default", "triangular", "rectangular" or "custom"
  std::vector<FingerBase> bases;   ///< empty for the default hand
};

/// Every parameter of the planning model (docs/model.md), with its defaults. The keys of
/// the configuration file (docs/formats.md) map one to one onto these fields.
struct ModelParams {
  int fingers = 3;
  double radius_um = 5.0;
  double mu = 0.3;
  double pull_off_uN = 0.6;
  AdhesionMode adhesion = AdhesionMode::kNominal;
  double step_um = 0.25;
  double gap_um = 0.0;
  double corner_deg = 20.0;
  double corner_clearance_um = 0.0;
  double min_margin = 0.0;
  Vec3 w_ext;  ///< (fx_uN, fy_uN, torque_uN_um), object frame
  Vec3 w_sub;  ///< (fx_uN, fy_uN, torque_uN_um), object frame
  double cost_add_um = 150.0;
  double cost_readd_um = 8.0;
  double cost_remove_um = 10.0;
  HandSpec hand;
  Vec2 object_position_um;  ///< where the object frame origin sits in the world
  /// The rotation of the object as placed on a device's stage (degrees,
  /// counter-clockwise, in [-180, 180]): where the simulated stage puts it when not told
  /// otherwise. Plans do not read it: a plan starts from the outline as given, and an
  /// execution plans from the rotation the device's camera measures.
  double object_rotation_deg = 0.0;

  /// The part of the parameters that samples a contour. Implicit so that a
  /// SampledContour is built from the model's parameters directly, while the geometry
  /// layer below stays free of them.
  operator SamplingSpec() const {  // NOLINT(google-explicit-constructor)
    return {.step_um = step_um,
            .radius_um = radius_um,
            .corner_deg = corner_deg,
            .corner_clearance_um = corner_clearance_um};
  }
};

/// The most rotation steps (of step_um / radius_um radians) one full turn may take.
inline constexpr int kMaxRotationStepsPerTurn = 1'000'000;

/// Checks every field of `params`.
/// @throws std::invalid_argument naming the field and its bad value (negative radius
/// or friction, non-positive cost or step, fewer than 2 or more than 5 fingers, a
/// radius so large against the step that a turn takes more than
/// kMaxRotationStepsPerTurn steps, ...).
void ValidateParams(const ModelParams& params);

}  // namespace microdex
