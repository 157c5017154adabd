#include "planner/geometry/symmetry.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

namespace microdex {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

// Whether `contour` rotated by `theta_rad` lies within `tolerance_um` of itself,
// judged on the rotated vertices and edge midpoints.
bool MapsOntoItself(const Contour& contour, const std::vector<Vec2>& probes, double theta_rad,
                    double tolerance_um) {
  for (Vec2 p : probes) {
    if (contour.DistanceTo(Rotate(p, theta_rad)) > tolerance_um) return false;
  }
  return true;
}

}  // namespace

double RotationalSymmetry::period_rad() const { return order == 0 ? 0.0 : kTwoPi / order; }

double RotationalSymmetry::Reduce(double theta_rad) const {
  if (continuous()) return 0.0;
  const double period = period_rad();
  return theta_rad - period * std::floor(theta_rad / period + 0.5);
}

double RotationalSymmetry::Nearest(double theta_rad, double reference_rad) const {
  if (continuous()) return reference_rad;
  const double period = period_rad();
  return theta_rad + period * std::round((reference_rad - theta_rad) / period);
}

std::string RotationalSymmetry::Describe() const {
  if (continuous()) return "every rotation";
  if (order == 1) return "none";
  char text[48];
  std::snprintf(text, sizeof(text), "modulo %g deg", 360.0 / order);
  return text;
}

RotationalSymmetry SymmetryOf(const Contour& contour, int max_order, double tolerance_fraction) {
  const std::vector<Vec2>& points = contour.points();
  std::vector<Vec2> probes;
  for (size_t i = 0; i < points.size(); ++i) {
    probes.push_back(points[i]);
    probes.push_back(0.5 * (points[i] + points[(i + 1) % points.size()]));
  }
  const double tolerance_um = tolerance_fraction * contour.characteristic_length_um();
  constexpr double kDegToRad = std::numbers::pi / 180.0;
  if (MapsOntoItself(contour, probes, 7.3 * kDegToRad, tolerance_um) &&
      MapsOntoItself(contour, probes, 31.9 * kDegToRad, tolerance_um)) {
    return {0};
  }
  for (int n = max_order; n >= 2; --n) {
    if (MapsOntoItself(contour, probes, kTwoPi / n, tolerance_um)) return {n};
  }
  return {1};
}

}  // namespace microdex
