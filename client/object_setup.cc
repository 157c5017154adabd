#include "client/object_setup.h"

#include <cctype>
#include <iostream>

#include <fmt/format.h>

#include "planner/io/config_file.h"
#include "planner/io/object_warnings.h"

namespace microdex::cli {

ObjectReadOptions DrawingFlags::Options() const {
  ObjectReadOptions options;
  options.um_per_unit = um_per_unit;
  if (chord_um) options.chordal_tolerance_um = *chord_um;
  return options;
}

void AddDrawingFlags(FlagParser& parser, DrawingFlags& flags) {
  parser.AddDouble("um-per-unit", &flags.um_per_unit, "X",
                   "um per SVG user unit or DXF drawing unit, over the file's units [the file's "
                   "units; none stated: 1]");
  parser.AddDouble("chord-um", &flags.chord_um, "X",
                   "largest distance between a drawing's curve and its chords, in um [" +
                       fmt::format("{:g}", kDefaultChordalToleranceUm) + "]");
}

ObjectSetup LoadObjectSetup(const std::string& spec, const std::optional<std::string>& config,
                            const std::optional<double>& step_um,
                            const ObjectReadOptions& drawing, bool print_warnings) {
  ObjectSetup setup;
  setup.spec = spec;
  setup.shape = ResolveObject(spec, drawing);
  setup.name = setup.shape.name.empty() ? "object" : setup.shape.name;
  setup.params = config ? ApplyConfigFile(*config, DefaultParamsFor(spec)) : DefaultParamsFor(spec);
  if (step_um) setup.params.step_um = *step_um;
  ValidateParams(setup.params);
  try {
    if (print_warnings) {
      PrintObjectWarnings(ObjectWarnings(setup.name, Contour::Make(setup.shape), setup.params));
    }
  } catch (const std::invalid_argument&) {
    // No warnings for an invalid contour: it is rejected where it is used (offline
    // by the same check, remotely by the server under its own limits).
  }
  return setup;
}

void PrintObjectWarnings(const std::vector<std::string>& warnings) {
  for (const std::string& warning : warnings) std::cerr << "warning: " << warning << "\n";
}

std::string FileStem(const std::string& name) {
  std::string out;
  for (const char c : name) {
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  }
  return out.empty() ? "object" : out;
}

}  // namespace microdex::cli
