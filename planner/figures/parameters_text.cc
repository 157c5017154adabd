#include "planner/figures/parameters_text.h"

#include <cstdio>

namespace microdex {

std::string ParametersText(const ModelParams& params) {
  char text[200];
  std::snprintf(text, sizeof(text),
                "%d fingers r %g um, mu %g, pull-off %g uN (%s), step %g um, %s hand",
                params.fingers, params.radius_um, params.mu, params.pull_off_uN,
                params.pull_off_uN > 0 ? "sticky" : "non-sticky", params.step_um,
                params.hand.preset.c_str());
  return text;
}

}  // namespace microdex
