#pragma once

#include <optional>
#include <span>
#include <vector>

#include "planner/geometry/contour.h"
#include "planner/geometry/pose.h"
#include "planner/geometry/vec.h"

namespace microdex::device {

/// A quasi-static object held by adhesive fingers, for simulation (issue 6, item 3).
/// Its pose follows from the real finger motions by exact no-slip rolling with the
/// TRUE finger radius r.
///
/// A finger centre touching the object lies on the offset curve O of the contour at
/// distance r (edges shifted by r along their outward normals, arcs of radius r at
/// convex vertices), parametrised by its arc length lambda (counter-clockwise). The
/// fingers do not rotate. Rolling without slip, the contact point on the finger and
/// on the object have the same velocity; for an object rotation dtheta this moves the
/// contact so that lambda changes by exactly
///     dlambda = -r dtheta:
/// - on an edge the finger's material point at the contact turns with the object's
///   rotation relative to the finger, so the contact moves along the edge by
///   ds = -r dtheta, and O is a translate of the edge there (dlambda = ds);
/// - at a convex vertex the contact stays on the vertex (ds = 0) while the normal
///   turns by -dtheta relative to the object (the finger rolls over the corner), so
///   the centre moves on the offset arc of radius r by r (-dtheta);
/// - on a smooth arc of curvature kappa the contact moves by ds = -dtheta / (kappa +
///   1/r) (the rolling condition for two curves of curvatures kappa and 1/r) and the
///   offset curve's length element is dlambda = (1 + r kappa) ds = -r dtheta.
/// So finger i engaged at lambda_i0 when the object's rotation was theta_i0 is at
/// O(lambda_i0 - r (theta - theta_i0)) in the object frame.
///
/// `Update` fits the pose to the contacts: with two or more engaged fingers it solves
///     min over (x, y, theta) of sum_i |Pose(x, y, theta).Apply(O(lambda_i)) - f_i|^2
/// by Gauss-Newton from the previous pose; with fewer the object rests (pose
/// unchanged). A finger that becomes engaged takes the point of O closest to its
/// centre (object frame) as its lambda_i0; one that disengages drops its contact.
class SimulatedObject {
 public:
  /// @throws std::invalid_argument for a non-positive radius.
  SimulatedObject(const Contour& object, double true_finger_radius_um, Pose2 initial_pose);

  /// The fingers' world centres and engaged flags (one each per finger) after the
  /// motion of one period. Engaged fingers beyond the second over-constrain the fit
  /// (least squares).
  /// @throws std::invalid_argument when the counts differ.
  void Update(std::span<const Vec2> finger_world_um, const std::vector<bool>& engaged);

  /// The object's true pose (object frame to world).
  const Pose2& pose() const { return pose_; }
  /// The RMS residual of the last fit, um (0 with fewer than two contacts).
  double fit_residual_um() const { return residual_um_; }
  /// The offset curve's length, um.
  double offset_length_um() const { return offset_length_; }
  /// The object-frame point of the offset curve at arc length `lambda_um` (modulo
  /// the length).
  Vec2 OffsetPoint(double lambda_um) const;
  /// The arc length of the offset-curve point closest to `object_point_um`.
  double ClosestLambda(Vec2 object_point_um) const;

 private:
  struct Contact {
    double lambda0_um = 0;
    double theta0_rad = 0;
  };
  void Fit(std::span<const Vec2> finger_world_um);

  double radius_um_;
  std::vector<Vec2> offset_;        // closed polyline (last point == first)
  std::vector<double> cumulative_;  // arc length at each point of offset_
  double offset_length_ = 0;
  Pose2 pose_;
  std::vector<std::optional<Contact>> contacts_;
  double residual_um_ = 0;
};

}  // namespace microdex::device
