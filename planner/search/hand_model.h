#pragma once

#include <vector>

#include "planner/geometry/contour.h"
#include "planner/geometry/vec.h"
#include "planner/contact/params.h"

namespace microdex {

/// The hand's geometry (docs/model.md section 6, hand geometry): per finger an
/// axis-aligned travel box for its centre in the world frame and a home position,
/// with the object frame placed at `object_position_um` (o) and rotated by the plan.
///
/// Presets scale with `R = L_c + r` (every contact centre lies within R of o);
/// `u(a)` is the unit vector at angle a and finger f's base angle is
/// `a_f = 90 + 360 f / N` degrees (90, 210, 330 for N = 3):
/// - "default": unlimited travel; home at `o + (1.5 L_c + 4 r) u(a_f)`.
/// - "triangular": a box centred at `o + 0.75 R u(a_f)` with half-width `1.5 R` on
///   both axes (it covers its side of the object and reaches past o, so grasps
///   across the object are reachable but the far side is not); home at
///   `o + 1.5 R u(a_f)`.
/// - "rectangular": the first ceil(N / 2) fingers on a left stage, the others on a
///   right one (two opposite sides of a rectangle); boxes centred at
///   `o + (-0.75 R, 0)` (left) and `o + (0.75 R, 0)` (right) with half-width `1.5 R`;
///   homes at x = -1.5 R (left) or 1.5 R (right), spread over y in [-0.75 R, 0.75 R]
///   from the top (for N = 3: `(-1.5 R, 0.75 R)`, `(-1.5 R, -0.75 R)`, `(1.5 R, 0)`).
/// - "custom", or any preset whose `bases` are already given: `spec.bases`.
class HandModel {
 public:
  /// Expands `spec` for `fingers` fingers around `contour`.
  /// @throws std::invalid_argument for an unknown preset, a custom hand whose bases
  /// count differs from `fingers`, a region whose min exceeds its max, a home
  /// outside its region, or a non-positive radius.
  HandModel(const HandSpec& spec, int fingers, const Contour& contour, double radius_um,
            Vec2 object_position_um);

  int fingers() const { return static_cast<int>(bases_.size()); }
  /// True for the default hand: no travel limits.
  bool unlimited() const { return unlimited_; }
  /// The expanded bases (regions are infinite for the default hand).
  const std::vector<FingerBase>& bases() const { return bases_; }
  Vec2 object_position_um() const { return object_position_um_; }
  double radius_um() const { return radius_um_; }

  /// Whether finger `f`'s centre at `centre_object_um` (object frame) lies in its
  /// travel region when the object is rotated by theta_rad (CCW) and placed at the
  /// object position.
  bool Reaches(int finger, Vec2 centre_object_um, double theta_rad) const;
  /// Whether the world point `world_um` lies in finger `f`'s travel region.
  bool ReachesWorld(int finger, Vec2 world_um) const;
  /// Rotates CCW by theta, then translates by the object position.
  Vec2 ToWorld(Vec2 object_um, double theta_rad) const;
  /// The inverse of `ToWorld`.
  Vec2 ToObject(Vec2 world_um, double theta_rad) const;
  /// Finger `f`'s home position, world frame.
  Vec2 HomeWorld(int finger) const;

 private:
  std::vector<FingerBase> bases_;
  Vec2 object_position_um_;
  double radius_um_ = 0;
  bool unlimited_ = true;
};

}  // namespace microdex
