#pragma once

#include <functional>
#include <string>
#include <vector>

#include "device/core/simulated_world.h"
#include "device/core/simulation_errors.h"
#include "device/core/trajectory_follower.h"
#include "planner/geometry/pose.h"
#include "planner/geometry/sampling.h"
#include "planner/figures/execution_figure.h"
#include "planner/search/hand_model.h"
#include "planner/search/plan.h"
#include "planner/trajectory/finger_trajectory.h"

namespace microdex::device {

/// How a plan is executed: as planned (the paper), or re-planning each step from the
/// measured pose (the paper's future work; CorrectedStepFrames).
enum class ExecutionMode { kOpenLoop, kClosedLoop };

/// "open loop" or "closed loop".
std::string ToString(ExecutionMode mode);

/// Measures the object's pose in the stage frame (as SimulatedWorld::ObjectPoseInStage
/// gives the truth) in the simulated world: called once per
/// tracking period of virtual time and at the end of every step, in time order, so a
/// tracker may keep state between calls.
using PoseSource = std::function<Pose2(const SimulatedWorld& world)>;

/// The true pose plus independent Gaussian noise of sd `position_sd_um` per axis and
/// `rotation_sd_deg`, drawn from `seed` (a stand-in for a camera tracker).
PoseSource NoisyTruthPoseSource(double position_sd_um, double rotation_sd_deg, std::uint64_t seed);

/// The settings of a simulated execution.
struct ExecutionOptions {
  ExecutionMode mode = ExecutionMode::kOpenLoop;
  SimulationErrors errors;
  double control_period_s = 0.002;        ///< the follower's fixed rate (virtual time)
  double tracking_period_s = 1.0 / 30.0;  ///< how often the pose source is asked
  TrajectoryOptions trajectory;           ///< speed of the planned motion (the stage allows 10x)
  FollowerOptions follower;
};

/// One executed plan step.
struct StepRecord {
  int step = 0;
  StepAction action = StepAction::kStart;
  double planned_deg = 0;   ///< the plan's rotation after the step
  double true_deg = 0;      ///< the simulated object's rotation after the step
  double measured_deg = 0;  ///< what the pose source said after the step
};

/// The outcome of a simulated execution. Rotations are counter-clockwise, in degrees,
/// in the stage frame, from the plan's start rotation.
struct ExecutionResult {
  bool completed = false;  ///< every step ran; otherwise `reason` says why not
  std::string reason;
  double requested_deg = 0;        ///< what the plan was asked for
  double planned_reached_deg = 0;  ///< what the plan reaches (goal index times the step)
  double tracked_final_deg = 0;    ///< the pose source's final rotation
  double true_final_deg = 0;       ///< the simulated object's final rotation (truth, world frame)
  double duration_s = 0;           ///< virtual time of the execution
  std::vector<StepRecord> steps;
  /// The planned rotation over time (planned frames) and every measurement, for
  /// ExecutionFigure.
  ExecutionTrace trace;

  /// |tracked - planned reached| / |planned reached|, percent.
  double ErrorVsPlannedPercent() const;
  /// |tracked - requested| / |requested|, percent.
  double ErrorVsRequestedPercent() const;
};

/// Executes `plan` (found; its geometry filled or not) on a simulated stage built for
/// `hand` with the error sources of `options.errors`: DefaultSimulatedStage with the
/// calibration errors and a repeatability of the given fraction of the planned
/// radius, holding the object (true radius = scale times the planned one) from the
/// start grasp at the planned start pose. Each plan step is one trajectory, checked
/// with CheckTrajectory and followed by a TrajectoryFollower at the control period;
/// open loop runs the planned frames (BuildTrajectory), closed loop re-plans every
/// step from the pose that `measure` gives at the end of the previous one, ending the
/// last roll at the requested rotation when that shortens it (ClosedLoopRollEndRad). A refused
/// trajectory or an aborted follower ends the execution with the reason.
/// @throws std::invalid_argument for a plan that is not found or has no steps, or
/// non-positive periods.
ExecutionResult ExecuteInSimulation(const Plan& plan, const SampledContour& sampled,
                                    const HandModel& hand, const ExecutionOptions& options,
                                    const PoseSource& measure);

}  // namespace microdex::device
