#include "client/object_setup.h"

#include <cctype>

#include "planner/io/config_file.h"
#include "planner/io/object_file.h"

namespace microdex::cli {

ObjectSetup LoadObjectSetup(const std::string& spec, const std::optional<std::string>& config,
                            const std::optional<double>& step_um) {
  ObjectSetup setup;
  setup.spec = spec;
  setup.shape = ResolveObject(spec);
  setup.name = setup.shape.name.empty() ? "object" : setup.shape.name;
  setup.params = config ? ApplyConfigFile(*config, DefaultParamsFor(spec)) : DefaultParamsFor(spec);
  if (step_um) setup.params.step_um = *step_um;
  ValidateParams(setup.params);
  return setup;
}

std::string FileStem(const std::string& name) {
  std::string out;
  for (const char c : name) {
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  }
  return out.empty() ? "object" : out;
}

}  // namespace microdex::cli
