#include "planner/base/number_text.h"

#include <charconv>

namespace microdex {

std::string NumberText(double value) {
  // std::to_chars rather than fmt's "{}": the two pick between fixed and exponent
  // notation differently (1e+05 against 100000), and the outputs keep to_chars' form.
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string NumberListText(std::initializer_list<double> values) {
  std::string text = "[";
  for (double value : values) {
    if (text.size() > 1) text += ", ";
    text += NumberText(value);
  }
  return text + "]";
}

}  // namespace microdex
