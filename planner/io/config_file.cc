#include "planner/io/config_file.h"

#include <limits>
#include <optional>
#include <stdexcept>

#include "planner/base/file_io.h"
#include "planner/io/builtin_objects.h"
#include "planner/io/json_values.h"

namespace microdex {
namespace {

using internal::DescribeJson;
using nlohmann::json;

struct NumberKey {
  const char* key;
  double ModelParams::*field;
};

constexpr NumberKey kNumberKeys[] = {
    {"radius_um", &ModelParams::radius_um},
    {"mu", &ModelParams::mu},
    {"pull_off_uN", &ModelParams::pull_off_uN},
    {"step_um", &ModelParams::step_um},
    {"gap_um", &ModelParams::gap_um},
    {"corner_deg", &ModelParams::corner_deg},
    {"corner_clearance_um", &ModelParams::corner_clearance_um},
    {"min_margin", &ModelParams::min_margin},
    {"cost_add_um", &ModelParams::cost_add_um},
    {"cost_readd_um", &ModelParams::cost_readd_um},
    {"cost_remove_um", &ModelParams::cost_remove_um},
};

struct WrenchKey {
  const char* key;
  Vec3 ModelParams::*field;
};

constexpr WrenchKey kWrenchKeys[] = {{"w_ext", &ModelParams::w_ext},
                                     {"w_sub", &ModelParams::w_sub}};

constexpr const char* kOtherKeys[] = {"fingers", "adhesion", "hand", "object_position_um",
                                      "object_rotation_deg"};

[[noreturn]] void FailUnknownKey(const std::string& key, const json& value) {
  std::string known;
  for (const NumberKey& k : kNumberKeys) known += std::string(known.empty() ? "" : ", ") + k.key;
  for (const WrenchKey& k : kWrenchKeys) known += std::string(", ") + k.key;
  for (const char* k : kOtherKeys) known += std::string(", ") + k;
  throw std::invalid_argument("unknown configuration key \"" + key + "\" (value " +
                              DescribeJson(value) + "); known keys: " + known);
}

int ReadFingers(const json& value) {
  if (!value.is_number_integer()) {
    throw std::invalid_argument("fingers must be an integer, got " + DescribeJson(value));
  }
  if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max()) {
    throw std::invalid_argument("fingers must be between 2 and 5, got " + DescribeJson(value));
  }
  return value.get<int>();
}

AdhesionMode ReadAdhesion(const json& value) {
  if (value == "nominal") return AdhesionMode::kNominal;
  if (value == "worst_case") return AdhesionMode::kWorstCase;
  throw std::invalid_argument("adhesion must be \"nominal\" or \"worst_case\", got " +
                              DescribeJson(value));
}

Vec3 ReadWrench(const std::string& key, const json& value) {
  if (!value.is_array() || value.size() != 3 || !value[0].is_number() || !value[1].is_number() ||
      !value[2].is_number()) {
    throw std::invalid_argument(
        key + " must be [fx_uN, fy_uN, torque_uN_um] (three numbers), got " + DescribeJson(value));
  }
  return {value[0].get<double>(), value[1].get<double>(), value[2].get<double>()};
}

FingerBase ReadBase(const std::string& key, const json& value) {
  if (!value.is_object()) {
    throw std::invalid_argument(key +
                                " must be {\"home_um\", \"region_min_um\", "
                                "\"region_max_um\"}, got " +
                                DescribeJson(value));
  }
  for (const auto& [name, item] : value.items()) {
    if (name != "home_um" && name != "region_min_um" && name != "region_max_um") {
      throw std::invalid_argument("unknown configuration key \"" + key + "." + name + "\" (value " +
                                  DescribeJson(item) +
                                  "); known keys: home_um, region_min_um, region_max_um");
    }
  }
  const auto point = [&](const char* name) {
    if (!value.contains(name)) {
      throw std::invalid_argument(key + " needs \"" + name + "\", got " + DescribeJson(value));
    }
    return internal::ReadPoint(key + "." + name, value[name]);
  };
  return {point("home_um"), point("region_min_um"), point("region_max_um")};
}

HandSpec ReadHand(const json& value) {
  if (value == "default" || value == "triangular" || value == "rectangular") {
    return {value.get<std::string>(), {}};
  }
  if (!value.is_object() || !value.contains("bases")) {
    throw std::invalid_argument(
        "hand must be \"default\", \"triangular\", \"rectangular\" or "
        "{\"bases\": [...]}, got " +
        DescribeJson(value));
  }
  for (const auto& [name, item] : value.items()) {
    if (name != "bases") {
      throw std::invalid_argument("unknown configuration key \"hand." + name + "\" (value " +
                                  DescribeJson(item) + "); known keys: bases");
    }
  }
  const json& bases = value["bases"];
  if (!bases.is_array()) {
    throw std::invalid_argument("hand.bases must be a list, got " + DescribeJson(bases));
  }
  HandSpec hand{"custom", {}};
  for (size_t i = 0; i < bases.size(); ++i) {
    hand.bases.push_back(ReadBase("hand.bases[" + std::to_string(i) + "]", bases[i]));
  }
  return hand;
}

void ApplyKey(const std::string& key, const json& value, ModelParams& params) {
  for (const NumberKey& k : kNumberKeys) {
    if (key == k.key) {
      params.*k.field = internal::ReadNumber(key, value);
      return;
    }
  }
  for (const WrenchKey& k : kWrenchKeys) {
    if (key == k.key) {
      params.*k.field = ReadWrench(key, value);
      return;
    }
  }
  if (key == "fingers") {
    params.fingers = ReadFingers(value);
  } else if (key == "adhesion") {
    params.adhesion = ReadAdhesion(value);
  } else if (key == "hand") {
    params.hand = ReadHand(value);
  } else if (key == "object_position_um") {
    params.object_position_um = internal::ReadPoint(key, value);
  } else if (key == "object_rotation_deg") {
    params.object_rotation_deg = internal::ReadNumber(key, value);
  } else {
    FailUnknownKey(key, value);
  }
}

json PointJson(Vec2 p) { return json::array({p.x, p.y}); }

json HandJson(const HandSpec& hand) {
  if (hand.preset != "custom") return hand.preset;
  json bases = json::array();
  for (const FingerBase& base : hand.bases) {
    bases.push_back({{"home_um", PointJson(base.home_um)},
                     {"region_min_um", PointJson(base.region_min_um)},
                     {"region_max_um", PointJson(base.region_max_um)}});
  }
  return {{"bases", std::move(bases)}};
}

}  // namespace

ModelParams ApplyConfigJson(std::string_view text, ModelParams base) {
  const json document = internal::ParseJson(text, "configuration");
  if (!document.is_object()) {
    throw std::invalid_argument("configuration must be a JSON object, got " +
                                DescribeJson(document));
  }
  for (const auto& [key, value] : document.items()) ApplyKey(key, value, base);
  ValidateParams(base);
  return base;
}

ModelParams ApplyConfigFile(const std::string& path, ModelParams base) {
  const std::string text = ReadFile(path, "configuration file");
  try {
    return ApplyConfigJson(text, std::move(base));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("configuration file '" + path + "': " + e.what());
  }
}

ModelParams DefaultParamsFor(const std::string& object_spec) {
  if (!object_spec.starts_with(kBuiltinPrefix)) return ModelParams{};
  return BuiltinScenarioParams(object_spec.substr(kBuiltinPrefix.size()));
}

json ParamsToJson(const ModelParams& params) {
  json document;
  for (const NumberKey& k : kNumberKeys) document[k.key] = params.*k.field;
  for (const WrenchKey& k : kWrenchKeys) {
    const Vec3& w = params.*k.field;
    document[k.key] = json::array({w.x, w.y, w.z});
  }
  document["fingers"] = params.fingers;
  document["adhesion"] = params.adhesion == AdhesionMode::kNominal ? "nominal" : "worst_case";
  document["hand"] = HandJson(params.hand);
  document["object_position_um"] = PointJson(params.object_position_um);
  // Only when set: the documents (and the cache keys made of them) of every
  // configuration without a placement rotation stay as they were.
  if (params.object_rotation_deg != 0) document["object_rotation_deg"] = params.object_rotation_deg;
  return document;
}

}  // namespace microdex
