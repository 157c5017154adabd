#include "device/stage_sim/stage_controller.h"

#include <fmt/format.h>

#include "device/core/stage_protocol.h"

namespace microdex::device {
namespace {

using stage_protocol::Err;
using stage_protocol::Ok;
using stage_protocol::StageError;

}  // namespace

StageController::StageController(SimulatedStage stage, std::string name)
    : stage_(std::move(stage)), name_(std::move(name)) {
  for (const Vec2& p : stage_.Read()) targets_.push_back({p, false});
}

std::string StageController::Handle(std::string_view request, double elapsed_s) {
  if (elapsed_s > 0) stage_.Update(elapsed_s);
  const std::vector<std::string> words = stage_protocol::Words(request);
  if (words.empty()) return Err(StageError::kUnknownCommand, "empty request");
  const std::string& command = words[0];
  const bool no_arguments = words.size() == 1;
  if (command == "*IDN?" && no_arguments) return "OK " + name_;
  if (command == "AXES?" && no_arguments) return Ok({2.0 * stage_.fingers()});
  if (command == "VEL?" && no_arguments) return Ok({stage_.Limits().max_speed_um_per_s});
  if (command == "POS?" && no_arguments) {
    std::vector<double> values;
    for (const Vec2& p : stage_.Read()) values.insert(values.end(), {p.x, p.y});
    return Ok(values);
  }
  if (command == "STOP" && no_arguments) {
    stage_.Stop();
    for (std::size_t f = 0; f < targets_.size(); ++f) targets_[f].position_um = stage_.Read()[f];
    return Ok();
  }
  if (command == "LIM?") return Limits(words);
  if (command == "MOV") return Move(words);
  for (const char* known : {"*IDN?", "AXES?", "VEL?", "POS?", "STOP"}) {
    if (command == known) return Err(StageError::kBadArgument, command + " takes no argument");
  }
  return Err(StageError::kUnknownCommand, "unknown command '" + command + "'");
}

std::string StageController::Limits(const std::vector<std::string>& words) const {
  const std::optional<double> axis = words.size() == 2 ? stage_protocol::Number(words[1]) : std::nullopt;
  const int axes = 2 * stage_.fingers();
  if (!axis || *axis != static_cast<int>(*axis) || *axis < 1 || *axis > axes) {
    return Err(StageError::kBadArgument, fmt::format("LIM? takes one axis, 1..{}", axes));
  }
  const int a = static_cast<int>(*axis) - 1;
  const FingerTravel& box = stage_.Limits().travel[a / 2];
  return a % 2 == 0 ? Ok({box.min_um.x, box.max_um.x}) : Ok({box.min_um.y, box.max_um.y});
}

std::string StageController::Move(const std::vector<std::string>& words) {
  const int axes = 2 * stage_.fingers();
  if (words.size() < 3 || words.size() % 2 == 0) {
    return Err(StageError::kBadArgument, "MOV takes pairs of an axis and a position");
  }
  std::vector<FingerTarget> targets = targets_;
  for (std::size_t i = 1; i + 1 < words.size(); i += 2) {
    const std::optional<double> axis = stage_protocol::Number(words[i]);
    const std::optional<double> position = stage_protocol::Number(words[i + 1]);
    if (!axis || *axis != static_cast<int>(*axis) || *axis < 1 || *axis > axes) {
      return Err(StageError::kBadArgument, fmt::format("no axis '{}' (1..{})", words[i], axes));
    }
    if (!position) return Err(StageError::kBadArgument, "position '" + words[i + 1] + "' is not a number");
    const int a = static_cast<int>(*axis) - 1;
    const FingerTravel& box = stage_.Limits().travel[a / 2];
    const double min = a % 2 == 0 ? box.min_um.x : box.min_um.y;
    const double max = a % 2 == 0 ? box.max_um.x : box.max_um.y;
    if (*position < min || *position > max) {
      return Err(StageError::kOutOfTravel,
                 fmt::format("axis {}: {:.3f} um is outside its travel [{:.3f}, {:.3f}] um", a + 1, *position, min, max));
    }
    (a % 2 == 0 ? targets[a / 2].position_um.x : targets[a / 2].position_um.y) = *position;
  }
  targets_ = std::move(targets);
  stage_.Command(targets_);
  return Ok();
}

}  // namespace microdex::device
