#include "client/compare_sides.h"

#include <filesystem>

#include <fmt/format.h>

#include "client/cli_options.h"
#include "planner/io/config_file.h"

namespace microdex::cli {
namespace {

CompareSide SideOf(const std::string& name, const std::string& object_spec,
                   const ModelParams& base, const std::optional<double>& step_um) {
  CompareSide side{name, base};
  if (name == "sticky") {
    if (!(base.pull_off_uN > 0)) {
      throw UsageError("--compare: 'sticky' needs a positive pull_off_uN, the configuration "
                       "gives " + fmt::format("{:g}", base.pull_off_uN));
    }
    return side;
  }
  if (name == "non-sticky") {
    side.params.pull_off_uN = 0;
    return side;
  }
  side.label = std::filesystem::path(name).stem().string();
  side.params = ApplyConfigFile(name, DefaultParamsFor(object_spec));
  if (step_um) side.params.step_um = *step_um;
  ValidateParams(side.params);
  return side;
}

}  // namespace

std::array<CompareSide, 2> ParseCompareSides(const std::string& flag,
                                             const std::string& object_spec,
                                             const ModelParams& base,
                                             const std::optional<double>& step_um) {
  const std::size_t comma = flag.find(',');
  if (comma == std::string::npos || comma == 0 || comma + 1 == flag.size() ||
      flag.find(',', comma + 1) != std::string::npos) {
    throw UsageError("--compare takes two comma-separated sides (sticky, non-sticky or a "
                     "configuration file), got '" + flag + "'");
  }
  return {SideOf(flag.substr(0, comma), object_spec, base, step_um),
          SideOf(flag.substr(comma + 1), object_spec, base, step_um)};
}

}  // namespace microdex::cli
