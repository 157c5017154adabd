#include "planner/figures/animation_html.h"

#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/io/builtin_objects.h"

namespace microdex {
namespace {

constexpr double kRadius = 5.0;

SampledContour Polygon() {
  ModelParams params;
  params.radius_um = kRadius;
  params.step_um = 1.0;
  return SampledContour(Contour::Make(BuiltinObject("polygon")), params);
}

// Start with fingers 0 and 1, roll 3 times, add finger 2: 5 steps.
Plan SmallPlan(const SampledContour& sampled) {
  Plan plan;
  const auto contact = [&](int f, int j) { return PlanContact{f, j, sampled.sample(j).s_um}; };
  for (int t = 0; t <= 3; ++t) {
    PlanStep step;
    step.action = t == 0 ? StepAction::kStart : StepAction::kRoll;
    step.rotation_index = t;
    step.contacts = {contact(0, 60 - t), contact(1, 200 - t)};
    plan.steps.push_back(step);
  }
  PlanStep add = plan.steps.back();
  add.action = StepAction::kAdd;
  add.finger = 2;
  add.contacts.push_back(contact(2, 130));
  plan.steps.push_back(add);
  return plan;
}

int CountMatches(const std::string& text, const std::string& pattern) {
  const std::regex re(pattern);
  return static_cast<int>(
      std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator()));
}

nlohmann::json EmbeddedFrames(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"microdex-frames\">";
  const std::size_t begin = html.find(open);
  EXPECT_NE(begin, std::string::npos);
  const std::size_t end = html.find("</script>", begin);
  return nlohmann::json::parse(html.substr(begin + open.size(), end - begin - open.size()));
}

TEST(AnimationHtmlTest, EmbedsOneDiscPerFingerAndEveryTrajectoryFrame) {
  const SampledContour sampled = Polygon();
  const HandModel hand(HandSpec{.preset = "triangular"}, 3, sampled.contour(), kRadius, {});
  const Plan plan = SmallPlan(sampled);
  AnimationOptions options;
  options.title = "polygon <test>";
  const std::string html = AnimationHtml(plan, sampled, hand, options);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("<title>polygon &lt;test&gt;</title>"), std::string::npos);
  EXPECT_EQ(CountMatches(html, "<circle id=\"finger-[0-9]\""), 3);
  EXPECT_EQ(CountMatches(html, "<text id=\"label-[0-9]\""), 3);
  EXPECT_EQ(CountMatches(html, "<polygon id=\"object\""), 1);
  EXPECT_EQ(CountMatches(html, "<rect class=\"region\""), 3);
  const nlohmann::json data = EmbeddedFrames(html);
  EXPECT_EQ(data["fingers"], 3);
  EXPECT_EQ(data["captions"].size(), plan.steps.size());
  EXPECT_EQ(data["captions"][4], "step 4: add finger 2");
  EXPECT_TRUE(data["paths"][3].empty());
  EXPECT_GE(data["paths"][4].size(), 3u);
  const std::vector<TrajectoryFrame> frames = BuildTrajectory(plan, sampled, hand);
  ASSERT_EQ(data["frames"].size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const nlohmann::json& row = data["frames"][i];
    ASSERT_EQ(row.size(), 3u + 3 * 3);
    EXPECT_DOUBLE_EQ(row[0].get<double>(), frames[i].time_s);
    EXPECT_DOUBLE_EQ(row[3 + 3 * 1].get<double>(), frames[i].fingers_world_um[1].x);
  }
}

// Verifies that the page fetches nothing: no external scripts, styles or images, and
// no address but the SVG namespace name.
TEST(AnimationHtmlTest, IsSelfContained) {
  const SampledContour sampled = Polygon();
  const HandModel hand(HandSpec{}, 3, sampled.contour(), kRadius, {});
  const std::string html = AnimationHtml(SmallPlan(sampled), sampled, hand);
  EXPECT_EQ(html.find(" src="), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("url("), std::string::npos);
  EXPECT_EQ(CountMatches(html, "https?://"),
            CountMatches(html, "xmlns=\"http://www\\.w3\\.org/2000/svg\""));
  EXPECT_EQ(CountMatches(html, "<script"), 2);
  EXPECT_EQ(CountMatches(html, "</script>"), 2);
}

TEST(AnimationHtmlTest, RejectsABadSize) {
  const SampledContour sampled = Polygon();
  const HandModel hand(HandSpec{}, 3, sampled.contour(), kRadius, {});
  AnimationOptions options;
  options.size_px = 10;
  try {
    AnimationHtml(SmallPlan(sampled), sampled, hand, options);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "size_px must be in [100, 4000], got 10");
  }
}

}  // namespace
}  // namespace microdex
