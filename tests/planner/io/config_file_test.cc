#include "planner/io/config_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace microdex {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using ::testing::StrEq;
using ::testing::ThrowsMessage;

/// The message of the invalid_argument that ApplyConfigJson throws for `config`.
std::string ErrorOf(const std::string& config) {
  try {
    ApplyConfigJson(config, ModelParams{});
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ApplyConfigJsonTest, EmptyConfigurationKeepsTheBase) {
  ModelParams base;
  base.radius_um = 7;
  base.hand.preset = "triangular";
  EXPECT_EQ(ParamsToJson(ApplyConfigJson("{}", base)), ParamsToJson(base));
}

TEST(ApplyConfigJsonTest, AppliesEveryKey) {
  const ModelParams p = ApplyConfigJson(R"({
      "fingers": 4, "radius_um": 2.5, "mu": 0.1, "pull_off_uN": 0, "adhesion": "worst_case",
      "step_um": 0.5, "gap_um": 1, "corner_deg": 30, "corner_clearance_um": 0.75,
      "min_margin": 0.01, "w_ext": [1, -2, 3], "w_sub": [0, 0.5, -1], "cost_add_um": 100,
      "cost_readd_um": 4, "cost_remove_um": 6, "hand": "rectangular",
      "object_position_um": [10, -20]})",
                                        ModelParams{});
  EXPECT_EQ(p.fingers, 4);
  EXPECT_EQ(p.radius_um, 2.5);
  EXPECT_EQ(p.mu, 0.1);
  EXPECT_EQ(p.pull_off_uN, 0.0);
  EXPECT_EQ(p.adhesion, AdhesionMode::kWorstCase);
  EXPECT_EQ(p.step_um, 0.5);
  EXPECT_EQ(p.gap_um, 1.0);
  EXPECT_EQ(p.corner_deg, 30.0);
  EXPECT_EQ(p.corner_clearance_um, 0.75);
  EXPECT_EQ(p.min_margin, 0.01);
  EXPECT_EQ(p.w_ext, (Vec3{1, -2, 3}));
  EXPECT_EQ(p.w_sub, (Vec3{0, 0.5, -1}));
  EXPECT_EQ(p.cost_add_um, 100.0);
  EXPECT_EQ(p.cost_readd_um, 4.0);
  EXPECT_EQ(p.cost_remove_um, 6.0);
  EXPECT_EQ(p.hand.preset, "rectangular");
  EXPECT_TRUE(p.hand.bases.empty());
  EXPECT_EQ(p.object_position_um, (Vec2{10, -20}));
}

TEST(ApplyConfigJsonTest, KeysOverrideOnlyThemselves) {
  ModelParams base;
  base.mu = 0.26;
  const ModelParams p = ApplyConfigJson(R"({"pull_off_uN": 1.5})", base);
  EXPECT_EQ(p.mu, 0.26);
  EXPECT_EQ(p.pull_off_uN, 1.5);
}

TEST(ApplyConfigJsonTest, ReadsCustomHandBases) {
  const ModelParams p = ApplyConfigJson(R"({"fingers": 2, "hand": {"bases": [
      {"home_um": [-50, 0], "region_min_um": [-80, -30], "region_max_um": [0, 30]},
      {"home_um": [50, 0], "region_min_um": [0, -30], "region_max_um": [80, 30]}]}})",
                                        ModelParams{});
  EXPECT_EQ(p.hand.preset, "custom");
  ASSERT_EQ(p.hand.bases.size(), 2u);
  EXPECT_EQ(p.hand.bases[1].home_um, (Vec2{50, 0}));
  EXPECT_EQ(p.hand.bases[1].region_min_um, (Vec2{0, -30}));
  EXPECT_EQ(p.hand.bases[1].region_max_um, (Vec2{80, 30}));
}

TEST(ApplyConfigJsonTest, PresetReplacesCustomBases) {
  ModelParams base;
  base.hand = {"custom", {{}, {}, {}}};
  const ModelParams p = ApplyConfigJson(R"({"hand": "default"})", base);
  EXPECT_EQ(p.hand.preset, "default");
  EXPECT_TRUE(p.hand.bases.empty());
}

TEST(ApplyConfigJsonTest, RejectsUnknownKeyNamingKeyAndValue) {
  EXPECT_THAT(ErrorOf(R"({"radius": 5})"),
              StartsWith("unknown configuration key \"radius\" (value 5); known keys: radius_um, "
                         "mu,"));
}

TEST(ApplyConfigJsonTest, RejectsWrongTypesNamingKeyAndValue) {
  EXPECT_EQ(ErrorOf(R"({"radius_um": "5"})"), "radius_um must be a number, got \"5\"");
  EXPECT_EQ(ErrorOf(R"({"mu": true})"), "mu must be a number, got true");
  EXPECT_EQ(ErrorOf(R"({"fingers": 3.5})"), "fingers must be an integer, got 3.5");
  EXPECT_EQ(ErrorOf(R"({"fingers": 99999999999})"),
            "fingers must be between 2 and 5, got 99999999999");
  EXPECT_EQ(ErrorOf(R"({"adhesion": "sticky"})"),
            "adhesion must be \"nominal\" or \"worst_case\", got \"sticky\"");
  EXPECT_EQ(ErrorOf(R"({"w_ext": [1, 2]})"),
            "w_ext must be [fx_uN, fy_uN, torque_uN_um] (three numbers), got [1,2]");
  EXPECT_EQ(ErrorOf(R"({"w_sub": [1, 2, "3"]})"),
            "w_sub must be [fx_uN, fy_uN, torque_uN_um] (three numbers), got [1,2,\"3\"]");
  EXPECT_EQ(ErrorOf(R"({"object_position_um": 4})"),
            "object_position_um must be [x, y] (two numbers), got 4");
}

TEST(ApplyConfigJsonTest, RejectsBadHands) {
  EXPECT_EQ(ErrorOf(R"({"hand": "square"})"),
            "hand must be \"default\", \"triangular\", \"rectangular\" or {\"bases\": [...]}, got "
            "\"square\"");
  EXPECT_EQ(ErrorOf(R"({"hand": {"bases": [], "size": 3}})"),
            "unknown configuration key \"hand.size\" (value 3); known keys: bases");
  EXPECT_EQ(ErrorOf(R"({"hand": {"bases": 1}})"), "hand.bases must be a list, got 1");
  EXPECT_EQ(ErrorOf(R"({"hand": {"bases": [{"home_um": [0, 0], "region_min_um": [0, 0]}]}})"),
            "hand.bases[0] needs \"region_max_um\", got "
            "{\"home_um\":[0,0],\"region_min_um\":[0,0]}");
  EXPECT_EQ(ErrorOf(R"({"hand": {"bases": [{"home_um": [0, "x"]}]}})"),
            "hand.bases[0].home_um must be [x, y] (two numbers), got [0,\"x\"]");
  EXPECT_THAT(ErrorOf(R"({"hand": {"bases": [{"home": [0, 0]}]}})"),
              StartsWith("unknown configuration key \"hand.bases[0].home\" (value [0,0])"));
}

TEST(ApplyConfigJsonTest, ValidatesTheResult) {
  EXPECT_EQ(ErrorOf(R"({"radius_um": -1})"), "radius_um must be positive, got -1");
  EXPECT_EQ(ErrorOf(R"({"fingers": 6})"), "fingers must be between 2 and 5, got 6");
  EXPECT_EQ(ErrorOf(R"({"cost_readd_um": 0})"), "cost_readd_um must be positive, got 0");
  // Three fingers by default, so two bases are one short.
  EXPECT_EQ(ErrorOf(R"({"hand": {"bases": [
      {"home_um": [0, 0], "region_min_um": [0, 0], "region_max_um": [1, 1]},
      {"home_um": [0, 0], "region_min_um": [0, 0], "region_max_um": [1, 1]}]}})"),
            "hand.bases must be one base per finger (3), got 2 bases");
}

// The placement's rotation (a device's stage puts the object turned by it): read,
// written back only when set (configurations without it keep their documents and
// cache keys), and refused outside [-180, 180] or when not a number, naming the value.
TEST(ApplyConfigJsonTest, ReadsThePlacementRotationAndRefusesBadValuesNamingThem) {
  const ModelParams p = ApplyConfigJson(R"({"object_rotation_deg": -120.5})", ModelParams{});
  EXPECT_EQ(p.object_rotation_deg, -120.5);
  EXPECT_EQ(ParamsToJson(p)["object_rotation_deg"], -120.5);
  EXPECT_EQ(ApplyConfigJson(ParamsToJson(p).dump(), ModelParams{}).object_rotation_deg, -120.5);
  EXPECT_FALSE(ParamsToJson(ModelParams{}).contains("object_rotation_deg"));
  EXPECT_EQ(ErrorOf(R"({"object_rotation_deg": 400})"), "object_rotation_deg must be in [-180, 180], got 400");
  EXPECT_EQ(ErrorOf(R"({"object_rotation_deg": "north"})"), "object_rotation_deg must be a number, got \"north\"");
}

TEST(ApplyConfigJsonTest, RejectsInvalidJsonAndNonObjects) {
  EXPECT_THAT(ErrorOf("{\"mu\": }"), StartsWith("configuration is not valid JSON"));
  EXPECT_EQ(ErrorOf("[1]"), "configuration must be a JSON object, got [1]");
}

std::string WriteConfig(const std::string& text) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto path = std::filesystem::path(::testing::TempDir()) /
                    (std::string("config_file_") + info->name() + ".json");
  std::ofstream(path) << text;
  return path.string();
}

TEST(ApplyConfigFileTest, ReadsTheFile) {
  EXPECT_EQ(ApplyConfigFile(WriteConfig(R"({"mu": 0.5})"), ModelParams{}).mu, 0.5);
}

TEST(ApplyConfigFileTest, ErrorsNameThePath) {
  const std::string path = WriteConfig(R"({"mu": -1})");
  EXPECT_THAT([&] { ApplyConfigFile(path, ModelParams{}); },
              ThrowsMessage<std::invalid_argument>(
                  StrEq("configuration file '" + path + "': mu must be non-negative, got -1")));
  EXPECT_THAT([] { ApplyConfigFile("/nonexistent/c.json", ModelParams{}); },
              ThrowsMessage<std::invalid_argument>(
                  StrEq("cannot read configuration file '/nonexistent/c.json': it does not exist")));
}

TEST(ParamsToJsonTest, HoldsExactlyTheConfigurationKeysInSortedOrder) {
  const nlohmann::json document = ParamsToJson(ModelParams{});
  std::vector<std::string> keys;
  for (const auto& [key, value] : document.items()) keys.push_back(key);
  const std::vector<std::string> expected = {
      "adhesion",      "corner_clearance_um", "corner_deg", "cost_add_um",
      "cost_readd_um", "cost_remove_um",      "fingers",    "gap_um",
      "hand",          "min_margin",          "mu",         "object_position_um",
      "pull_off_uN",   "radius_um",           "step_um",    "w_ext",
      "w_sub"};
  EXPECT_EQ(keys, expected);
}

TEST(ParamsToJsonTest, WritesTheDefaultsOfModelMd) {
  const nlohmann::json d = ParamsToJson(ModelParams{});
  EXPECT_EQ(d["fingers"], 3);
  EXPECT_EQ(d["radius_um"], 5.0);
  EXPECT_EQ(d["mu"], 0.3);
  EXPECT_EQ(d["step_um"], 0.25);
  EXPECT_EQ(d["corner_deg"], 20.0);
  EXPECT_EQ(d["adhesion"], "nominal");
  EXPECT_EQ(d["hand"], "default");
  EXPECT_EQ(d["w_ext"], nlohmann::json::array({0.0, 0.0, 0.0}));
  EXPECT_EQ(d["cost_add_um"], 150.0);
}

TEST(ParamsToJsonTest, RoundTripsThroughApplyConfigJson) {
  ModelParams p;
  p.fingers = 2;
  p.radius_um = 1.0 / 3;
  p.adhesion = AdhesionMode::kWorstCase;
  p.w_sub = {0.1, -0.2, 0.3};
  p.object_position_um = {1e-3, 5};
  p.hand = {"custom", {{{1, 2}, {0, 0}, {3, 4}}, {{-1, -2}, {-3, -4}, {0, 0}}}};
  const ModelParams back = ApplyConfigJson(ParamsToJson(p).dump(), ModelParams{});
  EXPECT_EQ(back.radius_um, p.radius_um);
  EXPECT_EQ(back.w_sub, p.w_sub);
  EXPECT_EQ(back.hand.bases[1].region_min_um, (Vec2{-3, -4}));
  EXPECT_EQ(ParamsToJson(back), ParamsToJson(p));
}

TEST(DefaultParamsForTest, UsesScenarioValuesForBuiltins) {
  const ModelParams p = DefaultParamsFor("builtin:polygon");
  EXPECT_EQ(p.mu, 0.26);
  EXPECT_EQ(p.pull_off_uN, 1.5);
  EXPECT_EQ(p.hand.preset, "triangular");
}

TEST(DefaultParamsForTest, UsesStructDefaultsForFiles) {
  EXPECT_EQ(ParamsToJson(DefaultParamsFor("parts/polygon.json")), ParamsToJson(ModelParams{}));
}

TEST(DefaultParamsForTest, RejectsUnknownBuiltin) {
  EXPECT_THAT([] { DefaultParamsFor("builtin:cube"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("unknown built-in object \"cube\"")));
}

}  // namespace
}  // namespace microdex

namespace microdex {
namespace {

// Verifies the finding "deeply nested JSON in --config crashes": refused, naming the file.
TEST(ApplyConfigFileTest, RefusesDeeplyNestedJsonNamingThePath) {
  const std::string path = WriteConfig(R"({"w_ext": )" + std::string(1'000'000, '[') +
                                       std::string(1'000'000, ']') + "}");
  EXPECT_THAT([&] { ApplyConfigFile(path, ModelParams{}); },
              ThrowsMessage<std::invalid_argument>(StrEq(
                  "configuration file '" + path + "': configuration nests deeper than 64 levels")));
}

// Verifies the finding "number overflow parsing '1e309'" names no file: it does now.
TEST(ApplyConfigFileTest, NumberOverflowNamesThePath) {
  const std::string path = WriteConfig(R"({"mu": 1e309})");
  EXPECT_THAT([&] { ApplyConfigFile(path, ModelParams{}); },
              ThrowsMessage<std::invalid_argument>(
                  StartsWith("configuration file '" + path + "': configuration is not valid JSON")));
}

}  // namespace
}  // namespace microdex
