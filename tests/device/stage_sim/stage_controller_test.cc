#include "device/stage_sim/stage_controller.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "device/core/stage_protocol.h"

namespace microdex::device {
namespace {

// Two fingers: x in [-100, 100], y in [-50, 50]; 50 um/s; at (0, 0) and (10, 10).
StageController Controller() {
  SimulatedStageConfig config;
  config.limits = {{{{-100, -50}, {100, 50}}, {{-100, -50}, {100, 50}}}, 50.0};
  config.initial_um = {{0, 0}, {10, 10}};
  return StageController(SimulatedStage(config), "test-controller 1.0");
}

TEST(StageController, DescribesItsAxesTravelSpeedAndPositions) {
  StageController c = Controller();
  EXPECT_EQ(c.Handle("*IDN?", 0), "OK test-controller 1.0");
  EXPECT_EQ(stage_protocol::ParseOk("AXES?", c.Handle("AXES?", 0), 1), (std::vector<double>{4}));
  EXPECT_EQ(stage_protocol::ParseOk("LIM? 1", c.Handle("LIM? 1", 0), 2), (std::vector<double>{-100, 100}));
  EXPECT_EQ(stage_protocol::ParseOk("LIM? 4", c.Handle("LIM? 4", 0), 2), (std::vector<double>{-50, 50}));
  EXPECT_EQ(stage_protocol::ParseOk("VEL?", c.Handle("VEL?", 0), 1), (std::vector<double>{50}));
  EXPECT_EQ(stage_protocol::ParseOk("POS?", c.Handle("POS?", 0), 4), (std::vector<double>{0, 0, 10, 10}));
}

TEST(StageController, MovesAtItsSpeedAsTimePassesAndStopsWhereItIs) {
  StageController c = Controller();
  EXPECT_EQ(c.Handle("MOV 1 30 4 -10", 0), "OK");
  // 0.2 s at 50 um/s: 10 um per axis.
  EXPECT_EQ(stage_protocol::ParseOk("POS?", c.Handle("POS?", 0.2), 4), (std::vector<double>{10, 0, 10, 0}));
  EXPECT_EQ(c.Handle("STOP", 0.1), "OK");  // 15 um, then halted
  EXPECT_EQ(stage_protocol::ParseOk("POS?", c.Handle("POS?", 1.0), 4), (std::vector<double>{15, 0, 10, -5}));
  EXPECT_EQ(c.Handle("MOV 1 30", 0), "OK");  // the other axes keep their targets (where they halted)
  EXPECT_EQ(stage_protocol::ParseOk("POS?", c.Handle("POS?", 1.0), 4), (std::vector<double>{30, 0, 10, -5}));
}

TEST(StageController, RefusesBadRequestsWithTheirCodeAndNothingMoves) {
  StageController c = Controller();
  EXPECT_EQ(c.Handle("MOV 2 60", 0), "ERR 3 axis 2: 60.000 um is outside its travel [-50.000, 50.000] um");
  EXPECT_EQ(c.Handle("MOV 1 20 2 60", 0).rfind("ERR 3 ", 0), 0u);  // all or nothing
  EXPECT_EQ(c.Handle("MOV 5 0", 0), "ERR 2 no axis '5' (1..4)");
  EXPECT_EQ(c.Handle("MOV 1 abc", 0), "ERR 2 position 'abc' is not a number");
  EXPECT_EQ(c.Handle("MOV 1", 0), "ERR 2 MOV takes pairs of an axis and a position");
  EXPECT_EQ(c.Handle("LIM? 0", 0), "ERR 2 LIM? takes one axis, 1..4");
  EXPECT_EQ(c.Handle("POS? 1", 0), "ERR 2 POS? takes no argument");
  EXPECT_EQ(c.Handle("HOME", 0), "ERR 1 unknown command 'HOME'");
  EXPECT_EQ(c.Handle("", 0), "ERR 1 empty request");
  EXPECT_EQ(stage_protocol::ParseOk("POS?", c.Handle("POS?", 10), 4), (std::vector<double>{0, 0, 10, 10}));
}

TEST(StageProtocol, ParseOkNamesTheRequestAndTheReplyItRefuses) {
  try {
    stage_protocol::ParseOk("MOV 1 500", "ERR 3 axis 1: outside", 0);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "the controller answered 'MOV 1 500' with 'ERR 3 axis 1: outside': refused");
  }
  EXPECT_THROW(stage_protocol::ParseOk("POS?", "OK 1 2", 4), std::runtime_error);
  EXPECT_THROW(stage_protocol::ParseOk("POS?", "OK 1 nan", 2), std::runtime_error);
  EXPECT_THROW(stage_protocol::ParseOk("VEL?", "50", 1), std::runtime_error);
}

}  // namespace
}  // namespace microdex::device
