// `microdex replay FILE`: the summary of an execution's recording (docs/recording.md)
// and, with --figure, its planned against tracked rotation over time (the execution
// figure of `microdex report`).
#include <cmath>
#include <iostream>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "client/cli_options.h"
#include "client/commands.h"
#include "device/recording/recording_reader.h"
#include "device/recording/recording_summary.h"
#include "planner/figures/canvas.h"

namespace microdex::cli {
namespace {

using device::RecordingSummary;
using device::StepError;

double PercentOff(double value, double reference) {
  return reference != 0 ? 100.0 * std::abs(value - reference) / std::abs(reference) : 0.0;
}

nlohmann::json SummaryJson(const std::string& path, const RecordingSummary& s) {
  const device::RecordingHeader& h = s.header;
  nlohmann::json steps = nlohmann::json::array();
  for (const StepError& e : s.steps) {
    steps.push_back({{"goal_id", e.goal_id}, {"step", e.step}, {"t_s", e.t_s}, {"planned_deg", e.planned_deg},
                     {"tracked_deg", e.tracked_deg}, {"error_deg", e.error_deg}});
  }
  return {{"recording", path},
          {"version", h.version},
          {"execution_id", h.execution_id},
          {"scenario", h.scenario},
          {"device_id", h.device_id},
          {"stage_driver", h.stage_driver},
          {"object_name", h.object_name},
          {"object_id", h.object_id},
          {"hand_digest", h.hand_digest},
          {"fingers", h.fingers},
          {"requested_deg", h.requested_deg},
          {"planned_reached_deg", h.planned_deg},
          {"tracked_final_deg", s.tracked_final_deg},
          {"error_vs_planned_percent", PercentOff(s.tracked_final_deg, h.planned_deg)},
          {"error_vs_requested_percent", PercentOff(s.tracked_final_deg, h.requested_deg)},
          {"state", s.end.state},
          {"reason", s.end.reason},
          {"goals", s.goals},
          {"duration_s", s.duration_s},
          {"frames", s.frames},
          {"frames_lost", s.frames_lost},
          {"frames_missing", s.frames_missing},
          {"max_following_error_um", s.max_following_error_um},
          {"steps", steps}};
}

void PrintSummary(const std::string& path, const RecordingSummary& s) {
  const device::RecordingHeader& h = s.header;
  std::cout << "recording  " << path << " (format version " << h.version << ")\n"
            << "scenario   " << (h.scenario.empty() ? "(not given by the executor)" : h.scenario) << " ["
            << h.execution_id << "]\n"
            << "device     " << h.device_id << ", stage " << h.stage_driver << ", software " << h.software_version
            << "\n"
            << "object     " << h.object_name << " (id " << h.object_id << ")\n"
            << "hand       " << h.hand_digest << " (" << h.fingers << " fingers, radius "
            << fmt::format("{:g}", h.finger_radius_um) << " um)\n"
            << "rotation   requested " << fmt::format("{:.2f}", h.requested_deg) << " deg, planned "
            << fmt::format("{:.2f}", h.planned_deg) << " deg, tracked " << fmt::format("{:.2f}", s.tracked_final_deg)
            << " deg (" << fmt::format("{:.2f}", PercentOff(s.tracked_final_deg, h.planned_deg)) << " % off the plan, "
            << fmt::format("{:.2f}", PercentOff(s.tracked_final_deg, h.requested_deg)) << " % off the request)\n"
            << "ended      " << s.end.state << (s.end.reason.empty() ? "" : ": " + s.end.reason) << " (" << s.goals
            << " goals, " << fmt::format("{:.2f}", s.duration_s) << " s)\n"
            << "frames     " << s.frames << " tracked, " << s.frames_lost << " lost, " << s.frames_missing
            << " missing\n"
            << "following  largest error " << fmt::format("{:.3f}", s.max_following_error_um) << " um\n";
  if (s.steps.empty()) return;
  std::cout << "\nstep  goal                      t_s  planned_deg  tracked_deg  error_deg\n";
  for (const StepError& e : s.steps) {
    std::cout << fmt::format("{:4d}  {:<20} {:8.2f} {:12.2f} {:12.2f} {:10.2f}\n", e.step, e.goal_id.c_str(), e.t_s,
                        e.planned_deg, e.tracked_deg, e.error_deg);
  }
}

}  // namespace

int RunReplayCommand(std::span<const std::string> args) {
  bool json = false, help = false;
  std::optional<std::string> figure;
  FlagParser parser;
  parser.AddBool("json", &json, "print the summary as JSON");
  parser.AddString("figure", &figure, "FILE",
                   "also draw the planned and tracked rotation and position over time (.svg or .png)");
  parser.AddBool("help", &help, "print this help");
  const std::vector<std::string> positional = parser.Parse(args);
  if (help) {
    std::cout << "usage: microdex replay FILE [--json] [--figure OUT.svg]\n\nSummarises the recording "
                 "of an execution that microdex-device wrote\n(docs/recording.md): scenario, object, hand, "
                 "requested, planned and tracked final\nrotation, the error at the end of each plan step, lost "
                 "frames and duration.\nA file that is not a whole recording (truncated, still being written, "
                 "foreign) is\nrefused naming the file and line (exit 2).\n\nflags:\n"
              << parser.Help() << kExitStatusHelp;
    return kExitOk;
  }
  if (positional.size() != 1) {
    throw UsageError("replay takes one recording FILE, got " + std::to_string(positional.size()) + " arguments");
  }
  const std::string& path = positional[0];
  const RecordingSummary summary = [&] {
    try {
      return device::SummariseRecording(device::ReadRecording(path));
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      throw std::invalid_argument(what.rfind(path, 0) == 0 ? what : path + ": " + what);
    }
  }();
  if (figure) {
    const std::string title = (summary.header.scenario.empty() ? summary.header.object_name : summary.header.scenario) +
                              ": planned " + fmt::format("{:.2f}", summary.header.planned_deg) + " deg, tracked " +
                              fmt::format("{:.2f}", summary.tracked_final_deg) + " deg";
    WriteFigure(ExecutionFigure(summary.trace, title), *figure);
  }
  if (json) {
    std::cout << SummaryJson(path, summary).dump(2) << "\n";
  } else {
    PrintSummary(path, summary);
  }
  return kExitOk;
}

}  // namespace microdex::cli
