#pragma once

#include <string>

namespace microdex::internal {

/// `value` in the shortest form that reads back exactly ("45", "0.1", "1e+300"), for
/// messages and CSV fields.
std::string NumberText(double value);

}  // namespace microdex::internal
