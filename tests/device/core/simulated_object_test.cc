#include "device/core/simulated_object.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "planner/io/builtin_objects.h"

namespace microdex::device {
namespace {

constexpr double kPi = std::numbers::pi;

Contour Square(double half_um) {
  return Contour::Make(
      {"square",
       ContourKind::kPolygon,
       {{-half_um, -half_um}, {half_um, -half_um}, {half_um, half_um}, {-half_um, half_um}}});
}

Vec2 Polar(double radius, double angle) {
  return {radius * std::cos(angle), radius * std::sin(angle)};
}

TEST(SimulatedObject, OffsetCurveOfAConvexPolygonIsPerimeterPlusACircle) {
  const Contour square = Square(20);
  const SimulatedObject object(square, 5.0, {});
  EXPECT_NEAR(object.offset_length_um(), 160.0 + 2 * kPi * 5.0, 2 * kPi * 5.0 * 1e-4);
  // Mid-edge points of the offset curve lie r outside the edges.
  const double lambda = object.ClosestLambda({0, 25});
  EXPECT_NEAR(object.OffsetPoint(lambda).y, 25.0, 1e-9);
}

// A square between a finger on its top edge and one on its bottom edge. Rolling
// without slip, a non-rotating finger on an edge moves along it by r theta relative to
// the object (a wheel turning clockwise relative to the ground rolls to the right),
// so the top centre is R(theta) (r theta, a + r) and the bottom one R(theta)
// (-r theta, -(a + r)). Commanding those, the object must turn by theta about its
// centre.
TEST(SimulatedObject, SquareRolledOnItsEdgesTurnsAsNoSlipRollingSays) {
  const double a = 20, r = 5;
  SimulatedObject object(Square(a), r, {});
  const std::vector<bool> engaged{true, true};
  for (int i = 0; i <= 100; ++i) {
    const double theta = 0.4 * i / 100;
    const std::vector<Vec2> fingers{Rotate({r * theta, a + r}, theta),
                                    Rotate({-r * theta, -(a + r)}, theta)};
    object.Update(fingers, engaged);
  }
  EXPECT_NEAR(object.pose().theta_rad, 0.4, 1e-9);
  EXPECT_NEAR(object.pose().position_um.x, 0.0, 1e-9);
  EXPECT_NEAR(object.pose().position_um.y, 0.0, 1e-9);
  EXPECT_LT(object.fit_residual_um(), 1e-9);
}

// The same motion planned for radius r but with fingers of true radius r' = r + dr.
// By symmetry the object stays centred and turns by phi; in its frame the top
// finger's residual is e = (r' phi, a + r') - R(delta) (r theta, a + r) with delta =
// theta - phi: to first order e_x = a theta - (a - dr) phi and e_y = dr (the fingers
// squeeze). The fit's stationarity, e_x de_x/dphi + e_y de_y/dphi = 0 with de_x/dphi
// = -(a - dr) and de_y/dphi = r theta, gives e_x = dr r theta / a, so phi = theta (1 +
// dr (a - r) / a^2) to first order in dr: a larger finger over-rotates the object
// (for a > r).
TEST(SimulatedObject, LargerTrueRadiusOverRotatesASquare) {
  const double a = 20, r = 5, dr = 0.1;
  SimulatedObject object(Square(a), r + dr, {{0, 0}, 0});
  const std::vector<bool> engaged{true, true};
  const double theta_end = 0.1;
  for (int i = 0; i <= 100; ++i) {
    const double theta = theta_end * i / 100;
    const std::vector<Vec2> fingers{Rotate({r * theta, a + r}, theta),
                                    Rotate({-r * theta, -(a + r)}, theta)};
    object.Update(fingers, engaged);
  }
  const double predicted = theta_end * (1 + dr * (a - r) / (a * a));
  EXPECT_GT(object.pose().theta_rad, theta_end);
  EXPECT_NEAR(object.pose().theta_rad - theta_end, predicted - theta_end,
              0.05 * (predicted - theta_end));
}

// A disk of radius R (the built-in, 720 points) between fingers that move on the
// circle of radius R + r about its centre by the angle psi: the finger's angle in the
// object frame changes by psi - theta, so lambda changes by (R + r)(psi - theta), and
// no-slip rolling (dlambda = -r dtheta) gives theta = psi (R + r) / R.
TEST(SimulatedObject, DiskTurnsByPsiTimesROverCurvatureRadius) {
  const double big_r = 50, r = 5;
  SimulatedObject object(Contour::Make(BuiltinObject("disk")), r, {});
  const std::vector<bool> engaged{true, true};
  const double psi_end = 0.5;
  for (int i = 0; i <= 200; ++i) {
    const double psi = psi_end * i / 200;
    const std::vector<Vec2> fingers{Polar(big_r + r, kPi / 2 + psi),
                                    Polar(big_r + r, -kPi / 2 + psi)};
    object.Update(fingers, engaged);
  }
  EXPECT_NEAR(object.pose().theta_rad, psi_end * (big_r + r) / big_r, 2e-4);
  EXPECT_NEAR(Norm(object.pose().position_um), 0.0, 1e-3);
}

// At a convex vertex the contact stays on the vertex while the finger rolls over it:
// the centre is R(theta) v + r n with n fixed in the world (the normal turns by
// -theta relative to the object). Fingers on two opposite corners of a square moved
// that way turn it by theta.
TEST(SimulatedObject, FingersRollingOverCornersTurnTheObjectWithTheCorners) {
  const double a = 20, r = 5;
  SimulatedObject object(Square(a), r, {});
  const Vec2 v1{a, a}, v2{-a, -a};
  const Vec2 n1 = (1.0 / std::sqrt(2.0)) * Vec2{1, 1};
  const std::vector<bool> engaged{true, true};
  for (int i = 0; i <= 100; ++i) {
    const double theta = 0.5 * i / 100;
    const std::vector<Vec2> fingers{Rotate(v1, theta) + r * n1, Rotate(v2, theta) - r * n1};
    object.Update(fingers, engaged);
  }
  EXPECT_NEAR(object.pose().theta_rad, 0.5, 1e-4);
  EXPECT_NEAR(Norm(object.pose().position_um), 0.0, 1e-4);
}

TEST(SimulatedObject, RestsWithFewerThanTwoContacts) {
  SimulatedObject object(Square(20), 5, {{1, 2}, 0.3});
  object.Update(std::vector<Vec2>{{0, 40}, {0, -40}}, {true, false});
  object.Update(std::vector<Vec2>{{30, 60}, {0, -40}}, {true, false});
  EXPECT_EQ(object.pose().position_um, (Vec2{1, 2}));
  EXPECT_EQ(object.pose().theta_rad, 0.3);
}

// Verifies that a finger that leaves drops its contact: engaged again elsewhere it
// takes the offset-curve point there, and the object does not jump.
TEST(SimulatedObject, ReengagedFingerTakesANewContact) {
  const double a = 20, r = 5;
  SimulatedObject object(Square(a), r, {});
  const std::vector<Vec2> start{{0, a + r}, {0, -(a + r)}, {a + r, 0}};
  object.Update(start, {true, true, false});
  object.Update(start, {true, true, true});
  object.Update(start, {false, true, true});
  // Finger 0 goes to another place of the top edge and engages there.
  const std::vector<Vec2> moved{{7, a + r}, {0, -(a + r)}, {a + r, 0}};
  object.Update(moved, {false, true, true});
  object.Update(moved, {true, true, true});
  EXPECT_NEAR(object.pose().theta_rad, 0.0, 1e-12);
  EXPECT_NEAR(Norm(object.pose().position_um), 0.0, 1e-12);
}

TEST(SimulatedObject, RejectsBadInput) {
  EXPECT_THROW(SimulatedObject(Square(20), 0.0, {}), std::invalid_argument);
  SimulatedObject object(Square(20), 5, {});
  EXPECT_THROW(object.Update(std::vector<Vec2>{{0, 0}}, {true, true}), std::invalid_argument);
}

}  // namespace
}  // namespace microdex::device
