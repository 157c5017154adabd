#include "planner/experiment/number_text.h"

#include <charconv>

namespace microdex::internal {

std::string NumberText(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

}  // namespace microdex::internal
