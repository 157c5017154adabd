#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/client/run_cli.h"

namespace microdex {
namespace {

using testing::CliResult;
using ::testing::HasSubstr;
using testing::RunCli;
using testing::TestDir;

// The paper's figures: 129.64 degrees reached for 132, 199.25 for 206.
constexpr double kPaperArbitrary = 100.0 * (132.0 - 129.64) / 132.0;
constexpr double kPaperPolygon = 100.0 * (206.0 - 199.25) / 206.0;

TEST(ReportCommandTest, TablePrintsBothScenariosInBothModesWithThePapersFigures) {
  const CliResult result = RunCli(TestDir(), "report --pose noisy");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_THAT(result.out, HasSubstr("error sources  finger radius x1.020, calibration scale "
                                    "+0.50 % and rotation 0.20 deg, repeatability 0.30 % of r"));
  std::istringstream lines(result.out);
  std::string line;
  std::vector<std::vector<std::string>> rows;
  bool header = false;
  while (std::getline(lines, line)) {
    if (line.starts_with("scenario ")) {
      header = true;
      EXPECT_THAT(line, ::testing::MatchesRegex("scenario +mode +requested +planned +tracked +true "
                                                "+err/plan +err/req +paper"));
      continue;
    }
    if (!header || line.empty()) {
      if (header && line.empty()) break;
      continue;
    }
    std::istringstream words(line);
    std::vector<std::string> row;
    for (std::string w; words >> w;) row.push_back(w);
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 4u) << result.out;
  const char* scenarios[] = {"arbitrary", "arbitrary", "polygon", "polygon"};
  for (int i = 0; i < 4; ++i) {
    // scenario, mode (two words), 4 rotations, 3 percentages with their % signs.
    ASSERT_EQ(rows[i].size(), 13u) << line;
    EXPECT_EQ(rows[i][0], scenarios[i]);
    EXPECT_EQ(rows[i][1], i % 2 == 0 ? "open" : "closed");
    EXPECT_EQ(rows[i][3], i < 2 ? "132.00" : "206.00");
    EXPECT_EQ(rows[i][11], i < 2 ? "1.79" : "3.28");
  }
}

// Verifies the target with the vision pipeline as the pose source: closed loop
// within 0.5 % of the requested rotation (it shortens the plan's last roll when that
// overshoots the request, as arbitrary's 137.40 deg for 132 does) and better than
// open loop against it, and the JSON's numbers agree with each other.
TEST(ReportCommandTest, ClosedLoopIsWithinHalfAPercentAndBeatsOpenLoop) {
  const auto dir = TestDir();
  const CliResult result = RunCli(dir, "report --json --out out");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json report = nlohmann::json::parse(result.out);
  EXPECT_THAT(report["pose_source"].get<std::string>(), HasSubstr("vision"));
  ASSERT_EQ(report["results"].size(), 4u);
  for (int s = 0; s < 2; ++s) {
    const nlohmann::json& open = report["results"][2 * s];
    const nlohmann::json& closed = report["results"][2 * s + 1];
    EXPECT_EQ(open["mode"], "open loop");
    EXPECT_EQ(closed["mode"], "closed loop");
    EXPECT_EQ(open["scenario"], closed["scenario"]);
    EXPECT_TRUE(open["completed"]);
    EXPECT_TRUE(closed["completed"]);
    EXPECT_LE(closed["error_vs_requested_percent"].get<double>(), 0.5);
    EXPECT_LT(closed["error_vs_requested_percent"].get<double>(),
              open["error_vs_requested_percent"].get<double>());
    for (const nlohmann::json* row : {&open, &closed}) {
      const double tracked = (*row)["tracked_final_deg"], planned = (*row)["planned_reached_deg"];
      const double requested = (*row)["requested_deg"];
      EXPECT_NEAR((*row)["error_vs_planned_percent"].get<double>(),
                  100 * std::abs(tracked - planned) / planned, 1e-9);
      EXPECT_NEAR((*row)["error_vs_requested_percent"].get<double>(),
                  100 * std::abs(tracked - requested) / requested, 1e-9);
      EXPECT_EQ((*row)["steps"].back()["tracked_deg"].get<double>(), tracked);
    }
    EXPECT_NEAR(open["paper_error_percent"].get<double>(), s == 0 ? kPaperArbitrary : kPaperPolygon,
                1e-12);
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "report.json"));
  EXPECT_THAT(testing::ReadText(dir / "out" / "report.txt"), HasSubstr("closed loop"));
}

// Verifies the finding "report files that fail to write are not errors": exit 1,
// naming the file.
TEST(ReportCommandTest, AReportFileThatCannotBeWrittenIsAnError) {
  const auto dir = TestDir();
  std::filesystem::create_directories(dir / "out" / "report.json");  // a directory in its way
  const CliResult result = RunCli(dir, "report --out out");
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_THAT(result.err, HasSubstr("cannot write 'out/report.json'"));
}

TEST(ReportCommandTest, RejectsAnUnknownPoseSource) {
  const CliResult result = RunCli(TestDir(), "report --pose camera");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("--pose must be vision or noisy, got 'camera'"));
}

TEST(ReportCommandTest, RejectsAStrayArgument) {
  const CliResult result = RunCli(TestDir(), "report extra");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("unexpected argument 'extra'"));
}

}  // namespace
}  // namespace microdex
