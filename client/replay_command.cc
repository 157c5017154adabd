// `microdex replay FILE`: the summary of an execution's recording (docs/recording.md)
// and, with --figure, its planned against tracked rotation over time (the execution
// figure of `microdex report`).
#include <iostream>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "client/cli_options.h"
#include "client/commands.h"
#include "client/replay_summary.h"
#include "planner/figures/canvas.h"

namespace microdex::cli {
namespace {

using device::RecordingSummary;
using device::StepError;

void PrintSummary(const std::string& path, const RecordingSummary& s) {
  const device::RecordingHeader& h = s.header;
  std::cout << "recording  " << path << " (format version " << h.version << ")\n"
            << "scenario   " << (h.scenario.empty() ? "(not given by the executor)" : h.scenario)
            << " [" << h.execution_id << "]\n"
            << "device     " << h.device_id << ", stage " << h.stage_driver << ", software "
            << h.software_version << "\n"
            << "object     " << h.object_name << " (id " << h.object_id << ")\n"
            << "hand       " << h.hand_digest << " (" << h.fingers << " fingers, radius "
            << fmt::format("{:g}", h.finger_radius_um) << " um)\n"
            << "rotation   requested " << fmt::format("{:.2f}", h.requested_deg) << " deg, planned "
            << fmt::format("{:.2f}", h.planned_deg) << " deg, tracked "
            << fmt::format("{:.2f}", s.tracked_final_deg) << " deg ("
            << fmt::format("{:.2f}", PercentOff(s.tracked_final_deg, h.planned_deg))
            << " % off the plan, "
            << fmt::format("{:.2f}", PercentOff(s.tracked_final_deg, h.requested_deg))
            << " % off the request)\n"
            << "ended      " << s.end.state << (s.end.reason.empty() ? "" : ": " + s.end.reason)
            << " (" << s.goals << " goals, " << fmt::format("{:.2f}", s.duration_s) << " s)\n"
            << "frames     " << s.frames << " tracked, " << s.frames_lost << " lost, "
            << s.frames_missing << " missing\n"
            << "following  largest error " << fmt::format("{:.3f}", s.max_following_error_um)
            << " um\n";
  if (s.steps.empty()) return;
  std::cout << "\nstep  goal                      t_s  planned_deg  tracked_deg  error_deg\n";
  for (const StepError& e : s.steps) {
    std::cout << fmt::format("{:4d}  {:<20} {:8.2f} {:12.2f} {:12.2f} {:10.2f}\n", e.step,
                             e.goal_id.c_str(), e.t_s, e.planned_deg, e.tracked_deg, e.error_deg);
  }
}

}  // namespace

int RunReplayCommand(std::span<const std::string> args) {
  bool json = false, help = false;
  std::optional<std::string> figure;
  FlagParser parser;
  parser.AddBool("json", &json, "print the summary as JSON");
  parser.AddString(
      "figure", &figure, "FILE",
      "also draw the planned and tracked rotation and position over time (.svg or .png)");
  parser.AddBool("help", &help, "print this help");
  const std::vector<std::string> positional = parser.Parse(args);
  if (help) {
    std::cout
        << "usage: microdex replay FILE [--json] [--figure OUT.svg]\n\nSummarises the recording "
           "of an execution that microdex-device wrote\n(docs/recording.md): scenario, object, "
           "hand, "
           "requested, planned and tracked final\nrotation, the error at the end of each plan "
           "step, lost "
           "frames and duration.\nA file that is not a whole recording (truncated, still being "
           "written, "
           "foreign) is\nrefused naming the file and line (exit 2).\n\nflags:\n"
        << parser.Help() << kExitStatusHelp;
    return kExitOk;
  }
  if (positional.size() != 1) {
    throw UsageError("replay takes one recording FILE, got " + std::to_string(positional.size()) +
                     " arguments");
  }
  const std::string& path = positional[0];
  const RecordingSummary summary = ReadRecordingSummary(path);
  if (figure) WriteFigure(ExecutionFigure(summary.trace, ReplayFigureTitle(summary)), *figure);
  if (json) {
    std::cout << ReplayJson(path, summary).dump(2) << "\n";
  } else {
    PrintSummary(path, summary);
  }
  return kExitOk;
}

}  // namespace microdex::cli
