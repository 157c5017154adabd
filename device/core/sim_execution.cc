#include "device/core/sim_execution.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <stdexcept>

#include <fmt/format.h>

#include "planner/trajectory/closed_loop.h"
#include "planner/trajectory/plan_geometry.h"

namespace microdex::device {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

SimulatedWorld MakeWorld(const Plan& plan, const SampledContour& sampled, const HandModel& hand,
                         const TrajectoryFrame& start, const SimulationErrors& errors) {
  SimulatedStageConfig stage = DefaultSimulatedStage(hand, sampled.contour(), sampled.radius_um());
  stage.initial_um = start.fingers_world_um;
  stage.calibration_scale_error = errors.calibration_scale_error;
  stage.calibration_rotation_deg = errors.calibration_rotation_deg;
  stage.repeatability_um = errors.repeatability_fraction_of_radius * sampled.radius_um();
  stage.seed = errors.seed;
  const Pose2 initial{hand.object_position_um(),
                      RotationRad(sampled, plan.steps.front().rotation_index)};
  return SimulatedWorld(SimulatedStage(std::move(stage)),
                        SimulatedObject(sampled.contour(),
                                        errors.finger_radius_scale * sampled.radius_um(), initial));
}

// A measured pose and when it was measured.
struct Measurement {
  double time_s = 0;
  Pose2 pose;
};

// Runs the trajectory of one step, appending each measurement to `measurements`; the
// reason when it was refused or aborted.
std::optional<std::string> RunStep(const Trajectory& trajectory, SimulatedWorld& world,
                                   const ExecutionOptions& options, const PoseSource& measure,
                                   double& clock_s, double& next_track_s, Pose2& measured,
                                   std::vector<Measurement>& measurements) {
  TrajectoryFollower follower(options.follower);
  if (auto refusal = follower.StartChecked(trajectory, world.Limits())) {
    return "refused: " + *refusal;
  }
  while (follower.running()) {
    follower.Tick(options.control_period_s, world);
    clock_s += options.control_period_s;
    if (clock_s >= next_track_s) {
      measured = measure(world);
      measurements.push_back({clock_s, measured});
      next_track_s += options.tracking_period_s;
    }
  }
  if (follower.aborted()) return follower.reason();
  measured = measure(world);
  measurements.push_back({clock_s, measured});
  return std::nullopt;
}

}  // namespace

std::string ToString(ExecutionMode mode) {
  return mode == ExecutionMode::kOpenLoop ? "open loop" : "closed loop";
}

PoseSource NoisyTruthPoseSource(double position_sd_um, double rotation_sd_deg, std::uint64_t seed) {
  auto rng = std::make_shared<std::mt19937_64>(seed);
  return [=](const SimulatedWorld& world) {
    std::normal_distribution<double> position(0.0, position_sd_um);
    std::normal_distribution<double> rotation(0.0, rotation_sd_deg / kDegPerRad);
    Pose2 pose = world.ObjectPoseInStage();
    if (position_sd_um > 0)
      pose.position_um = pose.position_um + Vec2{position(*rng), position(*rng)};
    if (rotation_sd_deg > 0) pose.theta_rad += rotation(*rng);
    return pose;
  };
}

double ExecutionResult::ErrorVsPlannedPercent() const {
  return 100.0 * std::abs(tracked_final_deg - planned_reached_deg) / std::abs(planned_reached_deg);
}

double ExecutionResult::ErrorVsRequestedPercent() const {
  return 100.0 * std::abs(tracked_final_deg - requested_deg) / std::abs(requested_deg);
}

ExecutionResult ExecuteInSimulation(const Plan& plan, const SampledContour& sampled,
                                    const HandModel& hand, const ExecutionOptions& options,
                                    const PoseSource& measure) {
  if (plan.status != PlanStatus::kFound || plan.steps.empty()) {
    throw std::invalid_argument("only a found plan with steps can be executed, got status " +
                                ToString(plan.status));
  }
  if (!(options.control_period_s > 0) || !(options.tracking_period_s > 0)) {
    throw std::invalid_argument(
        fmt::format("the control and tracking periods must be positive, got {:g} s and {:g} s",
                             options.control_period_s, options.tracking_period_s));
  }
  Plan filled = plan;
  FillPlanGeometry(filled, sampled, hand, options.trajectory.clearance_um);
  const std::vector<TrajectoryFrame> planned =
      BuildTrajectory(filled, sampled, hand, options.trajectory);
  SimulatedWorld world = MakeWorld(filled, sampled, hand, planned.front(), options.errors);
  // The planned start. The truth is counted in the world frame, where the object
  // starts at it; the stage frame is turned from the world by the calibration error,
  // which a rotation counted there would carry as an offset.
  const double theta_start = world.ObjectPose().theta_rad;

  ExecutionResult result;
  result.requested_deg = plan.rotation_deg_requested;
  result.planned_reached_deg = plan.rotation_deg_reached;
  double clock_s = 0, next_track_s = 0;
  Pose2 measured = world.ObjectPoseInStage();
  std::vector<Measurement> measurements{{0.0, measured}};
  TrajectoryFrame last_planned = planned.front();
  for (int k = 0; k < static_cast<int>(filled.steps.size()); ++k) {
    std::vector<TrajectoryFrame> frames;
    if (k == 0 || options.mode == ExecutionMode::kOpenLoop) {
      frames = StepFrames(planned, k);
      if (k > 0) frames.insert(frames.begin(), last_planned);
      last_planned = frames.back();
    } else {
      frames = CorrectedStepFrames(filled, sampled, hand, k, measured, world.Read(),
                                   options.trajectory, ClosedLoopRollEndRad(filled, sampled, k));
    }
    if (auto failure = RunStep(ToStageTrajectory(frames), world, options, measure, clock_s,
                               next_track_s, measured, measurements)) {
      result.reason = fmt::format("step {}: ", k) + *failure;
      break;
    }
    result.steps.push_back({k, filled.steps[k].action, filled.steps[k].rotation_deg,
                            (world.ObjectPose().theta_rad - theta_start) * kDegPerRad,
                            (measured.theta_rad - theta_start) * kDegPerRad});
  }
  result.completed = result.reason.empty();
  result.tracked_final_deg = (measured.theta_rad - theta_start) * kDegPerRad;
  result.true_final_deg = (world.ObjectPose().theta_rad - theta_start) * kDegPerRad;
  result.duration_s = clock_s;
  // The trace: rotations from the start as above, positions from each series' start
  // (the tracked one is in the stage frame, the planned one in the world frame).
  for (const TrajectoryFrame& frame : planned) {
    result.trace.planned.push_back(
        {frame.time_s, (frame.theta_rad - planned.front().theta_rad) * kDegPerRad, {0, 0}});
  }
  const Vec2 tracked_start = measurements.front().pose.position_um;
  for (const Measurement& m : measurements) {
    result.trace.tracked.push_back({m.time_s, (m.pose.theta_rad - theta_start) * kDegPerRad,
                                    m.pose.position_um - tracked_start});
  }
  return result;
}

}  // namespace microdex::device
