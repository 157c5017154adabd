#include "planner/figures/parameters_text.h"

#include <fmt/format.h>

namespace microdex {

std::string ParametersText(const ModelParams& params) {
  return fmt::format("{} fingers r {:g} um, mu {:g}, pull-off {:g} uN ({}), step {:g} um, {} hand",
                     params.fingers, params.radius_um, params.mu, params.pull_off_uN,
                     params.pull_off_uN > 0 ? "sticky" : "non-sticky", params.step_um,
                     params.hand.preset);
}

}  // namespace microdex
