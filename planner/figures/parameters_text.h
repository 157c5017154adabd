#pragma once

#include <string>

#include "planner/contact/params.h"

namespace microdex {

/// The parameters a figure was made under, for its title: "3 fingers r 5 um, mu 0.3,
/// pull-off 0.6 uN (sticky), step 1 um, rectangular hand".
std::string ParametersText(const ModelParams& params);

}  // namespace microdex
