#include "device/core/sim_execution.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tests/device/core/scenario_plans.h"

namespace microdex::device {
namespace {

using testing::PlanScenario;
using testing::Scenario;

ExecutionResult Execute(const Scenario& s, ExecutionMode mode, const SimulationErrors& errors,
                        TrajectoryOptions trajectory = {}) {
  ExecutionOptions options;
  options.mode = mode;
  options.errors = errors;
  options.trajectory = trajectory;
  return ExecuteInSimulation(s.plan, *s.sampled, s.hand, options, NoisyTruthPoseSource(0, 0, 1));
}

// Where closed loop should end (issue 6): at the requested rotation when the plan's
// last roll, one rotation step, overshoots it (the roll is shortened); otherwise at
// the plan's reached rotation (a roll is never extended).
double ClosedLoopEndDeg(const Plan& plan) {
  const double reached = plan.rotation_deg_reached, requested = plan.rotation_deg_requested;
  const double before = reached - std::copysign(plan.rotation_step_deg, reached);
  return std::min(before, reached) <= requested && requested <= std::max(before, reached)
             ? requested
             : reached;
}

const Scenario& Polygon() {
  static const Scenario kScenario = PlanScenario("polygon");
  return kScenario;
}

const Scenario& Arbitrary() {
  static const Scenario kScenario = PlanScenario("arbitrary");
  return kScenario;
}

// Verifies that without error sources a polygon (contacts on edges, where the plan's
// rolling, ds = -r dtheta, is exact no-slip rolling) turns exactly as planned open
// loop, and closed loop to where it should end (ClosedLoopEndDeg).
TEST(ExecuteInSimulation, PolygonWithoutErrorsTurnsAsPlanned) {
  for (ExecutionMode mode : {ExecutionMode::kOpenLoop, ExecutionMode::kClosedLoop}) {
    const ExecutionResult r = Execute(Polygon(), mode, SimulationErrors::None());
    ASSERT_TRUE(r.completed) << r.reason;
    EXPECT_EQ(r.steps.size(), Polygon().plan.steps.size());
    EXPECT_NEAR(r.true_final_deg,
                mode == ExecutionMode::kOpenLoop ? Polygon().plan.rotation_deg_reached
                                                 : ClosedLoopEndDeg(Polygon().plan),
                1e-3)
        << ToString(mode);
    EXPECT_EQ(r.tracked_final_deg, r.true_final_deg);
  }
}

// Verifies the trace that ExecutionFigure draws: the planned reference runs from 0 to
// the plan's reached rotation over the planned duration, the tracked poses are in
// time order, start at 0 and end at the tracked final rotation; without errors the
// polygon's object stays where it was placed, so its displacement stays 0.
TEST(ExecuteInSimulation, TraceHoldsThePlannedAndTrackedPosesOverTime) {
  const ExecutionResult r = Execute(Polygon(), ExecutionMode::kOpenLoop, SimulationErrors::None());
  ASSERT_TRUE(r.completed) << r.reason;
  const ExecutionTrace& trace = r.trace;
  ASSERT_GE(trace.planned.size(), 2u);
  ASSERT_GE(trace.tracked.size(), Polygon().plan.steps.size());
  EXPECT_EQ(trace.planned.front().rotation_deg, 0.0);
  EXPECT_NEAR(trace.planned.back().rotation_deg, Polygon().plan.rotation_deg_reached, 1e-9);
  EXPECT_EQ(trace.tracked.front().time_s, 0.0);
  EXPECT_NEAR(trace.tracked.front().rotation_deg, 0.0, 1e-9);
  EXPECT_EQ(trace.tracked.back().rotation_deg, r.tracked_final_deg);
  EXPECT_NEAR(trace.tracked.back().time_s, r.duration_s, 1e-9);
  for (std::size_t i = 1; i < trace.tracked.size(); ++i) {
    EXPECT_GE(trace.tracked[i].time_s, trace.tracked[i - 1].time_s) << i;
    EXPECT_NEAR(Norm(trace.tracked[i].position_um), 0.0, 0.05) << i;
  }
  // The follower runs the planned frames at their own times: the same duration.
  EXPECT_NEAR(trace.planned.back().time_s, r.duration_s, 0.05 * r.duration_s);
}

// Verifies issue 6's request without error sources: the arbitrary object's plan
// reaches 137.4 deg for the 132 requested (rotation step d / r = 11.46 deg); closed
// loop shortens the last roll and ends at 132 deg.
TEST(ExecuteInSimulation, ArbitraryWithoutErrorsClosedLoopEndsAtTheRequestedRotation) {
  const Plan& plan = Arbitrary().plan;
  ASSERT_EQ(plan.rotation_deg_requested, 132.0);
  ASSERT_GT(plan.rotation_deg_reached - plan.rotation_deg_requested, 1.0);
  const ExecutionResult r =
      Execute(Arbitrary(), ExecutionMode::kClosedLoop, SimulationErrors::None());
  ASSERT_TRUE(r.completed) << r.reason;
  EXPECT_NEAR(r.true_final_deg, 132.0, 0.01);
  EXPECT_LE(r.ErrorVsRequestedPercent(), 0.01);
}

// A disk of radius R rolled by the plan: the plan moves each contact by r dtheta along
// the contour, so the centre turns about the disk's centre by dtheta r / R relative to
// it, and by psi = dtheta (R - r) / R in the world. Exact rolling turns the disk by
// psi (R + r) / R for that (SimulatedObject's disk test): the open loop under-rotates
// by the factor 1 - (r / R)^2 (seen within 3e-4 of it: the disk is a 720-gon). Closed
// loop rolls exactly and reaches the plan.
TEST(ExecuteInSimulation, DiskWithoutErrorsUnderRotatesOpenLoopByRadiusRatioSquared) {
  const Scenario disk = PlanScenario("disk");
  ASSERT_EQ(disk.plan.status, PlanStatus::kFound);
  const double ratio = disk.params.radius_um / 50.0;
  const double planned = disk.plan.rotation_deg_reached;
  const ExecutionResult open = Execute(disk, ExecutionMode::kOpenLoop, SimulationErrors::None());
  ASSERT_TRUE(open.completed) << open.reason;
  EXPECT_NEAR(open.true_final_deg / planned, 1 - ratio * ratio, 5e-4);
  const ExecutionResult closed =
      Execute(disk, ExecutionMode::kClosedLoop, SimulationErrors::None());
  ASSERT_TRUE(closed.completed) << closed.reason;
  EXPECT_NEAR(closed.true_final_deg, ClosedLoopEndDeg(disk.plan), 0.01);
}

// The polygon with only the true radius 2 % larger. For two fingers squeezing an
// object across edges at distance a from its centre (SimulatedObject's square test)
// the rotation grows by the factor 1 + dr (a - r) / a^2; the polygon's edges lie
// about a = its mean apothem from the centroid, so the open loop over-rotates by about
// that much (the fingers are not exactly opposite: within a factor 2).
TEST(ExecuteInSimulation, LargerTrueRadiusOverRotatesThePolygonOpenLoop) {
  const Contour& contour = Polygon().sampled->contour();
  const int n = static_cast<int>(contour.points().size());
  double apothem = 0;
  for (int i = 0; i < n; ++i) {
    const Vec2 t = contour.EdgeTangent(i);
    apothem += std::abs(Cross(t, contour.points()[i])) / n;
  }
  const double r = Polygon().params.radius_um, dr = 0.02 * r;
  const double predicted = dr * (apothem - r) / (apothem * apothem);
  SimulationErrors errors = SimulationErrors::None();
  errors.finger_radius_scale = 1.02;
  const ExecutionResult open = Execute(Polygon(), ExecutionMode::kOpenLoop, errors);
  ASSERT_TRUE(open.completed) << open.reason;
  const double relative = open.true_final_deg / open.planned_reached_deg - 1;
  EXPECT_GT(relative, 0.5 * predicted);
  EXPECT_LT(relative, 2.0 * predicted);
  const ExecutionResult closed = Execute(Polygon(), ExecutionMode::kClosedLoop, errors);
  EXPECT_LT(std::abs(closed.true_final_deg / ClosedLoopEndDeg(Polygon().plan) - 1),
            0.2 * relative);
}

// Verifies the target with the default error sources: closed loop within
// 0.5 % of where it should end and of the requested rotation, and better than open
// loop against the requested one, for both scenarios.
TEST(ExecuteInSimulation, DefaultErrorsClosedLoopIsWithinHalfAPercentAndBeatsOpenLoop) {
  for (const Scenario* s : {&Polygon(), &Arbitrary()}) {
    const ExecutionResult open = Execute(*s, ExecutionMode::kOpenLoop, SimulationErrors{});
    const ExecutionResult closed = Execute(*s, ExecutionMode::kClosedLoop, SimulationErrors{});
    ASSERT_TRUE(open.completed) << open.reason;
    ASSERT_TRUE(closed.completed) << closed.reason;
    const double end = ClosedLoopEndDeg(s->plan);
    EXPECT_LE(100 * std::abs(closed.tracked_final_deg - end) / end, 0.5);
    EXPECT_LE(closed.ErrorVsRequestedPercent(), 0.5);
    EXPECT_LT(closed.ErrorVsRequestedPercent(), open.ErrorVsRequestedPercent());
    EXPECT_NEAR(closed.ErrorVsRequestedPercent(),
                100 * std::abs(closed.tracked_final_deg - s->plan.rotation_deg_requested) /
                    s->plan.rotation_deg_requested,
                1e-12);
  }
}

// Verifies that a trajectory faster than the stage is refused before it moves and the
// execution says why: the object has not turned.
TEST(ExecuteInSimulation, TooFastTrajectoryIsRefusedAndNothingTurns) {
  TrajectoryOptions fast;
  fast.max_speed_um_per_s = 5000;  // the simulated stage allows 1000 um/s
  const ExecutionResult r =
      Execute(Polygon(), ExecutionMode::kOpenLoop, SimulationErrors::None(), fast);
  EXPECT_FALSE(r.completed);
  EXPECT_NE(r.reason.find("step 1: refused: waypoint 1: finger"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("above the limit of 1000.000 um/s"), std::string::npos) << r.reason;
  EXPECT_NEAR(r.true_final_deg, 0.0, 1e-9);
  EXPECT_EQ(r.steps.size(), 1u);
}

TEST(ExecuteInSimulation, RejectsAPlanThatWasNotFound) {
  Scenario s = Polygon();
  s.plan.status = PlanStatus::kNoPath;
  EXPECT_THROW(Execute(s, ExecutionMode::kOpenLoop, SimulationErrors::None()),
               std::invalid_argument);
}

}  // namespace
}  // namespace microdex::device
