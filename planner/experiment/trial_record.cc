#include "planner/experiment/trial_record.h"

#include <stdexcept>

namespace microdex {

std::string RecordStatusName(PlanStatus status) {
  return status == PlanStatus::kTimeout ? "budget_hit" : ToString(status);
}

PlanStatus ParseRecordStatus(const std::string& name) {
  for (const PlanStatus status : {PlanStatus::kFound, PlanStatus::kNoPath, PlanStatus::kTimeout,
                                  PlanStatus::kInvalidStart, PlanStatus::kCancelled}) {
    if (RecordStatusName(status) == name) return status;
  }
  throw std::invalid_argument("unknown trial status '" + name +
                              "' (known: found, no_path, budget_hit, invalid_start, cancelled)");
}

}  // namespace microdex
