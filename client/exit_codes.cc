#include "client/exit_codes.h"

#include <algorithm>

namespace microdex::cli {

std::string ExitCodeTable() {
  std::size_t width = 0;
  for (const ExitCodeInfo& row : kExitCodes) width = std::max(width, row.name.size());
  std::string out;
  for (const ExitCodeInfo& row : kExitCodes) {
    out += "  " + std::to_string(row.code) + "  " + std::string(row.name) +
           std::string(width - row.name.size() + 2, ' ') + std::string(row.meaning) + "\n";
  }
  return out;
}

int ExitCodeFor(PlanStatus status) {
  switch (status) {
    case PlanStatus::kFound:
      return kExitOk;
    case PlanStatus::kNoPath:
      return kExitNoPath;
    case PlanStatus::kInvalidStart:
      return kExitInvalidStart;
    case PlanStatus::kTimeout:
    case PlanStatus::kCancelled:
      return kExitStopped;
  }
  return kExitFailure;
}

}  // namespace microdex::cli
