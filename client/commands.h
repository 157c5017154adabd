#pragma once

#include <span>
#include <string>
#include <string_view>

#include "client/exit_codes.h"
#include "planner/experiment/experiment_spec.h"

namespace microdex::cli {

/// A subcommand of `microdex`: its name, a one-line summary for the usage text, and
/// its entry point, which receives the arguments after the command name and returns
/// the exit status (client/exit_codes.h). Entry points throw std::invalid_argument for
/// bad input, ExitError for a specific status and other std::exceptions for failures;
/// `main` reports them.
struct Command {
  std::string_view name;
  std::string_view summary;
  int (*run)(std::span<const std::string> args);
};

/// `microdex maps`: computes M_k, D_k, I_k of an object (client/maps_command.cc).
int RunMapsCommand(std::span<const std::string> args);

/// `microdex plan`: the optimal in-hand rotation of an object, its storyboard,
/// animation and timed trajectory (client/plan_command.cc).
int RunPlanCommand(std::span<const std::string> args);

/// `microdex experiment`: Monte-Carlo studies of sticky against non-sticky fingers and
/// the merge of their shards (client/experiment_command.cc).
int RunExperimentCommand(std::span<const std::string> args);

/// The study that `microdex experiment ARGS` would run (its flags, parsed and checked
/// exactly as the command does), for other front ends (the dashboard).
/// @throws std::invalid_argument (UsageError) naming the bad flag or value.
ExperimentSpec ExperimentSpecFromArgs(std::span<const std::string> args);

/// `microdex contour`: an object file from an image of the object
/// (client/contour_command.cc).
int RunContourCommand(std::span<const std::string> args);

/// `microdex report`: the paper's two rotations executed open and closed loop on the
/// simulated stage, with the tracked errors against the paper's (client/report_command.cc).
int RunReportCommand(std::span<const std::string> args);

/// `microdex execute`: plans on microdex-server and executes the plan on its device,
/// printing the tracked final rotation and its errors (client/execute_command.cc).
int RunExecuteCommand(std::span<const std::string> args);

/// `microdex watch`: streams the device's tracked pose and goal updates through
/// microdex-server (client/watch_command.cc).
int RunWatchCommand(std::span<const std::string> args);

/// `microdex device home|reset`: command goals to the device behind microdex-server
/// (client/device_command.cc).
int RunDeviceCommand(std::span<const std::string> args);

/// `microdex replay`: the summary and figure of an execution's recording
/// (client/replay_command.cc).
int RunReplayCommand(std::span<const std::string> args);

}  // namespace microdex::cli
