#include "proto/convert.h"

#include <gtest/gtest.h>

#include "planner/io/config_file.h"
#include "planner/io/plan_json.h"

namespace microdex {
namespace {

TEST(ConvertTest, EveryParameterSurvivesTheWire) {
  ModelParams params;
  params.fingers = 4;
  params.radius_um = 4.5;
  params.mu = 0.26;
  params.pull_off_uN = 1.5;
  params.adhesion = AdhesionMode::kWorstCase;
  params.step_um = 0.75;
  params.gap_um = 0.1;
  params.corner_deg = 25;
  params.corner_clearance_um = 0.5;
  params.min_margin = 0.001;
  params.w_ext = {0.1, -0.2, 0.3};
  params.w_sub = {0, 0.05, 0};
  params.cost_add_um = 140;
  params.cost_readd_um = 7;
  params.cost_remove_um = 9;
  params.hand.preset = "custom";
  for (int f = 0; f < 4; ++f) {
    params.hand.bases.push_back({{100.0 * f, 0}, {100.0 * f - 50, -50}, {100.0 * f + 50, 50}});
  }
  params.object_position_um = {3, -4};
  const ModelParams back = ApplyConfigJson(ParamsToConfigJson(ParamsToProto(params)).dump(), ModelParams{});
  EXPECT_EQ(ParamsToJson(back), ParamsToJson(params));
}

TEST(ConvertTest, AbsentFieldsKeepTheDefaults) {
  v1::Params message;
  message.set_mu(0.5);
  EXPECT_EQ(ParamsToConfigJson(message).dump(), R"({"mu":0.5})");
  ModelParams base;
  base.radius_um = 7;
  const ModelParams applied = ApplyConfigJson(ParamsToConfigJson(message).dump(), base);
  EXPECT_EQ(applied.mu, 0.5);
  EXPECT_EQ(applied.radius_um, 7);
}

TEST(ConvertTest, PlanRoundTripsBitForBit) {
  Plan plan;
  plan.status = PlanStatus::kFound;
  plan.cost_um = 0.1 + 0.2;  // not a short decimal
  plan.goal_index = -7;
  plan.rotation_step_deg = 11.459155902616464;
  plan.samples = 260;
  plan.expansions = 1234567890123;
  plan.reason = "none";
  PlanStep step;
  step.action = StepAction::kRemove;
  step.finger = 2;
  step.contacts = {{0, 5, 1.25}, {1, 99, 100.5}};
  step.fingers_object_um = {Vec2{1, 2}, std::nullopt, Vec2{-3, 1e-300}};
  step.fingers_world_um = {std::nullopt, std::nullopt, Vec2{0, 0}};
  step.path_world_um = {{1, 1}, {2, 3}};
  step.cost_um = 10;
  plan.steps = {step, step};
  plan.steps[0].action = StepAction::kStart;
  plan.steps[0].finger = -1;
  EXPECT_EQ(PlanToJson(PlanFromProto(PlanToProto(plan))).dump(), PlanToJson(plan).dump());
}

TEST(ConvertTest, RejectsUnspecifiedEnums) {
  v1::ObjectShape shape;
  try {
    ShapeFromProto(shape);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "object kind must be polygon or curve, got 0");
  }
  EXPECT_THROW(PlanFromProto(v1::Plan()), std::invalid_argument);
}

// Verifies the finding "adhesion 77 is accepted": an enum value that the proto does
// not define is refused with the value.
TEST(ConvertTest, RejectsAnUnknownAdhesion) {
  v1::Params message;
  message.set_adhesion(static_cast<v1::Adhesion>(77));
  try {
    ParamsToConfigJson(message);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "adhesion must be ADHESION_NOMINAL (1) or ADHESION_WORST_CASE (2), got 77");
  }
}

TEST(ConvertTest, ShapeRoundTrips) {
  const ObjectShape shape{"tri", ContourKind::kCurve, {{0, 0}, {1.5, 0}, {0, 2.25}}};
  const ObjectShape back = ShapeFromProto(ShapeToProto(shape));
  EXPECT_EQ(back.name, shape.name);
  EXPECT_EQ(back.kind, shape.kind);
  EXPECT_EQ(back.points_um, shape.points_um);
}

}  // namespace
}  // namespace microdex
