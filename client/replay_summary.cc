// The summary of a recording and its JSON: one code for `microdex replay` and the
// dashboard's recording viewer, so that both give the same numbers.
#include "client/replay_summary.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "device/recording/recording_reader.h"

namespace microdex::cli {
using device::RecordingSummary;
using device::StepError;

double PercentOff(double value, double reference) {
  return reference != 0 ? 100.0 * std::abs(value - reference) / std::abs(reference) : 0.0;
}

nlohmann::json ReplayJson(const std::string& path, const RecordingSummary& s) {
  const device::RecordingHeader& h = s.header;
  nlohmann::json steps = nlohmann::json::array();
  for (const StepError& e : s.steps) {
    steps.push_back({{"goal_id", e.goal_id},
                     {"step", e.step},
                     {"t_s", e.t_s},
                     {"planned_deg", e.planned_deg},
                     {"tracked_deg", e.tracked_deg},
                     {"error_deg", e.error_deg}});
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

RecordingSummary ReadRecordingSummary(const std::string& path) {
  try {
    return device::SummariseRecording(device::ReadRecording(path));
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    throw std::invalid_argument(what.rfind(path, 0) == 0 ? what : path + ": " + what);
  }
}

std::string ReplayFigureTitle(const RecordingSummary& summary) {
  return (summary.header.scenario.empty() ? summary.header.object_name : summary.header.scenario) +
         ": planned " + fmt::format("{:.2f}", summary.header.planned_deg) + " deg, tracked " +
         fmt::format("{:.2f}", summary.tracked_final_deg) + " deg";
}

}  // namespace microdex::cli
