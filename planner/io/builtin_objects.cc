#include "planner/io/builtin_objects.h"

#include <stdexcept>
#include <string_view>

#include "planner/io/embedded_objects.h"
#include "planner/io/object_file.h"

namespace microdex {
namespace {

constexpr std::string_view kNames[] = {"arbitrary", "polygon", "square200", "disk", "ellipse"};

void RequireBuiltin(const std::string& name) {
  for (std::string_view known : kNames) {
    if (known == name) return;
  }
  std::string message = "unknown built-in object \"" + name + "\" (known:";
  for (std::string_view known : kNames) (message += ' ') += known;
  throw std::invalid_argument(message + ")");
}

// docs/model.md section 9: both scenarios use three fingers of radius 5 um, step 1 um and
// C_a 150, C_ar 8, C_r 10 um.
ModelParams ScenarioParams(double mu, double pull_off_uN, const std::string& hand_preset) {
  ModelParams params;
  params.fingers = 3;
  params.radius_um = 5.0;
  params.mu = mu;
  params.pull_off_uN = pull_off_uN;
  params.step_um = 1.0;
  params.cost_add_um = 150.0;
  params.cost_readd_um = 8.0;
  params.cost_remove_um = 10.0;
  params.hand.preset = hand_preset;
  return params;
}

}  // namespace

std::vector<std::string> BuiltinObjectNames() { return {std::begin(kNames), std::end(kNames)}; }

ObjectShape BuiltinObject(const std::string& name) {
  RequireBuiltin(name);
  return ParseObjectJson(internal::EmbeddedObjectJson(name));
}

ModelParams BuiltinScenarioParams(const std::string& name) {
  RequireBuiltin(name);
  if (name == "arbitrary") return ScenarioParams(0.3, 0.6, "rectangular");
  if (name == "polygon") return ScenarioParams(0.26, 1.5, "triangular");
  return ModelParams{};
}

double BuiltinDefaultRotationDeg(const std::string& name) {
  RequireBuiltin(name);
  if (name == "arbitrary") return 132.0;
  if (name == "polygon") return 206.0;
  return 90.0;
}

}  // namespace microdex
