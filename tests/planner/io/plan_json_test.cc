#include "planner/io/plan_json.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace microdex {
namespace {

Plan SamplePlan() {
  Plan plan;
  plan.status = PlanStatus::kFound;
  plan.cost_um = 177.98123456789012;
  plan.goal_index = 18;
  plan.rotation_step_deg = 11.459155902616464;
  plan.rotation_deg_requested = 206;
  plan.rotation_deg_reached = 206.26480624709637;
  plan.samples = 289;
  plan.step_um = 0.99896;
  plan.roll_steps = 18;
  plan.add_steps = 1;
  plan.remove_steps = 1;
  plan.gaiting_steps = 2;
  plan.min_margin = 0.0011337;
  plan.max_contact_drift_um = 1.0 / 3;
  plan.expansions = 2013;
  plan.seconds = 0.0123;
  PlanStep start;
  start.contacts = {{1, 193, 192.8}, {2, 39, 38.96}};
  start.fingers_object_um = {std::nullopt, Vec2{1.5, -2.25}, Vec2{3, 4}};
  start.fingers_world_um = {std::nullopt, Vec2{11.5, -2.25}, Vec2{13, 4}};
  PlanStep add = start;
  add.action = StepAction::kAdd;
  add.finger = 0;
  add.rotation_index = 3;
  add.rotation_deg = 34.4;
  add.contacts.insert(add.contacts.begin(), {0, 7, 6.99});
  add.fingers_object_um[0] = Vec2{-1, 0.1};
  add.fingers_world_um[0] = Vec2{9, 0.1};
  add.path_world_um = {{100, 0}, {50, 50}, {9, 0.1}};
  add.cost_um = 150;
  plan.steps = {start, add};
  return plan;
}

void ExpectSame(const Plan& a, const Plan& b) {
  EXPECT_EQ(PlanToJson(a), PlanToJson(b));
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.cost_um, b.cost_um);
  EXPECT_EQ(a.max_contact_drift_um, b.max_contact_drift_um);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].action, b.steps[i].action);
    EXPECT_EQ(a.steps[i].finger, b.steps[i].finger);
    EXPECT_EQ(a.steps[i].fingers_object_um, b.steps[i].fingers_object_um);
    EXPECT_EQ(a.steps[i].path_world_um, b.steps[i].path_world_um);
  }
}

TEST(PlanJsonTest, WritesTheArchitectureKeys) {
  const nlohmann::json json = PlanToJson(SamplePlan());
  for (const char* key : {"status", "cost_um", "goal_index", "rotation_step_deg",
                          "rotation_deg_requested", "rotation_deg_reached", "samples", "step_um",
                          "roll_steps", "add_steps", "readd_steps", "remove_steps", "gaiting_steps",
                          "min_margin", "max_contact_drift_um", "expansions", "seconds", "steps"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_EQ(json["status"], "found");
  EXPECT_FALSE(json.contains("stop_reason"));
  const nlohmann::json& step = json["steps"][1];
  EXPECT_EQ(step["action"], "add");
  EXPECT_EQ(step["finger"], 0);
  EXPECT_TRUE(json["steps"][0]["finger"].is_null());
  EXPECT_TRUE(json["steps"][0]["fingers_object_um"][0].is_null());
  EXPECT_EQ(step["contacts"][0], (nlohmann::json{{"finger", 0}, {"sample", 7}, {"s_um", 6.99}}));
  EXPECT_EQ(step["path_world_um"][1], (nlohmann::json{50, 50}));
}

TEST(PlanJsonTest, RoundTripsThroughText) {
  const Plan plan = SamplePlan();
  ExpectSame(ParsePlanJson(PlanToJson(plan).dump()), plan);
}

TEST(PlanJsonTest, RoundTripsAnUnsuccessfulPlanWithReasons) {
  Plan plan;
  plan.status = PlanStatus::kInvalidStart;
  plan.reason = "the grasp {1, 2} is not in I_2";
  Plan timeout;
  timeout.status = PlanStatus::kTimeout;
  timeout.stop_reason = "time";
  for (const Plan& p : {plan, timeout}) {
    const Plan back = ParsePlanJson(PlanToJson(p).dump(2));
    ExpectSame(back, p);
    EXPECT_EQ(back.reason, p.reason);
    EXPECT_EQ(back.stop_reason, p.stop_reason);
  }
}

TEST(PlanJsonTest, RejectsBadDocumentsNamingTheKey) {
  nlohmann::json json = PlanToJson(SamplePlan());
  json["status"] = "lost";
  EXPECT_THROW(
      {
        try {
          PlanFromJson(json);
        } catch (const std::invalid_argument& e) {
          EXPECT_STREQ(e.what(), "status has an unknown value \"lost\"");
          throw;
        }
      },
      std::invalid_argument);
  json = PlanToJson(SamplePlan());
  json["steps"][1].erase("cost_um");
  try {
    PlanFromJson(json);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "steps[1] lacks \"cost_um\"");
  }
  json = PlanToJson(SamplePlan());
  json["goal_index"] = 1.5;
  try {
    PlanFromJson(json);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "goal_index must be an integer, got 1.5");
  }
  EXPECT_THROW(ParsePlanJson("{"), std::invalid_argument);
}

}  // namespace
}  // namespace microdex
