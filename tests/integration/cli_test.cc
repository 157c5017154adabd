// The real `microdex` binary offline and with --server against a real microdex-server
// (issue 5: "every command ... prints exactly what the offline command prints"): each
// test runs one command twice, in two working directories with the same --out, and
// compares stdout and every written file byte for byte. The only lines allowed to
// differ are timing lines (wall-clock seconds), which are masked on both sides.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/integration/cli_process.h"
#include "tests/integration/server_process.h"

namespace microdex {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::MaskTimingLines;
using testing::ReadTree;
using testing::RunCli;
using testing::ServerProcess;
using testing::TempDir;

// The timing lines of each output: the plan summary's search time, the maps summary's
// seconds row, the experiment summary's wall time, and the JSON timing members.
const std::vector<std::string> kTimingMarkers = {
    "search    ", "seconds    ", "wall time ", "\"seconds\": ", "_seconds\": "};

class CliRemoteTest : public ::testing::Test {
 protected:
  CliRemoteTest() : server_(dir_.path() / "cache") {
    fs::create_directories(offline_dir());
    fs::create_directories(remote_dir());
  }

  fs::path offline_dir() const { return dir_.path() / "offline"; }
  fs::path remote_dir() const { return dir_.path() / "remote"; }

  // Runs `args` offline and through the server; expects both to succeed with the same
  // stdout and files (timing lines masked), and returns the offline run.
  CliRun ExpectSameOutput(std::vector<std::string> args) {
    CliRun offline = RunCli(offline_dir(), args);
    args.insert(args.end(), {"--server", server_.address()});
    const CliRun remote = RunCli(remote_dir(), args);
    EXPECT_EQ(offline.exit_code, 0) << offline.err;
    EXPECT_EQ(remote.exit_code, 0) << remote.err;
    EXPECT_FALSE(offline.out.empty());
    EXPECT_EQ(MaskTimingLines(offline.out, kTimingMarkers), MaskTimingLines(remote.out, kTimingMarkers));
    const auto offline_files = ReadTree(offline_dir()), remote_files = ReadTree(remote_dir());
    std::vector<std::string> offline_names, remote_names;
    for (const auto& [name, bytes] : offline_files) offline_names.push_back(name);
    for (const auto& [name, bytes] : remote_files) remote_names.push_back(name);
    EXPECT_EQ(offline_names, remote_names);
    for (const auto& [name, bytes] : offline_files) {
      const auto it = remote_files.find(name);
      if (it == remote_files.end()) continue;
      EXPECT_EQ(MaskTimingLines(bytes, kTimingMarkers), MaskTimingLines(it->second, kTimingMarkers))
          << name << " differs";
    }
    return offline;
  }

  TempDir dir_;
  ServerProcess server_;
};

TEST_F(CliRemoteTest, PlanSummaryStoryboardAndTrajectoryMatchOffline) {
  const CliRun run = ExpectSameOutput(
      {"plan", "--object", "builtin:polygon", "--out", "out", "--csv", "out/trajectory.csv"});
  EXPECT_NE(run.out.find("status    found"), std::string::npos) << run.out;
  EXPECT_TRUE(fs::exists(offline_dir() / "out" / "polygon_plan.png"));
  EXPECT_TRUE(fs::exists(offline_dir() / "out" / "trajectory.csv"));
}

TEST_F(CliRemoteTest, PlanJsonMatchesOffline) {
  const CliRun run =
      ExpectSameOutput({"plan", "--object", "builtin:arbitrary", "--json", "--no-files"});
  EXPECT_NE(run.out.find("\"steps\""), std::string::npos);
}

TEST_F(CliRemoteTest, MapsSummaryAndFiguresMatchOffline) {
  const CliRun run = ExpectSameOutput({"maps", "--object", "builtin:polygon", "--out", "out"});
  EXPECT_NE(run.out.find("|M_2|"), std::string::npos) << run.out;
  EXPECT_EQ(ReadTree(offline_dir() / "out").size(), 7u);  // m2, overlay, d3 slice x2, object
}

TEST_F(CliRemoteTest, MapsJsonMatchesOffline) {
  const CliRun run = ExpectSameOutput(
      {"maps", "--object", "builtin:polygon", "--step-um", "3", "--json", "--no-images"});
  EXPECT_NE(run.out.find("\"step_um\": 3"), std::string::npos) << run.out;
}

TEST_F(CliRemoteTest, ExperimentSummaryJsonCsvAndFiguresMatchOffline) {
  const CliRun run = ExpectSameOutput({"experiment", "--object", "builtin:polygon", "--rotations",
                                       "45,90", "--trials", "3", "--out", "out"});
  EXPECT_NE(run.out.find("paired over the trials"), std::string::npos) << run.out;
  for (const char* file : {"experiment.json", "trials.csv", "polygon_m2_overlay.png",
                           "polygon_costs.svg"}) {
    EXPECT_TRUE(fs::exists(offline_dir() / "out" / file)) << file;
  }
}

TEST_F(CliRemoteTest, ExperimentShardsMatchOfflineAndMergeToTheWholeStudy) {
  const std::vector<std::string> study = {"experiment", "--object", "builtin:polygon",
                                          "--rotations", "90", "--trials", "4", "--out", "out"};
  for (const char* shard : {"0/2", "1/2"}) {
    std::vector<std::string> args = study;
    args.insert(args.end(), {"--shard", shard, "--json"});
    ExpectSameOutput(args);
  }
  // The remote shards merged give the offline whole study (but for timing).
  const CliRun merged = RunCli(remote_dir(), {"experiment", "merge", "--json", "--no-images", "--out",
                                              "merged", "out/experiment.shard-0-of-2.json",
                                              "out/experiment.shard-1-of-2.json"});
  std::vector<std::string> whole_args = study;
  whole_args.insert(whole_args.end(), {"--json", "--no-images"});
  const CliRun whole = RunCli(offline_dir(), whole_args);
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const std::vector<std::string> timing = {"_seconds\": ", "\"parts\": "};
  EXPECT_EQ(MaskTimingLines(merged.out, timing), MaskTimingLines(whole.out, timing));
}

// A drawing in millimetres (20 x 20 mm, a 10 x 8 unit rectangle) in both working
// directories: 10 x 8 mm as drawn, 50 x 40 um at --um-per-unit 5.
void WriteMillimetreDrawing(const fs::path& dir) {
  std::ofstream(dir / "part.svg") << R"svg(<svg width="20mm" height="20mm" viewBox="0 0 20 20">
    <rect x="5" y="5" width="10" height="8"/></svg>)svg";
}

TEST_F(CliRemoteTest, UmPerUnitScalesTheDrawingSentToTheServer) {
  WriteMillimetreDrawing(offline_dir());
  WriteMillimetreDrawing(remote_dir());
  const CliRun run = ExpectSameOutput({"maps", "--object", "part.svg", "--um-per-unit", "5",
                                       "--step-um", "2", "--no-images"});
  // 180 um of perimeter (2 x (50 + 40)) at a 2 um step.
  EXPECT_NE(run.out.find("samples   90 at step 2 um"), std::string::npos) << run.out;
  const CliRun remote = RunCli(remote_dir(), {"plan", "--object", "part.svg", "--um-per-unit", "5",
                                              "--step-um", "2", "--rotate", "10", "--json",
                                              "--no-files", "--server", server_.address()});
  EXPECT_NE(remote.out.find("\"samples\": 90,"), std::string::npos) << remote.out;
  EXPECT_EQ(remote.err.find("warning"), std::string::npos) << remote.err;
}

// The warnings come from the server's reply: with --server the client does not work
// them out itself.
TEST_F(CliRemoteTest, ServerReturnsTheObjectWarnings) {
  WriteMillimetreDrawing(remote_dir());
  const std::string expected =
      "warning: object 'part' is 1e+04 x 8000 um, outside the usual 1 to 200 um";
  const CliRun maps = RunCli(remote_dir(), {"maps", "--object", "part.svg", "--step-um", "400",
                                            "--no-images", "--server", server_.address()});
  EXPECT_EQ(maps.exit_code, 0) << maps.err;
  EXPECT_NE(maps.err.find(expected), std::string::npos) << maps.err;
  EXPECT_EQ(maps.err.find(expected), maps.err.rfind(expected)) << "printed twice: " << maps.err;
  const CliRun plan =
      RunCli(remote_dir(), {"plan", "--object", "part.svg", "--step-um", "400", "--rotate", "10",
                            "--max-expansions", "20", "--no-files", "--server", server_.address()});
  EXPECT_NE(plan.err.find(expected), std::string::npos) << plan.err;
  EXPECT_EQ(plan.err.find(expected), plan.err.rfind(expected)) << "printed twice: " << plan.err;
  const CliRun experiment =
      RunCli(remote_dir(), {"experiment", "--object", "part.svg", "--step-um", "400", "--rotations", "10",
                            "--trials", "1", "--conditions", "non-sticky", "--max-expansions", "20",
                            "--no-images", "--out", "study", "--server", server_.address()});
  EXPECT_EQ(experiment.exit_code, 0) << experiment.err;
  EXPECT_NE(experiment.err.find(expected), std::string::npos) << experiment.err;
  EXPECT_EQ(experiment.err.find(expected), experiment.err.rfind(expected))
      << "printed twice: " << experiment.err;
}

TEST(CliRemoteLimitTest, RequestOverTheServersLimitFailsWithTheLimitNamed) {
  TempDir dir;
  ServerProcess server(dir.path() / "cache", {"--max-samples", "50"});
  for (const char* command : {"plan", "maps", "experiment"}) {
    const CliRun run = RunCli(dir.path(), {command, "--object", "builtin:polygon", "--server",
                                           server.address(), "--out", "out"});
    EXPECT_NE(run.exit_code, 0) << command;
    EXPECT_NE(run.err.find("RESOURCE_EXHAUSTED"), std::string::npos) << command << ": " << run.err;
    EXPECT_NE(run.err.find("limit of 50"), std::string::npos) << command << ": " << run.err;
  }
}

}  // namespace
}  // namespace microdex
