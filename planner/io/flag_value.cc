#include "planner/io/flag_value.h"

#include <cmath>
#include <stdexcept>

namespace microdex {

double ParseNumberFlag(const std::string& name, const std::string& text) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || !std::isfinite(value)) {
    throw std::invalid_argument("--" + name + " expects a number, got '" + text + "'");
  }
  return value;
}

long long ParseIntegerFlag(const std::string& name, const std::string& text) {
  const double value = ParseNumberFlag(name, text);
  if (value != std::floor(value) || std::abs(value) > 9e15) {
    throw std::invalid_argument("--" + name + " expects an integer, got '" + text + "'");
  }
  return static_cast<long long>(value);
}

}  // namespace microdex
