#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/client/run_cli.h"

namespace microdex {
namespace {

using testing::CliResult;
using testing::ReadText;
using testing::RunCli;
using testing::TestDir;
using testing::WriteText;
using ::testing::HasSubstr;

// Verifies that bad input ends with status 2 and one "microdex: error:" line naming it.
void ExpectBadInput(const CliResult& result, const std::string& message) {
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_THAT(result.err, HasSubstr("microdex: error: "));
  EXPECT_THAT(result.err, HasSubstr(message));
  EXPECT_EQ(result.out, "");
}

std::string Polygon(const std::string& name, const std::string& vertices) {
  return R"({"name": ")" + name + R"(", "kind": "polygon", "vertices_um": )" + vertices + "}";
}

TEST(MapsCommandTest, RejectsObjectWithFewerThanThreePoints) {
  const auto dir = TestDir();
  WriteText(dir, "two.json", Polygon("two", "[[0, 0], [10, 0], [0, 0]]"));
  ExpectBadInput(RunCli(dir, "maps --object two.json --no-images"),
                 "object 'two' needs at least 3 distinct points, got 2");
}

TEST(MapsCommandTest, RejectsNonNumericCoordinate) {
  // JSON has no NaN; the nearest a file can come is a string where a number belongs.
  const auto dir = TestDir();
  WriteText(dir, "nan.json", Polygon("nan", R"([[0, 0], ["nan", 0], [0, 10]])"));
  ExpectBadInput(RunCli(dir, "maps --object nan.json --no-images"), R"(["nan",0])");
}

TEST(MapsCommandTest, RejectsCoordinateTooLargeForADouble) {
  const auto dir = TestDir();
  WriteText(dir, "huge.json", Polygon("huge", "[[0, 0], [1e999, 0], [0, 10]]"));
  ExpectBadInput(RunCli(dir, "maps --object huge.json --no-images"), "1e999");
}

TEST(MapsCommandTest, RejectsSelfIntersectingObject) {
  // Edges (0,0)-(10,10) and (10,0)-(0,20) cross; the signed area (50) is not zero.
  const auto dir = TestDir();
  WriteText(dir, "bowtie.json", Polygon("bowtie", "[[0, 0], [10, 10], [10, 0], [0, 20]]"));
  ExpectBadInput(RunCli(dir, "maps --object bowtie.json --no-images"),
                 "object 'bowtie' intersects itself");
}

TEST(MapsCommandTest, RejectsZeroAreaObject) {
  const auto dir = TestDir();
  WriteText(dir, "line.json", Polygon("line", "[[0, 0], [5, 0], [10, 0]]"));
  ExpectBadInput(RunCli(dir, "maps --object line.json --no-images"), "object 'line' has zero area");
}

TEST(MapsCommandTest, RejectsMissingObjectFile) {
  const auto dir = TestDir();
  ExpectBadInput(RunCli(dir, "maps --object absent.json --no-images"), "absent.json");
}

TEST(MapsCommandTest, RejectsUnknownBuiltinObject) {
  const auto dir = TestDir();
  ExpectBadInput(RunCli(dir, "maps --object builtin:teapot --no-images"), "teapot");
}

TEST(MapsCommandTest, RejectsNegativeRadiusInConfig) {
  const auto dir = TestDir();
  WriteText(dir, "config.json", R"({"radius_um": -1})");
  ExpectBadInput(RunCli(dir, "maps --config config.json --no-images"),
                 "radius_um must be positive, got -1");
}

TEST(MapsCommandTest, RejectsNegativeFrictionInConfig) {
  const auto dir = TestDir();
  WriteText(dir, "config.json", R"({"mu": -0.2})");
  ExpectBadInput(RunCli(dir, "maps --config config.json --no-images"),
                 "mu must be non-negative, got -0.2");
}

TEST(MapsCommandTest, RejectsUnknownConfigKey) {
  const auto dir = TestDir();
  WriteText(dir, "config.json", R"({"radius": 3})");
  ExpectBadInput(RunCli(dir, "maps --config config.json --no-images"),
                 "unknown configuration key \"radius\"");
}

TEST(MapsCommandTest, RejectsStepGivingMoreSamplesThanTheContourLimit) {
  // 800 um / 0.01 um = 80000 samples, over ContourLimits::max_samples (20000).
  const auto dir = TestDir();
  ExpectBadInput(RunCli(dir, "maps --object builtin:square200 --step-um 0.01 --no-images"),
                 "step_um 0.01 gives 80000 samples");
}

TEST(MapsCommandTest, RejectsStepWhoseFullMapsWouldNotFitInMemory) {
  // 800 um / 0.2 um = 4000 samples: C(4000, 3) ~ 1.1e10 sets, several bits each.
  const auto dir = TestDir();
  ExpectBadInput(RunCli(dir, "maps --object builtin:square200 --step-um 0.2 --no-images"),
                 "step_um 0.2 gives 4000 samples, whose full maps need");
}

TEST(MapsCommandTest, RejectsNonPositiveStepFlag) {
  const auto dir = TestDir();
  ExpectBadInput(RunCli(dir, "maps --object builtin:square200 --step-um -1 --no-images"),
                 "step_um must be positive, got -1");
}

TEST(MapsCommandTest, RejectsRemovedSampleOutsideTheSamples) {
  const auto dir = TestDir();
  ExpectBadInput(
      RunCli(dir, "maps --object builtin:square200 --step-um 8 --d3-removed-sample 100 --no-images"),
      "--d3-removed-sample must be a sample index in [0, 100), got 100");
}

TEST(MapsCommandTest, RejectsRemovedSampleOnAVertex) {
  // Sample 25 of the square at step 8 um sits on the corner (100, -100).
  const auto dir = TestDir();
  ExpectBadInput(
      RunCli(dir, "maps --object builtin:square200 --step-um 8 --d3-removed-sample 25 --no-images"),
      "--d3-removed-sample 25 is not an admissible sample (a vertex sample)");
}

TEST(MapsCommandTest, RejectsZeroThreads) {
  const auto dir = TestDir();
  ExpectBadInput(RunCli(dir, "maps --threads 0 --no-images"), "--threads must be at least 1, got 0");
}

TEST(MapsCommandTest, RejectsPositionalArgument) {
  const auto dir = TestDir();
  ExpectBadInput(RunCli(dir, "maps square"), "unexpected argument 'square'");
}

TEST(MapsCommandTest, HelpListsEveryFlag) {
  const auto dir = TestDir();
  const CliResult result = RunCli(dir, "maps --help");
  EXPECT_EQ(result.exit_code, 0);
  for (const char* flag : {"--object SPEC", "--config FILE", "--step-um X", "--threads N", "--json",
                           "--out DIR", "--no-images", "--d3-removed-sample N", "--help"}) {
    EXPECT_THAT(result.out, HasSubstr(flag));
  }
  EXPECT_EQ(result.err, "");
}

// The 200 um square at step 8 um, drawn here: 100 samples, 25 per side, sample 25 q
// on corner q (a vertex sample), sides counter-clockwise from (-100, -100).
struct SquareSample {
  std::array<double, 2> p;
  std::array<double, 2> n;  // outward normal
  bool admissible;
};

std::vector<SquareSample> SquareSamples() {
  const std::array<std::array<double, 2>, 4> corners = {{{-100, -100}, {100, -100}, {100, 100}, {-100, 100}}};
  const std::array<std::array<double, 2>, 4> normals = {{{0, -1}, {1, 0}, {0, 1}, {-1, 0}}};
  std::vector<SquareSample> samples;
  for (int j = 0; j < 100; ++j) {
    const int side = j / 25, along = j % 25;
    const auto& a = corners[side];
    const auto& b = corners[(side + 1) % 4];
    const double t = along / 25.0;
    samples.push_back({{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])}, normals[side], along != 0});
  }
  return samples;
}

bool DiscsClear(const SquareSample& a, const SquareSample& b, double r) {
  const double dx = (a.p[0] + r * a.n[0]) - (b.p[0] + r * b.n[0]);
  const double dy = (a.p[1] + r * a.n[1]) - (b.p[1] + r * b.n[1]);
  return std::hypot(dx, dy) >= 2 * r;
}

// Two frictional contacts without adhesion are in force closure exactly when the
// segment between them lies strictly inside both friction cones (Nguyen 1988).
bool NonStickyPairInEquilibrium(const SquareSample& a, const SquareSample& b, double mu) {
  const double dx = b.p[0] - a.p[0], dy = b.p[1] - a.p[1], len = std::hypot(dx, dy);
  const double cos_limit = 1 / std::sqrt(1 + mu * mu);
  const double at_a = -(dx * a.n[0] + dy * a.n[1]) / len;  // along a's inward normal
  const double at_b = (dx * b.n[0] + dy * b.n[1]) / len;   // along b's inward normal
  return at_a > cos_limit && at_b > cos_limit;
}

class SquareMapsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One directory per process: ctest runs each test of this suite in its own.
    dir_ = new std::filesystem::path(TestDirFor("SquareMapsTest." + std::to_string(getpid())));
    result_ = new CliResult(RunCli(*dir_, "maps --object builtin:square200 --step-um 8 --json --out images"));
    json_ = new nlohmann::json(nlohmann::json::parse(result_->out));
  }
  static void TearDownTestSuite() {
    delete json_;
    delete result_;
    delete dir_;
  }
  static std::filesystem::path TestDirFor(const std::string& name) {
    auto dir = std::filesystem::path(::testing::TempDir()) / "microdex_cli" / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
  }
  static std::uint64_t Count(const nlohmann::json& counts, int k) {
    return counts.at(std::to_string(k)).get<std::uint64_t>();
  }

  static std::filesystem::path* dir_;
  static CliResult* result_;
  static nlohmann::json* json_;
};

std::filesystem::path* SquareMapsTest::dir_ = nullptr;
CliResult* SquareMapsTest::result_ = nullptr;
nlohmann::json* SquareMapsTest::json_ = nullptr;

TEST_F(SquareMapsTest, SucceedsSilentlyOnStderrWhenItIsNotATerminal) {
  EXPECT_EQ(result_->exit_code, 0) << result_->err;
  EXPECT_EQ(result_->err, "");
}

TEST_F(SquareMapsTest, ReportsSamplesAndStep) {
  const nlohmann::json& j = *json_;
  EXPECT_EQ(j["object"], "builtin:square200");
  EXPECT_EQ(j["object_name"], "square200");
  EXPECT_EQ(j["samples"], 100);
  EXPECT_DOUBLE_EQ(j["step_um"].get<double>(), 8.0);
  EXPECT_EQ(j["vertex_samples"], 4);
  EXPECT_EQ(j["admissible_samples"], 96);
  EXPECT_DOUBLE_EQ(j["params"]["step_um"].get<double>(), 8.0);
  EXPECT_GE(j["seconds"].get<double>(), 0.0);
}

TEST_F(SquareMapsTest, CountsAreConsistentWithTheModel) {
  const nlohmann::json& j = *json_;
  for (const nlohmann::json* maps : {&j, &j["non_sticky"]}) {
    EXPECT_EQ(Count((*maps)["M"], 1), 0u);  // MODEL.md section 5: M_1 is empty
    EXPECT_EQ(Count((*maps)["D"], 2), 0u);  // so D_2 is too
    EXPECT_FALSE((*maps)["D"].contains("1"));
    EXPECT_LE(Count((*maps)["M"], 3), 161700u);  // C(100, 3)
    EXPECT_LE(Count((*maps)["D"], 3), 3 * Count((*maps)["M"], 3));
    for (int k = 1; k <= 3; ++k) EXPECT_EQ(Count((*maps)["I"], k), Count((*maps)["M"], k));  // w_sub = 0
    EXPECT_DOUBLE_EQ((*maps)["fractions"]["M"]["2"].get<double>(), Count((*maps)["M"], 2) / 4950.0);
    EXPECT_DOUBLE_EQ((*maps)["fractions"]["M"]["3"].get<double>(), Count((*maps)["M"], 3) / 161700.0);
  }
}

TEST_F(SquareMapsTest, StickyEquilibriaAreTheGeometricallyAdmissibleSets) {
  // MODEL.md section 5: with mu > 0 every admissible pair of sticky contacts is in
  // M_2, hence (monotone) every admissible triple is in M_3.
  const nlohmann::json& j = *json_;
  const double r = j["params"]["radius_um"].get<double>();
  ASSERT_GT(j["params"]["pull_off_uN"].get<double>(), 0.0);
  ASSERT_EQ(j["params"]["gap_um"].get<double>(), 0.0);
  const std::vector<SquareSample> s = SquareSamples();
  std::uint64_t pairs = 0, triples = 0;
  for (int c = 0; c < 100; ++c) {
    for (int b = 0; b < c; ++b) {
      if (!s[b].admissible || !s[c].admissible || !DiscsClear(s[b], s[c], r)) continue;
      ++pairs;
      for (int a = 0; a < b; ++a) {
        triples += s[a].admissible && DiscsClear(s[a], s[b], r) && DiscsClear(s[a], s[c], r);
      }
    }
  }
  EXPECT_EQ(Count(j["M"], 2), pairs);
  EXPECT_EQ(Count(j["M"], 3), triples);
}

TEST_F(SquareMapsTest, NonStickyPairsAreTheForceClosurePairs) {
  const nlohmann::json& j = *json_;
  const double r = j["params"]["radius_um"].get<double>(), mu = j["params"]["mu"].get<double>();
  const std::vector<SquareSample> s = SquareSamples();
  std::uint64_t pairs = 0;
  for (int b = 0; b < 100; ++b) {
    for (int a = 0; a < b; ++a) {
      pairs += s[a].admissible && s[b].admissible && DiscsClear(s[a], s[b], r) &&
               NonStickyPairInEquilibrium(s[a], s[b], mu);
    }
  }
  EXPECT_GT(pairs, 0u);
  EXPECT_EQ(Count(j["non_sticky"]["M"], 2), pairs);
}

TEST_F(SquareMapsTest, EveryCompatibleNonStickyPairIsRemovable) {
  // MODEL.md section 5: without adhesion and w_ext = 0, "100 % of M_2 is in D_3".
  const nlohmann::json& share = (*json_)["non_sticky"]["d3_share"];
  EXPECT_GT(share["all"]["compatible"].get<std::uint64_t>(), 0u);
  EXPECT_EQ(share["all"]["removable"], share["all"]["compatible"]);
  EXPECT_DOUBLE_EQ(share["all"]["fraction"].get<double>(), 1.0);
  EXPECT_EQ(share["slice"]["removable"], share["slice"]["compatible"]);
  EXPECT_EQ(Count((*json_)["non_sticky"]["D"], 3), share["all"]["removable"].get<std::uint64_t>());
}

TEST_F(SquareMapsTest, StickyShareCountsEveryRemovableMember) {
  const nlohmann::json& j = *json_;
  const nlohmann::json& all = j["d3_share"]["all"];
  EXPECT_EQ(all["removable"].get<std::uint64_t>(), Count(j["D"], 3));
  EXPECT_LE(all["removable"].get<std::uint64_t>(), all["compatible"].get<std::uint64_t>());
  const int removed = j["d3_share"]["removed_sample"];
  EXPECT_DOUBLE_EQ(j["d3_share"]["removed_s_um"].get<double>(), 8.0 * removed);
  EXPECT_NE(removed % 25, 0);  // an admissible sample
}

TEST_F(SquareMapsTest, WritesTheImagesItReports) {
  const nlohmann::json& images = (*json_)["images"];
  for (const char* kind : {"m2_png", "m2_svg", "m2_overlay_png", "m2_overlay_svg", "d3_slice_png",
                           "d3_slice_svg", "object_svg"}) {
    ASSERT_TRUE(images.contains(kind)) << kind;
    const std::string path = images[kind];
    EXPECT_EQ(path.rfind("images/square200_", 0), 0u) << path;
    const std::string text = ReadText(*dir_ / path);
    if (path.ends_with(".png")) {
      EXPECT_EQ(text.substr(0, 8), "\x89PNG\r\n\x1a\n") << path;
    } else {
      EXPECT_NE(text.find("<svg"), std::string::npos) << path;
    }
  }
}

TEST(MapsCommandTest, NonStickyConfigHasNoComparisonOrOverlay) {
  const auto dir = TestDir();
  WriteText(dir, "config.json", R"({"pull_off_uN": 0})");
  const CliResult result =
      RunCli(dir, "maps --object builtin:square200 --step-um 8 --config config.json --json --out out");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json j = nlohmann::json::parse(result.out);
  EXPECT_FALSE(j.contains("non_sticky"));
  EXPECT_FALSE(j["images"].contains("m2_overlay_png"));
  EXPECT_DOUBLE_EQ(j["d3_share"]["all"]["fraction"].get<double>(), 1.0);
}

TEST(MapsCommandTest, StepFlagOverridesConfigStep) {
  const auto dir = TestDir();
  WriteText(dir, "config.json", R"({"step_um": 0.5})");
  const CliResult result = RunCli(
      dir, "maps --object builtin:square200 --config config.json --step-um=16 --json --no-images");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json j = nlohmann::json::parse(result.out);
  EXPECT_EQ(j["samples"], 50);
  EXPECT_FALSE(j.contains("images"));
}

TEST(MapsCommandTest, ChosenRemovedSampleIsReported) {
  const auto dir = TestDir();
  const CliResult result = RunCli(
      dir, "maps --object builtin:square200 --step-um 8 --d3-removed-sample 10 --json --out out");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json j = nlohmann::json::parse(result.out);
  EXPECT_EQ(j["d3_share"]["removed_sample"], 10);
  EXPECT_EQ(j["images"]["d3_slice_png"], "out/square200_d3_slice_10.png");
  EXPECT_TRUE(std::filesystem::exists(dir / "out/square200_d3_slice_10.png"));
}

TEST(MapsCommandTest, DefaultRunSummarizesBuiltinArbitraryAndWritesImages) {
  // The README's first command: no flags at all.
  const auto dir = TestDir();
  const CliResult result = RunCli(dir, "maps");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* text : {"arbitrary (builtin:arbitrary)", "|M_1|", "|M_2|", "|M_3|", "|D_2|",
                           "|D_3|", "|I_2|", "seconds", "D_3 among M_2", "non-sticky",
                           "images written:", "microdex-out/arbitrary_m2.png",
                           "microdex-out/arbitrary_object.svg"}) {
    EXPECT_THAT(result.out, HasSubstr(text));
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "microdex-out/arbitrary_m2_overlay.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "microdex-out/arbitrary_m2_overlay.svg"));
}

}  // namespace
}  // namespace microdex
