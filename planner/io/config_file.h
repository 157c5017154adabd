#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "planner/contact/params.h"

namespace microdex {

/// Applies the keys of a JSON configuration (docs/formats.md) over `base`, then runs
/// ValidateParams. Keys, all optional: fingers, radius_um, mu, pull_off_uN, adhesion
/// ("nominal" | "worst_case"), step_um, gap_um, corner_deg, corner_clearance_um,
/// min_margin, w_ext and w_sub ([fx_uN, fy_uN, torque_uN_um]), cost_add_um,
/// cost_readd_um, cost_remove_um, hand (a preset name "default" | "triangular" |
/// "rectangular", kept in HandSpec::preset with no bases, or {"bases": [{"home_um": [x, y],
/// "region_min_um": [x, y], "region_max_um": [x, y]}, ...]}, preset "custom") and
/// object_position_um ([x, y]) and object_rotation_deg (the placement's rotation on a
/// device's stage).
/// @throws std::invalid_argument naming the key and the value: an unknown key, a wrong
/// type, or a value that ValidateParams rejects.
ModelParams ApplyConfigJson(std::string_view text, ModelParams base);

/// ApplyConfigJson on the text of the file at `path`.
/// @throws std::invalid_argument whose message names the path.
ModelParams ApplyConfigFile(const std::string& path, ModelParams base);

/// The defaults for an object spec: BuiltinScenarioParams(NAME) for "builtin:NAME",
/// ModelParams{} otherwise.
/// @throws std::invalid_argument for an unknown built-in name.
ModelParams DefaultParamsFor(const std::string& object_spec);

/// Every field of `params` as a configuration JSON (keys as in the file, in sorted
/// order; object_rotation_deg only when not 0), for echoes and cache keys. A preset
/// hand is written as its name (its bases follow from it), a custom hand as
/// {"bases": [...]}; ApplyConfigJson reads the result back to `params`, up to the bases
/// of a preset hand.
nlohmann::json ParamsToJson(const ModelParams& params);

}  // namespace microdex
