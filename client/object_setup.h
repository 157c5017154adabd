#pragma once

#include <optional>
#include <string>
#include <vector>

#include "client/cli_options.h"
#include "planner/geometry/contour.h"
#include "planner/io/object_file.h"
#include "planner/contact/params.h"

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

/// The flags that say how a drawing (SVG, DXF) becomes an object, given next to
/// --object.
struct DrawingFlags {
  std::optional<double> um_per_unit;
  std::optional<double> chord_um;

  /// The read options these flags give (the defaults where a flag is absent).
  ObjectReadOptions Options() const;
};

/// Adds --um-per-unit and --chord-um, writing into `flags`.
void AddDrawingFlags(FlagParser& parser, DrawingFlags& flags);

/// Resolves `spec` (a drawing read with `drawing`), applies `config` and `step_um`,
/// validates the parameters, and with `print_warnings` prints ObjectWarnings to
/// standard error (commands with --server print the server's instead).
/// @throws std::invalid_argument naming the bad object, key or value.
ObjectSetup LoadObjectSetup(const std::string& spec, const std::optional<std::string>& config,
                            const std::optional<double>& step_um,
                            const ObjectReadOptions& drawing = {}, bool print_warnings = true);

/// Prints each of `warnings` to standard error as "warning: ...".
void PrintObjectWarnings(const std::vector<std::string>& warnings);

/// A file name part made of an object name: its letters, digits, '-' and '_', other
/// characters as '_'; "object" for an empty name.
std::string FileStem(const std::string& name);

}  // namespace microdex::cli
