#pragma once

#include <optional>
#include <string>

#include "planner/geometry/contour.h"
#include "planner/params.h"

namespace microdex::cli {

/// An object and its parameters as the command line gives them: the object's own
/// defaults (a built-in's scenario, docs/model.md section 9), the configuration file over
/// them, then the step flag over both.
struct ObjectSetup {
  std::string spec;   ///< builtin:NAME or a path
  std::string name;   ///< the object's name, "object" when it has none
  ObjectShape shape;
  ModelParams params;
};

/// Resolves `spec`, applies `config` and `step_um`, and validates the parameters.
/// @throws std::invalid_argument naming the bad object, key or value.
ObjectSetup LoadObjectSetup(const std::string& spec, const std::optional<std::string>& config,
                            const std::optional<double>& step_um);

/// A file name part made of an object name: its letters, digits, '-' and '_', other
/// characters as '_'; "object" for an empty name.
std::string FileStem(const std::string& name);

}  // namespace microdex::cli
