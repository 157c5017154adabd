#include "planner/search/plan.h"

namespace microdex {

std::string ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kFound:
      return "found";
    case PlanStatus::kNoPath:
      return "no_path";
    case PlanStatus::kInvalidStart:
      return "invalid_start";
    case PlanStatus::kTimeout:
      return "timeout";
    case PlanStatus::kCancelled:
      return "cancelled";
  }
  return "unknown";
}

std::string ToString(StepAction action) {
  switch (action) {
    case StepAction::kStart:
      return "start";
    case StepAction::kRoll:
      return "roll";
    case StepAction::kAdd:
      return "add";
    case StepAction::kRemove:
      return "remove";
  }
  return "unknown";
}

}  // namespace microdex
