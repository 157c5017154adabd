#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "planner/geometry/contour.h"
#include "planner/contact/params.h"

namespace microdex {

/// The prefix of an object spec that names a built-in object ("builtin:disk").
inline constexpr std::string_view kBuiltinPrefix = "builtin:";

/// The names of the built-in objects: arbitrary, polygon, square200, disk, ellipse.
std::vector<std::string> BuiltinObjectNames();

/// The built-in object `name` (compiled in from planner/data/<name>.json): arbitrary
/// (the paper's Fig. 7 stand-in, a curve about 150 x 100 um), polygon (Fig. 8, a convex
/// hexagon about 83 x 90 um), square200 (a 200 um square), disk (a curve of 720 points,
/// radius 50 um) and ellipse (720 points, semi-axes 60 and 35 um).
/// @throws std::invalid_argument naming `name` and listing the known names.
ObjectShape BuiltinObject(const std::string& name);

/// The parameters a built-in object takes without a configuration file (docs/model.md
/// section 9): the scenario values for arbitrary and polygon, ModelParams{} for the others.
/// @throws std::invalid_argument as BuiltinObject does for an unknown name.
ModelParams BuiltinScenarioParams(const std::string& name);

/// The scenario rotation in degrees: arbitrary 132, polygon 206, the others 90.
/// @throws std::invalid_argument as BuiltinObject does for an unknown name.
double BuiltinDefaultRotationDeg(const std::string& name);

}  // namespace microdex
