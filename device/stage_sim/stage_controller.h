#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "device/core/simulated_stage.h"

namespace microdex::device {

/// The controller simulator's brain: answers the requests of the stage line protocol
/// (device/core/stage_protocol.h) for a simulated stage, which moves in real time
/// between requests (the caller says how much time has passed). A MOV target outside
/// an axis's travel is refused (ERR 3), as real controllers do, and nothing moves.
class StageController {
 public:
  /// @param name answered to *IDN? after "OK ".
  StageController(SimulatedStage stage, std::string name);

  /// The reply to one request line, after the stage moved for `elapsed_s` seconds.
  std::string Handle(std::string_view request, double elapsed_s);

  const SimulatedStage& stage() const { return stage_; }

 private:
  std::string Move(const std::vector<std::string>& words);
  std::string Limits(const std::vector<std::string>& words) const;

  SimulatedStage stage_;
  std::string name_;
  std::vector<FingerTarget> targets_;
};

}  // namespace microdex::device
