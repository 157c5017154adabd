#include "planner/trajectory/finger_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/io/builtin_objects.h"
#include "planner/trajectory/plan_geometry.h"

namespace microdex {
namespace {

constexpr double kRadius = 5.0;
constexpr double kSpeed = 50.0;

SampledContour Disk() {
  ModelParams params;
  params.radius_um = kRadius;
  params.step_um = 1.0;
  return SampledContour(Contour::Make(BuiltinObject("disk")), params);
}

// Builds a plan step by step, keeping the contacts: rolls move every contact one
// sample the way MODEL.md section 6 says.
class PlanBuilder {
 public:
  PlanBuilder(const SampledContour& sampled, std::map<int, int> contacts)
      : sampled_(sampled), contacts_(std::move(contacts)) {
    Push(StepAction::kStart, -1);
  }
  PlanBuilder& Roll(int dt, int times = 1) {
    for (int i = 0; i < times; ++i) {
      t_ += dt;
      for (auto& [finger, sample] : contacts_) sample = sampled_.Wrap(sample - dt);
      Push(StepAction::kRoll, -1);
    }
    return *this;
  }
  PlanBuilder& Add(int finger, int sample) {
    contacts_[finger] = sample;
    Push(StepAction::kAdd, finger);
    return *this;
  }
  PlanBuilder& Remove(int finger) {
    contacts_.erase(finger);
    Push(StepAction::kRemove, finger);
    return *this;
  }
  Plan plan() const { return plan_; }

 private:
  void Push(StepAction action, int finger) {
    PlanStep step;
    step.action = action;
    step.finger = finger;
    step.rotation_index = t_;
    for (const auto& [f, sample] : contacts_) {
      step.contacts.push_back({f, sample, sampled_.sample(sample).s_um});
    }
    plan_.steps.push_back(step);
  }

  const SampledContour& sampled_;
  std::map<int, int> contacts_;
  int t_ = 0;
  Plan plan_;
};

Plan DiskPlan(const SampledContour& sampled) {
  const int half = sampled.size() / 2, quarter = sampled.size() / 4;
  return PlanBuilder(sampled, {{0, 0}, {1, half}})
      .Roll(1, 6)
      .Add(2, quarter - 6)
      .Roll(1, 4)
      .Remove(0)
      .Roll(-1, 3)
      .plan();
}

struct CsvRow {
  double time_s;
  int step, finger;
  Vec2 world;
  double theta_deg;
  bool engaged;
};

std::vector<CsvRow> ParseCsv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time_s,step,finger,x_um,y_um,theta_deg,engaged");
  std::vector<CsvRow> rows;
  while (std::getline(in, line)) {
    CsvRow row;
    int engaged = 0;
    EXPECT_EQ(std::sscanf(line.c_str(), "%lf,%d,%d,%lf,%lf,%lf,%d", &row.time_s, &row.step,
                          &row.finger, &row.world.x, &row.world.y, &row.theta_deg, &engaged),
              7)
        << line;
    row.engaged = engaged == 1;
    rows.push_back(row);
  }
  return rows;
}

double Deg2Rad(double deg) { return deg * std::numbers::pi / 180.0; }

// Verifies MODEL.md section 8: between steps the fingers follow the rolling motion,
// so no centre in the CSV comes closer than r (1 - 1e-3) to the object at the pose of
// its row, and engaged centres stay on the object (within r (1 + 1e-3)). The straight
// chord between two steps would break the first bound on this curved object.
TEST(FingerTrajectoryTest, CentresFollowTheArcsNotTheChords) {
  const SampledContour sampled = Disk();
  const HandModel hand(HandSpec{}, 3, sampled.contour(), kRadius, {20, -10});
  Plan plan = DiskPlan(sampled);
  std::ostringstream csv;
  WriteTrajectoryCsv(BuildTrajectory(plan, sampled, hand, {kSpeed, 0.0}), csv);
  const std::vector<CsvRow> rows = ParseCsv(csv.str());
  ASSERT_GT(rows.size(), 3u * 13 * 20);
  const Contour& contour = sampled.contour();
  int rolling_rows = 0;
  for (const CsvRow& row : rows) {
    const Vec2 q = hand.ToObject(row.world, Deg2Rad(row.theta_deg));
    ASSERT_FALSE(contour.Contains(q));
    const double distance = contour.DistanceTo(q);
    ASSERT_GE(distance, kRadius * (1 - 1e-3)) << "time " << row.time_s << " finger " << row.finger;
    if (row.engaged) {
      ASSERT_LE(distance, kRadius * (1 + 1e-3)) << "time " << row.time_s;
      rolling_rows += plan.steps[row.step].action == StepAction::kRoll;
    }
  }
  EXPECT_GT(rolling_rows, 13 * 2 * 20);
  // The chord between consecutive roll steps, at the mid pose, enters the bound.
  FillPlanGeometry(plan, sampled, hand);
  for (std::size_t k = 1; k < plan.steps.size(); ++k) {
    if (plan.steps[k].action != StepAction::kRoll) continue;
    const double mid_theta = (RotationRad(sampled, plan.steps[k - 1].rotation_index) +
                              RotationRad(sampled, plan.steps[k].rotation_index)) /
                             2;
    for (const PlanContact& c : plan.steps[k].contacts) {
      const Vec2 mid = 0.5 * (*plan.steps[k - 1].fingers_world_um[c.finger] +
                              *plan.steps[k].fingers_world_um[c.finger]);
      EXPECT_LT(contour.DistanceTo(hand.ToObject(mid, mid_theta)), kRadius * (1 - 1e-3));
    }
  }
}

TEST(FingerTrajectoryTest, NoFingerMovesFasterThanTheMaximumSpeed) {
  const SampledContour sampled = Disk();
  const HandModel hand(HandSpec{}, 3, sampled.contour(), kRadius, {});
  const std::vector<TrajectoryFrame> frames =
      BuildTrajectory(DiskPlan(sampled), sampled, hand, {kSpeed, 0.0});
  int at_full_speed = 0;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    const double dt = frames[i].time_s - frames[i - 1].time_s;
    ASSERT_GE(dt, 0);
    double fastest = 0;
    for (int f = 0; f < 3; ++f) {
      const double moved = Norm(frames[i].fingers_world_um[f] - frames[i - 1].fingers_world_um[f]);
      ASSERT_LE(moved, kSpeed * dt * (1 + 1e-9) + 1e-12) << "frame " << i;
      fastest = std::max(fastest, moved);
    }
    at_full_speed += dt > 0 && std::abs(fastest - kSpeed * dt) <= 1e-9 * fastest;
  }
  EXPECT_EQ(at_full_speed, static_cast<int>(frames.size()) - 1 - 2);  // the two detach starts
}

// Verifies that the frame ending each step holds the step's finger centres, that free
// fingers wait at home, and that a gaiting step follows its waypoints.
TEST(FingerTrajectoryTest, StepsEndAtThePlannedCentres) {
  const SampledContour sampled = Disk();
  const HandModel hand(HandSpec{}, 3, sampled.contour(), kRadius, {5, 5});
  Plan plan = DiskPlan(sampled);
  const std::vector<TrajectoryFrame> frames = BuildTrajectory(plan, sampled, hand, {kSpeed, 0.0});
  FillPlanGeometry(plan, sampled, hand);
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    std::size_t last = 0;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      if (frames[i].step == static_cast<int>(k)) last = i;
    }
    for (int f = 0; f < 3; ++f) {
      const std::optional<Vec2>& planned = plan.steps[k].fingers_world_um[f];
      const Vec2 expected = planned ? *planned : hand.HomeWorld(f);
      EXPECT_NEAR(Norm(frames[last].fingers_world_um[f] - expected), 0, 1e-9) << "step " << k;
      EXPECT_EQ(frames[last].engaged[f], planned.has_value()) << "step " << k;
    }
    EXPECT_NEAR(frames[last].theta_rad, RotationRad(sampled, plan.steps[k].rotation_index), 1e-12);
  }
  // The add of finger 2 (step 7) visits its waypoints in order.
  std::vector<Vec2> visited;
  for (const TrajectoryFrame& frame : frames) {
    if (frame.step == 7) visited.push_back(frame.fingers_world_um[2]);
  }
  EXPECT_EQ(visited, plan.steps[7].path_world_um);
}

TEST(FingerTrajectoryTest, RejectsARollThatSkipsASample) {
  const SampledContour sampled = Disk();
  const HandModel hand(HandSpec{}, 3, sampled.contour(), kRadius, {});
  Plan plan = PlanBuilder(sampled, {{0, 10}, {1, 100}}).Roll(1).plan();
  plan.steps[1].contacts[1].sample = 98;
  try {
    BuildTrajectory(plan, sampled, hand);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "plan step 1: finger 1 rolls from sample 100 to 98, not to 99");
  }
}

TEST(FingerTrajectoryTest, RejectsANonPositiveSpeed) {
  const SampledContour sampled = Disk();
  const HandModel hand(HandSpec{}, 3, sampled.contour(), kRadius, {});
  try {
    BuildTrajectory(DiskPlan(sampled), sampled, hand, {0.0, 0.0});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "max_speed_um_per_s must be positive, got 0");
  }
}

}  // namespace
}  // namespace microdex
