#include "planner/search/planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/io/builtin_objects.h"
#include "planner/maps/lazy_maps.h"
#include "planner/search/graph_search.h"
#include "tests/planner/search/search_oracles.h"

namespace microdex {
namespace {

// A built-in object under its scenario parameters (MODEL.md section 9), optionally
// changed by `edit`, with its maps and hand.
struct Scene {
  std::shared_ptr<const GraspModel> model;
  std::unique_ptr<LazyMaps> maps;
  std::unique_ptr<HandModel> hand;

  RotationGrid Grid(double deg) const {
    return MakeRotationGrid(model->sampled().step_um(), model->sampled().radius_um(), deg);
  }
  Plan Run(const PlanRequest& request, const StopCondition& stop = {}) const {
    return PlanRotation(*maps, *hand, request, stop);
  }
  std::string Check(const Plan& plan, double deg) const {
    return test::CheckPlan(plan, *model, *hand, Grid(deg));
  }
};

template <typename Edit>
Scene MakeScene(const std::string& object, Edit edit) {
  ModelParams params = BuiltinScenarioParams(object);
  edit(params);
  auto sampled =
      std::make_shared<const SampledContour>(Contour::Make(BuiltinObject(object)), params);
  Scene scene;
  scene.model = std::make_shared<const GraspModel>(sampled, params);
  scene.maps = std::make_unique<LazyMaps>(scene.model);
  scene.hand = std::make_unique<HandModel>(params.hand, params.fingers, sampled->contour(),
                                           params.radius_um, params.object_position_um);
  return scene;
}

Scene MakeScene(const std::string& object) {
  return MakeScene(object, [](ModelParams&) {});
}

PlanRequest Request(double deg) {
  PlanRequest request;
  request.rotate_deg = deg;
  return request;
}

PlanRequest ExplicitRequest(double deg, std::vector<StartContact> contacts) {
  PlanRequest request = Request(deg);
  request.start.mode = StartMode::kExplicit;
  request.start.contacts = std::move(contacts);
  return request;
}

PlanRequest RandomRequest(double deg, std::uint64_t seed) {
  PlanRequest request = Request(deg);
  request.start.mode = StartMode::kRandom;
  request.start.seed = seed;
  return request;
}

std::vector<StartContact> StartOf(const Plan& plan) {
  std::vector<StartContact> contacts;
  for (const PlanContact& c : plan.steps.front().contacts) contacts.push_back({c.finger, c.sample});
  return contacts;
}

std::string ErrorOf(const Scene& scene, const PlanRequest& request) {
  try {
    scene.Run(request);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

// The paper's Fig. 8: with sticky fingers the polygon turns 206 degrees with two
// fingers and no gaiting step (triangular base, MODEL.md section 9).
TEST(PlannerTest, StickyPolygonTurns206DegreesWithTwoFingersAndNoGaiting) {
  const Scene scene = MakeScene("polygon");
  const Plan plan = scene.Run(Request(206.0));
  ASSERT_EQ(plan.status, PlanStatus::kFound);
  EXPECT_EQ(scene.Check(plan, 206.0), "");
  EXPECT_EQ(plan.gaiting_steps, 0);
  EXPECT_EQ(plan.roll_steps, 18);  // 206 deg in steps of about 0.2 rad
  for (const PlanStep& step : plan.steps) EXPECT_EQ(step.contacts.size(), 2u);
  const double dtheta = scene.model->sampled().step_um() / 5.0;
  EXPECT_NEAR(plan.rotation_deg_reached, 18 * dtheta * 180 / std::numbers::pi, 1e-9);
  EXPECT_NEAR(plan.cost_um, 18 * scene.model->sampled().step_um(), 1e-9);
}

// The paper's Fig. 10: without adhesion the same rotation from two-finger grasps
// needs gaiting steps; every outcome is found-with-gaiting, no_path or timeout.
TEST(PlannerTest, PolygonWithoutAdhesionNeedsGaitingFromRandomStarts) {
  const Scene scene = MakeScene("polygon", [](ModelParams& p) { p.pull_off_uN = 0; });
  int with_gaiting = 0;
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    PlanRequest request = RandomRequest(206.0, seed);
    request.max_expansions = 20000;
    const Plan plan = scene.Run(request);
    SCOPED_TRACE("seed " + std::to_string(seed) + ": " + ToString(plan.status));
    if (plan.status == PlanStatus::kFound) {
      EXPECT_EQ(scene.Check(plan, 206.0), "");
      EXPECT_GT(plan.gaiting_steps, 0);
      ++with_gaiting;
    } else {
      EXPECT_TRUE(plan.status == PlanStatus::kNoPath || plan.status == PlanStatus::kTimeout);
    }
  }
  EXPECT_GT(with_gaiting, 0);
}

// Verifies every step of many plans against GraspModel and the rolling rule: built-in
// objects at their scenario parameters and without adhesion, several rotations, best
// and random starts, with their travel-limited hands and the default hand.
TEST(PlannerTest, EveryStepRechecksAgainstMapsAndRollingRule) {
  int plans = 0, gaiting_plans = 0;
  for (const std::string object : {"polygon", "arbitrary"}) {
    for (double pull_off : {-1.0, 0.0}) {
      for (const std::string hand : {"scenario", "default"}) {
        const Scene scene = MakeScene(object, [&](ModelParams& p) {
          if (pull_off >= 0) p.pull_off_uN = pull_off;
          if (hand == "default") p.hand.preset = "default";
        });
        for (double deg : {90.0, -120.0}) {
          std::vector<PlanRequest> requests{Request(deg)};
          for (std::uint64_t seed = 0; seed < 3; ++seed)
            requests.push_back(RandomRequest(deg, seed));
          for (PlanRequest& request : requests) {
            request.max_expansions = 5000;
            const Plan plan = scene.Run(request);
            if (plan.status != PlanStatus::kFound) continue;
            SCOPED_TRACE(object + " " + hand + " " + std::to_string(deg));
            EXPECT_EQ(scene.Check(plan, deg), "");
            ++plans;
            gaiting_plans += plan.gaiting_steps > 0;
          }
        }
      }
    }
  }
  EXPECT_GE(plans, 30);
  EXPECT_GE(gaiting_plans, 5);
}

TEST(PlannerTest, GaitingStepsCarryTheirFreeSpacePath) {
  const Scene scene = MakeScene("polygon", [](ModelParams& p) { p.pull_off_uN = 0; });
  const Plan plan = scene.Run(RandomRequest(206.0, 1));
  ASSERT_EQ(plan.status, PlanStatus::kFound);
  ASSERT_GT(plan.gaiting_steps, 0);
  for (const PlanStep& step : plan.steps) {
    if (step.action != StepAction::kAdd && step.action != StepAction::kRemove) {
      EXPECT_TRUE(step.path_world_um.empty());
      continue;
    }
    ASSERT_GE(step.path_world_um.size(), 2u);
    const Vec2 home = scene.hand->HomeWorld(step.finger);
    const PlanStep* contact_step = &step;
    if (step.action == StepAction::kRemove) contact_step = &plan.steps[&step - &plan.steps[0] - 1];
    const Vec2 contact = *contact_step->fingers_world_um[step.finger];
    const Vec2 first = step.path_world_um.front(), last = step.path_world_um.back();
    const Vec2 from = step.action == StepAction::kAdd ? home : contact;
    const Vec2 to = step.action == StepAction::kAdd ? contact : home;
    EXPECT_NEAR(Norm(first - from), 0, 1e-6);
    EXPECT_NEAR(Norm(last - to), 0, 1e-6);
  }
}

TEST(PlannerTest, BestStartIsNeverWorseThanAnyExplicitStart) {
  for (double pull_off : {-1.0, 0.0}) {
    const Scene scene = MakeScene("polygon", [&](ModelParams& p) {
      if (pull_off >= 0) p.pull_off_uN = pull_off;
      p.hand.preset = "default";
      p.step_um = 2.0;
    });
    const Plan best = scene.Run(Request(150.0));
    int compared = 0;
    for (std::uint64_t seed = 0; seed < 12; ++seed) {
      const Plan random = scene.Run(RandomRequest(150.0, seed));
      ASSERT_FALSE(random.steps.empty() && random.status == PlanStatus::kFound);
      if (random.status != PlanStatus::kFound) continue;
      // The same grasp given explicitly plans the same.
      const Plan explicit_plan = scene.Run(ExplicitRequest(150.0, StartOf(random)));
      ASSERT_EQ(explicit_plan.status, PlanStatus::kFound);
      EXPECT_NEAR(explicit_plan.cost_um, random.cost_um, 1e-9);
      ASSERT_EQ(best.status, PlanStatus::kFound);
      EXPECT_LE(best.cost_um, random.cost_um + 1e-9 * random.cost_um);
      ++compared;
    }
    EXPECT_GT(compared, 5);
  }
}

TEST(PlannerTest, RandomStartIsAnInitialGraspDrawnBySeed) {
  const Scene scene = MakeScene("arbitrary");
  const Plan a = scene.Run(RandomRequest(30.0, 5));
  const Plan b = scene.Run(RandomRequest(30.0, 5));
  ASSERT_FALSE(a.steps.empty());
  ASSERT_FALSE(b.steps.empty());
  EXPECT_EQ(StartOf(a).size(), 2u);
  EXPECT_EQ(StartOf(a), StartOf(b));
  std::vector<int> set;
  for (const StartContact& c : StartOf(a)) set.push_back(c.sample);
  EXPECT_TRUE(scene.model->InI(set));
  int different = 0;
  for (std::uint64_t seed = 6; seed < 10; ++seed) {
    const Plan other = scene.Run(RandomRequest(30.0, seed));
    different += !other.steps.empty() && StartOf(other) != StartOf(a);
  }
  EXPECT_GT(different, 0);
}

TEST(PlannerTest, TwoNonStickyFingersCannotTurnFarAndSayNoPath) {
  const Scene scene = MakeScene("polygon", [](ModelParams& p) {
    p.pull_off_uN = 0;
    p.fingers = 2;
    p.hand.preset = "default";
  });
  const Plan plan = scene.Run(Request(720.0));
  EXPECT_EQ(plan.status, PlanStatus::kNoPath);
  EXPECT_TRUE(plan.steps.empty());
  EXPECT_EQ(plan.goal_index, scene.Grid(720.0).goal_index);
}

TEST(PlannerTest, StartThatCannotRollWithoutGaitingSaysNoPath) {
  // Two fingers only, one of them just past a vertex: turning counter-clockwise rolls
  // it onto the vertex sample at once, and no gaiting step exists.
  const Scene scene = MakeScene("polygon", [](ModelParams& p) {
    p.fingers = 2;
    p.hand.preset = "default";
  });
  const SampledContour& sampled = scene.model->sampled();
  int vertex = 0;
  while (!sampled.sample(vertex).vertex) ++vertex;
  const int a = vertex + 1;
  for (int b = 0; b < sampled.size(); ++b) {
    const std::vector<int> set{a, b};
    if (b == a || !scene.model->IsAdmissibleSet(set) || !scene.model->InI(set)) continue;
    const Plan plan = scene.Run(ExplicitRequest(90.0, {{0, a}, {1, b}}));
    EXPECT_EQ(plan.status, PlanStatus::kNoPath);
    return;
  }
  FAIL() << "no initial grasp next to the vertex";
}

TEST(PlannerTest, ZeroRotationIsTheStartAlone) {
  const Scene scene = MakeScene("polygon");
  const Plan plan = scene.Run(Request(0.0));
  ASSERT_EQ(plan.status, PlanStatus::kFound);
  ASSERT_EQ(plan.steps.size(), 1u);
  EXPECT_EQ(plan.cost_um, 0);
  EXPECT_EQ(plan.goal_index, 0);
}

TEST(PlannerTest, StartOutsideInitialGraspsIsInvalidStartWithReason) {
  const Scene scene = MakeScene("polygon", [](ModelParams& p) { p.hand.preset = "default"; });
  const SampledContour& sampled = scene.model->sampled();
  int vertex = 0;
  while (!sampled.sample(vertex).vertex) ++vertex;
  Plan plan = scene.Run(ExplicitRequest(90.0, {{0, vertex}, {1, 100}}));
  EXPECT_EQ(plan.status, PlanStatus::kInvalidStart);
  EXPECT_EQ(plan.reason, "finger 0 at sample " + std::to_string(vertex) + " is on a vertex sample");

  plan = scene.Run(ExplicitRequest(90.0, {{0, 20}, {1, 22}}));
  EXPECT_EQ(plan.status, PlanStatus::kInvalidStart);
  EXPECT_EQ(plan.reason, "the discs of fingers 0 and 1 overlap");

  plan = scene.Run(ExplicitRequest(90.0, {{2, 20}}));
  EXPECT_EQ(plan.status, PlanStatus::kInvalidStart);
  EXPECT_EQ(plan.reason, "an initial grasp needs at least 2 fingers (I_1 is empty)");
}

TEST(PlannerTest, StartOutsideTheTravelRegionIsInvalidStart) {
  const Scene scene = MakeScene("polygon");  // triangular base
  const SampledContour& sampled = scene.model->sampled();
  for (int j = 0; j < sampled.size(); ++j) {
    if (!sampled.sample(j).admissible || scene.hand->Reaches(0, sampled.sample(j).centre_um, 0)) {
      continue;
    }
    const Plan plan = scene.Run(ExplicitRequest(90.0, {{0, j}, {1, (j + 100) % sampled.size()}}));
    EXPECT_EQ(plan.status, PlanStatus::kInvalidStart);
    EXPECT_EQ(plan.reason,
              "finger 0 at sample " + std::to_string(j) + " lies outside its travel region");
    return;
  }
  FAIL() << "every sample is in finger 0's region";
}

TEST(PlannerTest, BadInputIsRejectedNamingTheValue) {
  const Scene scene = MakeScene("polygon");
  const int samples = scene.model->samples();
  EXPECT_EQ(ErrorOf(scene, ExplicitRequest(90.0, {{0, 10}, {3, 100}})),
            "unknown finger 3 in start (the hand has fingers 0 to 2)");
  EXPECT_EQ(ErrorOf(scene, ExplicitRequest(90.0, {{0, 10}, {1, samples}})),
            "start sample " + std::to_string(samples) + " of finger 1 is out of range [0, " +
                std::to_string(samples) + ")");
  EXPECT_EQ(ErrorOf(scene, Request(std::nan(""))), "rotate_deg must be a finite number, got nan");
  PlanRequest negative = Request(90.0);
  negative.gaiting_clearance_um = -1;
  EXPECT_EQ(ErrorOf(scene, negative), "gaiting_clearance_um must be non-negative, got -1");
}

TEST(PlannerTest, ExpansionBudgetReportsTimeout) {
  const Scene scene = MakeScene("polygon", [](ModelParams& p) { p.pull_off_uN = 0; });
  PlanRequest request = RandomRequest(206.0, 2);
  request.max_expansions = 10;
  const Plan plan = scene.Run(request);
  EXPECT_EQ(plan.status, PlanStatus::kTimeout);
  EXPECT_EQ(plan.stop_reason, "expansions");
  EXPECT_EQ(plan.expansions, 10u);
}

TEST(PlannerTest, WorldPositionsFollowTheObjectPlacement) {
  const Vec2 place{120.0, -40.0};
  const Scene scene = MakeScene("polygon", [&](ModelParams& p) {
    p.hand.preset = "default";
    p.object_position_um = place;
  });
  const Plan plan = scene.Run(Request(60.0));
  ASSERT_EQ(plan.status, PlanStatus::kFound);
  const PlanStep& last = plan.steps.back();
  const double theta = last.rotation_index * scene.Grid(60.0).dtheta_rad;
  for (const PlanContact& c : last.contacts) {
    const Vec2 expected = Rotate(*last.fingers_object_um[c.finger], theta) + place;
    EXPECT_NEAR(last.fingers_world_um[c.finger]->x, expected.x, 1e-9);
    EXPECT_NEAR(last.fingers_world_um[c.finger]->y, expected.y, 1e-9);
  }
  EXPECT_EQ(scene.Check(plan, 60.0), "");
}

// On a disk of radius R a contact truly advances dtheta / (1/R + 1/r) per roll, so
// after n rolls one way each contact has drifted n d r / (R + r) from the model's.
TEST(PlannerTest, ContactDriftOnADiskMatchesTheRollingFormula) {
  const Scene scene = MakeScene("disk", [](ModelParams& p) {
    p.step_um = 1.0;
    p.pull_off_uN = 1.0;
  });
  const Plan plan = scene.Run(Request(300.0));
  ASSERT_EQ(plan.status, PlanStatus::kFound);
  ASSERT_EQ(plan.gaiting_steps, 0);
  const double d = scene.model->sampled().step_um(), r = 5.0, big_r = 50.0;
  const double expected = plan.roll_steps * d * r / (big_r + r);
  // The 720-gon's coordinates are rounded to 0.001 um, so its turning over a few
  // microns is known to about 1%.
  EXPECT_NEAR(plan.max_contact_drift_um, expected, 0.02 * expected);
}

TEST(PlannerTest, StraightEdgesDoNotDrift) {
  const Scene scene = MakeScene("polygon");
  const Plan plan = scene.Run(Request(206.0));
  ASSERT_EQ(plan.status, PlanStatus::kFound);
  EXPECT_EQ(plan.max_contact_drift_um, 0);
  EXPECT_GT(plan.min_margin, 0);
}

TEST(PlannerTest, MinMarginIsTheSmallestMarginAlongThePlan) {
  const Scene scene = MakeScene("arbitrary");
  const Plan plan = scene.Run(Request(132.0));
  ASSERT_EQ(plan.status, PlanStatus::kFound);
  double smallest = 1e300;
  for (const PlanStep& step : plan.steps) {
    std::vector<int> set;
    for (const PlanContact& c : step.contacts) set.push_back(c.sample);
    smallest = std::min(smallest, scene.model->Margin(set));
  }
  EXPECT_EQ(plan.min_margin, smallest);
}

}  // namespace
}  // namespace microdex
