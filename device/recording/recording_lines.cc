#include "device/recording/recording_lines.h"

#include <numbers>
#include <stdexcept>
#include <string>

#include "planner/io/json_values.h"

namespace microdex::device {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

const json& Field(const json& line, const char* key) {
  const auto it = line.find(key);
  if (it == line.end()) throw std::invalid_argument(std::string("missing field '") + key + "'");
  return *it;
}

double Number(const json& line, const char* key) { return internal::ReadNumber(key, Field(line, key)); }

std::int64_t Integer(const json& line, const char* key) {
  const json& v = Field(line, key);
  if (!v.is_number_integer()) {
    throw std::invalid_argument(std::string(key) + " must be an integer, got " + internal::DescribeJson(v));
  }
  return v.get<std::int64_t>();
}

std::string Text(const json& line, const char* key) {
  const json& v = Field(line, key);
  if (!v.is_string()) {
    throw std::invalid_argument(std::string(key) + " must be a string, got " + internal::DescribeJson(v));
  }
  return v.get<std::string>();
}

bool Flag(const json& line, const char* key) {
  const json& v = Field(line, key);
  if (!v.is_boolean()) {
    throw std::invalid_argument(std::string(key) + " must be true or false, got " + internal::DescribeJson(v));
  }
  return v.get<bool>();
}

const json& Array(const json& line, const char* key) {
  const json& v = Field(line, key);
  if (!v.is_array()) {
    throw std::invalid_argument(std::string(key) + " must be an array, got " + internal::DescribeJson(v));
  }
  return v;
}

// Fingers as [[x, y, engaged], ...].
ordered_json FingersJson(const std::vector<FingerTarget>& fingers) {
  ordered_json out = ordered_json::array();
  for (const FingerTarget& f : fingers) out.push_back({f.position_um.x, f.position_um.y, f.engaged});
  return out;
}

std::vector<FingerTarget> ReadFingers(const json& line, const char* key) {
  std::vector<FingerTarget> fingers;
  for (const json& f : Array(line, key)) {
    if (!f.is_array() || f.size() != 3 || !f[0].is_number() || !f[1].is_number() || !f[2].is_boolean()) {
      throw std::invalid_argument(std::string(key) + " must hold [x, y, engaged] entries, got " +
                                  internal::DescribeJson(f));
    }
    fingers.push_back({{f[0].get<double>(), f[1].get<double>()}, f[2].get<bool>()});
  }
  return fingers;
}

RecordingHeader ReadHeader(const json& line) {
  RecordingHeader h;
  if (Text(line, "format") != kRecordingFormat) {
    throw std::invalid_argument("format must be '" + std::string(kRecordingFormat) + "', got '" +
                                Text(line, "format") + "'");
  }
  h.version = static_cast<int>(Integer(line, "version"));
  if (h.version != kRecordingVersion) {
    throw std::invalid_argument("version " + std::to_string(h.version) + " is not the version this reader knows (" +
                                std::to_string(kRecordingVersion) + ")");
  }
  h.t_ns = Integer(line, "t_ns");
  h.device_id = Text(line, "device_id");
  h.software_version = Text(line, "software_version");
  h.stage_driver = Text(line, "stage_driver");
  h.object_name = Text(line, "object_name");
  h.object_id = Text(line, "object_id");
  h.hand_digest = Text(line, "hand_digest");
  h.fingers = static_cast<int>(Integer(line, "fingers"));
  h.finger_radius_um = Number(line, "finger_radius_um");
  h.execution_id = Text(line, "execution_id");
  h.scenario = Text(line, "scenario");
  h.requested_deg = Number(line, "requested_deg");
  h.planned_deg = Number(line, "planned_deg");
  return h;
}

RecordedGoal ReadGoal(const json& line) {
  RecordedGoal g{Integer(line, "t_ns"), Text(line, "goal_id"), Text(line, "executor"), {}, {}};
  for (const json& w : Array(line, "waypoints")) {
    if (!w.is_object()) throw std::invalid_argument("waypoints must hold objects, got " + internal::DescribeJson(w));
    g.trajectory.push_back({Number(w, "t_s"), ReadFingers(w, "fingers")});
  }
  for (const json& p : Array(line, "planned")) {
    if (!p.is_object()) throw std::invalid_argument("planned must hold objects, got " + internal::DescribeJson(p));
    g.planned.push_back({Number(p, "t_s"), Number(p, "rotation_deg"), static_cast<int>(Integer(p, "step"))});
  }
  return g;
}

}  // namespace

ordered_json RecordingLine(const RecordingHeader& h) {
  return {{"type", "recording"},        {"format", kRecordingFormat},
          {"version", h.version},       {"t_ns", h.t_ns},
          {"device_id", h.device_id},   {"software_version", h.software_version},
          {"stage_driver", h.stage_driver}, {"object_name", h.object_name},
          {"object_id", h.object_id},   {"hand_digest", h.hand_digest},
          {"fingers", h.fingers},       {"finger_radius_um", h.finger_radius_um},
          {"execution_id", h.execution_id}, {"scenario", h.scenario},
          {"requested_deg", h.requested_deg}, {"planned_deg", h.planned_deg}};
}

ordered_json RecordingLine(const RecordedGoal& g) {
  ordered_json waypoints = ordered_json::array();
  for (const Waypoint& w : g.trajectory) waypoints.push_back({{"t_s", w.t_s}, {"fingers", FingersJson(w.fingers)}});
  ordered_json planned = ordered_json::array();
  for (const RecordedPlan& p : g.planned) {
    planned.push_back({{"t_s", p.t_s}, {"rotation_deg", p.rotation_deg}, {"step", p.step}});
  }
  return {{"type", "goal"},           {"t_ns", g.t_ns},         {"goal_id", g.goal_id},
          {"executor", g.executor},   {"waypoints", waypoints}, {"planned", planned}};
}

ordered_json RecordingLine(const RecordedStatus& s) {
  return {{"type", "status"}, {"t_ns", s.t_ns},     {"goal_id", s.goal_id},
          {"state", s.state}, {"reason", s.reason}, {"progress", s.progress}};
}

ordered_json RecordingLine(const RecordedFeedback& f) {
  const dds::GoalFeedback& g = f.feedback;
  return {{"type", "feedback"},  {"t_ns", f.t_ns},                 {"goal_id", g.goal_id},
          {"t_s", g.t_s},        {"waypoint", g.waypoint_index},   {"waypoints", g.waypoint_count},
          {"max_following_error_um", g.max_following_error_um}};
}

ordered_json RecordingLine(const RecordedStage& s) {
  return {{"type", "stage"},         {"t_ns", s.stamp_ns}, {"fingers", FingersJson(s.fingers)},
          {"halted", s.halted},      {"halt_reason", s.halt_reason}};
}

ordered_json RecordingLine(const RecordedPose& p) {
  return {{"type", "pose"},
          {"t_ns", p.stamp_ns},
          {"frame", p.frame},
          {"x_um", p.pose_stage.position_um.x},
          {"y_um", p.pose_stage.position_um.y},
          {"theta_deg", p.pose_stage.theta_rad * kDegPerRad},
          {"ok", p.tracking_ok},
          {"score", p.score}};
}

ordered_json RecordingLine(const RecordingEnd& e) {
  return {{"type", "end"}, {"t_ns", e.t_ns}, {"state", e.state}, {"reason", e.reason}, {"goals", e.goals}};
}

void AddRecordingLine(const json& line, Recording& r) {
  if (!line.is_object()) throw std::invalid_argument("a line must be a JSON object, got " + internal::DescribeJson(line));
  const std::string type = Text(line, "type");
  if (type == "recording") {
    r.header = ReadHeader(line);
  } else if (type == "goal") {
    r.goals.push_back(ReadGoal(line));
  } else if (type == "status") {
    r.statuses.push_back({Integer(line, "t_ns"), Text(line, "goal_id"), Text(line, "state"), Text(line, "reason"),
                          Number(line, "progress")});
  } else if (type == "feedback") {
    r.feedback.push_back({Integer(line, "t_ns"),
                          {Text(line, "goal_id"), Number(line, "t_s"), static_cast<int>(Integer(line, "waypoint")),
                           static_cast<int>(Integer(line, "waypoints")), Number(line, "max_following_error_um")}});
  } else if (type == "stage") {
    r.stages.push_back({ReadFingers(line, "fingers"), Flag(line, "halted"), Text(line, "halt_reason"),
                        Integer(line, "t_ns")});
  } else if (type == "pose") {
    r.poses.push_back({{{Number(line, "x_um"), Number(line, "y_um")}, Number(line, "theta_deg") / kDegPerRad},
                       Flag(line, "ok"),
                       Number(line, "score"),
                       Integer(line, "frame"),
                       Integer(line, "t_ns")});
  } else if (type == "end") {
    r.end = {Integer(line, "t_ns"), Text(line, "state"), Text(line, "reason"), static_cast<int>(Integer(line, "goals"))};
  } else {
    throw std::invalid_argument("unknown type '" + type + "'");
  }
}

}  // namespace microdex::device
