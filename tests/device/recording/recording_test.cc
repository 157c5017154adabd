#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>

#include "device/recording/recording_reader.h"
#include "device/recording/recording_summary.h"
#include "device/recording/recording_writer.h"

namespace microdex::device {
namespace {

namespace fs = std::filesystem;

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr std::int64_t kSecond = 1000000000;
constexpr std::int64_t kT0 = 1800000000 * kSecond;  // 2027-01-15T08:00:00Z

class RecordingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("recording_test-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static RecordingHeader Header(const std::string& execution_id) {
    RecordingHeader h;
    h.t_ns = kT0;
    h.device_id = "dev";
    h.software_version = "1.2.3";
    h.stage_driver = "sim";
    h.object_name = "arbitrary";
    h.object_id = "sha256:abc";
    h.hand_digest = "hand:def";
    h.fingers = 2;
    h.finger_radius_um = 10;
    h.execution_id = execution_id;
    h.scenario = "arbitrary 90 deg, closed loop";
    h.requested_deg = 90;
    h.planned_deg = 95;
    return h;
  }
  static RecordedPose Pose(double t_s, std::int64_t frame, double theta_deg, bool ok = true) {
    return {{{frame * 0.5, 0}, theta_deg * kRadPerDeg}, ok, 0.9, frame, kT0 + static_cast<std::int64_t>(t_s * kSecond)};
  }

  // A recording of two goals (steps 1 and 2) rolling the object from 170 degrees over
  // +-180 to 265 (= -95) degrees; frame 3 lost, frame 5 never recorded.
  fs::path WriteExample() {
    RecordingWriter writer({dir_, 10}, Header("exec-1"));
    EXPECT_EQ(writer.part_path().extension(), ".part");
    writer.Write(Pose(0.0, 1, 170));  // the scene before the first goal
    RecordedGoal first{kT0 + kSecond, "g1", "server", {{0.0, {{{0, 0}, true}, {{1, 1}, false}}}},
                       {{0.0, 0, 1}, {1.0, 45, 1}}};
    writer.Write(first);
    writer.Write(RecordedStatus{kT0 + kSecond, "g1", "executing", "", 0});
    writer.Write(RecordedFeedback{kT0 + kSecond + kSecond / 2, {"g1", 0.5, 0, 1, 2.5}});
    writer.Write(RecordedStage{{{{0, 0}, true}, {{1, 1}, false}}, false, "", kT0 + kSecond});
    writer.Write(Pose(1.5, 2, 170 + 30));
    writer.Write(Pose(2.0, 3, 0, false));   // lost
    writer.Write(Pose(2.1, 4, 170 + 44));
    RecordedGoal second{kT0 + 3 * kSecond, "g2", "server", {}, {{0.0, 45, 2}, {2.0, 95, 2}}};
    writer.Write(second);
    // The follower reached the end of g2 at 4.5 s, not at 3 + 2 s.
    writer.Write(RecordedFeedback{kT0 + 4 * kSecond + kSecond / 2, {"g2", 2.0, 1, 2, 0.5}});
    writer.Write(Pose(5.2, 6, 170 + 93));
    writer.Write(RecordedStatus{kT0 + 5 * kSecond, "g2", "succeeded", "", 1});
    return writer.Finish({kT0 + 6 * kSecond, "succeeded", "", 2});
  }

  void Write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name, std::ios::binary) << text; }
  std::string ReadError(const fs::path& path) {
    try {
      ReadRecording(path.string());
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no error)";
  }

  fs::path dir_;
};

TEST_F(RecordingTest, WrittenRecordingReadsBackWholeUnderItsFinishedName) {
  const fs::path path = WriteExample();
  EXPECT_EQ(path.filename().string(), "20270115T080000.000Z-exec-1.jsonl");
  EXPECT_EQ(ListRecordings(dir_), (std::vector<fs::path>{path}));
  const Recording r = ReadRecording(path.string());
  EXPECT_EQ(r.header.version, 1);
  EXPECT_EQ(r.header.scenario, "arbitrary 90 deg, closed loop");
  EXPECT_EQ(r.header.object_id, "sha256:abc");
  ASSERT_EQ(r.goals.size(), 2u);
  EXPECT_EQ(r.goals[0].trajectory[0].fingers[1].position_um, (Vec2{1, 1}));
  EXPECT_TRUE(r.goals[0].trajectory[0].fingers[0].engaged);
  EXPECT_EQ(r.goals[1].planned[1].rotation_deg, 95);
  EXPECT_EQ(r.statuses.size(), 2u);
  EXPECT_EQ(r.feedback[0].feedback.max_following_error_um, 2.5);
  EXPECT_EQ(r.stages.size(), 1u);
  ASSERT_EQ(r.poses.size(), 5u);
  EXPECT_NEAR(r.poses[1].pose_stage.theta_rad, 200 * kRadPerDeg, 1e-12);
  EXPECT_FALSE(r.poses[2].tracking_ok);
  EXPECT_EQ(r.end.goals, 2);
}

TEST_F(RecordingTest, SummaryUnwrapsTheTrackedRotationAndGivesTheErrorAtEachStepEnd) {
  const RecordingSummary s = SummariseRecording(ReadRecording(WriteExample().string()));
  EXPECT_EQ(s.goals, 2);
  EXPECT_NEAR(s.tracked_final_deg, 93, 1e-9);  // 170 -> 263 through 180, unwrapped
  EXPECT_NEAR(s.duration_s, 5.0, 1e-9);        // first goal at 1 s, end at 6 s
  EXPECT_EQ(s.frames, 5);
  EXPECT_EQ(s.frames_lost, 1);
  EXPECT_EQ(s.frames_missing, 1);
  EXPECT_EQ(s.max_following_error_um, 2.5);
  ASSERT_EQ(s.steps.size(), 2u);
  // Step 1 ends at 2 s (1 s into g1): the first tracked frame at or after it is frame
  // 4 at 2.1 s (frame 3 was lost), 44 degrees: 1 below the plan's 45.
  EXPECT_EQ(s.steps[0].goal_id, "g1");
  EXPECT_EQ(s.steps[0].step, 1);
  EXPECT_NEAR(s.steps[0].t_s, 1.0, 1e-9);
  EXPECT_NEAR(s.steps[0].error_deg, -1.0, 1e-9);
  // Step 2 ends when g2's feedback reached its t_s 2.0, 3.5 s after the first goal:
  // frame 6 (93 degrees) against 95.
  EXPECT_NEAR(s.steps[1].t_s, 3.5, 1e-9);
  EXPECT_NEAR(s.steps[1].tracked_deg, 93, 1e-9);
  EXPECT_NEAR(s.steps[1].error_deg, -2.0, 1e-9);
  EXPECT_EQ(s.trace.planned.size(), 4u);
  EXPECT_EQ(s.trace.tracked.size(), 4u);
  EXPECT_NEAR(s.trace.tracked.back().position_um.x, 2.5, 1e-12);  // frame 6 at x 3, from 0.5
}

TEST_F(RecordingTest, KeepsOnlyTheNewestRecordings) {
  for (int i = 0; i < 4; ++i) {
    RecordingHeader h = Header("e" + std::to_string(i));
    h.t_ns = kT0 + i * kSecond;
    RecordingWriter writer({dir_, 2}, h);
    writer.Write(Pose(0, 1, 0));
    writer.Finish({h.t_ns, "succeeded", "", 0});
  }
  const std::vector<fs::path> kept = ListRecordings(dir_);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].filename().string(), "20270115T080002.000Z-e2.jsonl");
  EXPECT_EQ(kept[1].filename().string(), "20270115T080003.000Z-e3.jsonl");
}

TEST_F(RecordingTest, UnfinishedRecordingKeepsItsPartNameAndIsRefused) {
  fs::path part;
  {
    RecordingWriter writer({dir_, 10}, Header("x/../y"));  // the id made file-safe
    writer.Write(Pose(0, 1, 0));
    part = writer.part_path();
  }
  EXPECT_EQ(part.filename().string(), "20270115T080000.000Z-x_.._y.jsonl.part");
  EXPECT_EQ(ReadError(part), part.string() + ":2: the file ends without its 'end' line: truncated, or still being written");
}

TEST_F(RecordingTest, ReaderRefusesBadFilesNamingTheFileAndLine) {
  const fs::path good = WriteExample();
  std::string text;
  {
    std::ifstream in(good, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  Write("cut.jsonl", text.substr(0, text.find('\n', text.find('\n') + 1) + 10));
  EXPECT_EQ(ReadError(dir_ / "cut.jsonl"), (dir_ / "cut.jsonl").string() + ":3: the last line has no newline: truncated");
  Write("foreign.jsonl", "{\"name\": \"L-part\"}\n");
  EXPECT_EQ(ReadError(dir_ / "foreign.jsonl"),
            (dir_ / "foreign.jsonl").string() + ":1: not a microdex recording (its first line is no 'recording' header)");
  Write("binary.jsonl", std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_NE(ReadError(dir_ / "binary.jsonl").find("binary.jsonl:1: the line is not valid JSON"), std::string::npos);
  std::string v2 = text;
  v2.replace(v2.find("\"version\":1"), 11, "\"version\":2");
  Write("v2.jsonl", v2);
  EXPECT_NE(ReadError(dir_ / "v2.jsonl").find("v2.jsonl:1: version 2 is not the version this reader knows (1)"),
            std::string::npos);
  Write("after.jsonl", text + text.substr(text.rfind('\n', text.size() - 2) + 1));
  EXPECT_NE(ReadError(dir_ / "after.jsonl").find("after.jsonl:15: a line after the end line"), std::string::npos)
      << ReadError(dir_ / "after.jsonl");
  std::string missing = text;
  const std::size_t pose = missing.find("\"type\":\"pose\"");
  missing.replace(missing.find("\"ok\":", pose), 10, "\"ko\":true,");
  Write("missing.jsonl", missing);
  EXPECT_NE(ReadError(dir_ / "missing.jsonl").find("missing.jsonl:2: missing field 'ok'"), std::string::npos)
      << ReadError(dir_ / "missing.jsonl");
  EXPECT_NE(ReadError(dir_ / "none.jsonl").find("cannot read recording '" + (dir_ / "none.jsonl").string() + "': it does not exist"), std::string::npos);
}

}  // namespace
}  // namespace microdex::device
