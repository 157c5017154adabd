#include "device/core/simulated_object.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "planner/trajectory/rolling_path.h"

namespace microdex::device {
namespace {

constexpr int kMaxFitIterations = 20;
constexpr double kFitTolerance = 1e-12;

// The offset curve once around, as a closed polyline starting mid-way along edge 0
// (so that the seam is on an edge, not at a vertex).
std::vector<Vec2> OffsetCurve(const Contour& contour, double radius_um) {
  const double start = 0.5 * contour.vertex_abscissa_um(1);
  std::vector<Vec2> curve = RollingCentrePath(contour, radius_um, start, contour.perimeter_um());
  if (Norm(curve.back() - curve.front()) > 1e-9) curve.push_back(curve.front());
  curve.back() = curve.front();
  return curve;
}

// Solves the symmetric 3 x 3 system a x = b by Cramer's rule; false when singular.
bool Solve3(const double a[3][3], const double b[3], double x[3]) {
  const auto det = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det(a);
  if (!(std::abs(d) > 1e-300)) return false;
  for (int c = 0; c < 3; ++c) {
    double m[3][3];
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) m[i][j] = j == c ? b[i] : a[i][j];
    }
    x[c] = det(m) / d;
  }
  return true;
}

// Finds the segment [i, i + 1] of the offset polyline that holds lambda (wrapped).
std::size_t SegmentAt(const std::vector<double>& cumulative, double& lambda, double length) {
  lambda = std::fmod(lambda, length);
  if (lambda < 0) lambda += length;
  const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), lambda);
  const std::size_t i = static_cast<std::size_t>(it - cumulative.begin());
  return std::clamp<std::size_t>(i, 1, cumulative.size() - 1) - 1;
}

}  // namespace

SimulatedObject::SimulatedObject(const Contour& object, double true_finger_radius_um,
                                 Pose2 initial_pose)
    : radius_um_(true_finger_radius_um), pose_(initial_pose) {
  if (!(true_finger_radius_um > 0) || !std::isfinite(true_finger_radius_um)) {
    throw std::invalid_argument(fmt::format(
        "the true finger radius must be positive, got {:g} um", true_finger_radius_um));
  }
  offset_ = OffsetCurve(object, radius_um_);
  cumulative_.push_back(0);
  for (std::size_t i = 1; i < offset_.size(); ++i) {
    cumulative_.push_back(cumulative_.back() + Norm(offset_[i] - offset_[i - 1]));
  }
  offset_length_ = cumulative_.back();
}

Vec2 SimulatedObject::OffsetPoint(double lambda_um) const {
  const std::size_t i = SegmentAt(cumulative_, lambda_um, offset_length_);
  const double length = cumulative_[i + 1] - cumulative_[i];
  const double f = length > 0 ? (lambda_um - cumulative_[i]) / length : 0.0;
  return offset_[i] + f * (offset_[i + 1] - offset_[i]);
}

double SimulatedObject::ClosestLambda(Vec2 object_point_um) const {
  double best = std::numeric_limits<double>::infinity(), best_lambda = 0;
  for (std::size_t i = 0; i + 1 < offset_.size(); ++i) {
    const Vec2 a = offset_[i], ab = offset_[i + 1] - offset_[i];
    const double length2 = Dot(ab, ab);
    const double f =
        length2 > 0 ? std::clamp(Dot(object_point_um - a, ab) / length2, 0.0, 1.0) : 0.0;
    const double d = Norm(object_point_um - (a + f * ab));
    if (d < best) {
      best = d;
      best_lambda = cumulative_[i] + f * (cumulative_[i + 1] - cumulative_[i]);
    }
  }
  return best_lambda;
}

void SimulatedObject::Update(std::span<const Vec2> finger_world_um,
                             const std::vector<bool>& engaged) {
  if (finger_world_um.size() != engaged.size()) {
    throw std::invalid_argument(fmt::format("{} finger positions but {} engaged flags",
                                                     finger_world_um.size(), engaged.size()));
  }
  contacts_.resize(engaged.size());
  int count = 0;
  for (std::size_t f = 0; f < engaged.size(); ++f) {
    if (!engaged[f]) {
      contacts_[f].reset();
      continue;
    }
    if (!contacts_[f]) {
      contacts_[f] =
          Contact{ClosestLambda(pose_.ApplyInverse(finger_world_um[f])), pose_.theta_rad};
    }
    ++count;
  }
  residual_um_ = 0;
  if (count >= 2) Fit(finger_world_um);
}

// Gauss-Newton on (x, y, theta) from the current pose (see the class comment).
void SimulatedObject::Fit(std::span<const Vec2> finger_world_um) {
  for (int iteration = 0; iteration < kMaxFitIterations; ++iteration) {
    double jtj[3][3] = {}, jtr[3] = {}, sum2 = 0;
    int count = 0;
    for (std::size_t f = 0; f < contacts_.size(); ++f) {
      if (!contacts_[f]) continue;
      double lambda =
          contacts_[f]->lambda0_um - radius_um_ * (pose_.theta_rad - contacts_[f]->theta0_rad);
      const Vec2 o = OffsetPoint(lambda);
      const std::size_t i = SegmentAt(cumulative_, lambda, offset_length_);
      const Vec2 chord = offset_[i + 1] - offset_[i];
      const Vec2 tangent = Norm(chord) > 0 ? (1.0 / Norm(chord)) * chord : Vec2{};
      const Vec2 residual = pose_.Apply(o) - finger_world_um[f];
      // d/dtheta of R(theta) O(lambda(theta)): the rotation's and the rolling's part.
      const Vec2 d_theta = Rotate(o, pose_.theta_rad + 0.5 * std::numbers::pi) +
                           (-radius_um_) * Rotate(tangent, pose_.theta_rad);
      const double rows[2][3] = {{1, 0, d_theta.x}, {0, 1, d_theta.y}};
      const double res[2] = {residual.x, residual.y};
      for (int r = 0; r < 2; ++r) {
        for (int a = 0; a < 3; ++a) {
          jtr[a] += rows[r][a] * res[r];
          for (int b = 0; b < 3; ++b) jtj[a][b] += rows[r][a] * rows[r][b];
        }
      }
      sum2 += Dot(residual, residual);
      ++count;
    }
    residual_um_ = std::sqrt(sum2 / count);
    double step[3];
    if (!Solve3(jtj, jtr, step)) return;
    pose_.position_um = pose_.position_um - Vec2{step[0], step[1]};
    pose_.theta_rad -= step[2];
    if (std::abs(step[0]) + std::abs(step[1]) + std::abs(step[2]) * offset_length_ <
        kFitTolerance * offset_length_) {
      break;
    }
  }
}

}  // namespace microdex::device
