#pragma once

#include <array>
#include <optional>
#include <string>

#include "planner/contact/params.h"

namespace microdex::cli {

/// One side of `plan --compare`: its label and the parameters it plans under.
struct CompareSide {
  std::string label;  ///< "sticky", "non-sticky" or the configuration file's name
  ModelParams params;
};

/// The two sides of `--compare A,B` for the object `object_spec`: "sticky" is `base`
/// (the object's parameters after --config; its pull-off must be positive),
/// "non-sticky" is `base` without adhesion (pull-off 0), anything else a configuration
/// file over the object's defaults; `step_um` (the --step-um flag) over each.
/// @throws UsageError for a malformed list or a sticky side without pull-off;
/// std::invalid_argument naming a bad configuration file.
std::array<CompareSide, 2> ParseCompareSides(const std::string& flag,
                                             const std::string& object_spec,
                                             const ModelParams& base,
                                             const std::optional<double>& step_um);

}  // namespace microdex::cli
