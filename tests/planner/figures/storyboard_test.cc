#include "planner/figures/storyboard.h"

#include <gtest/gtest.h>

#include <iterator>
#include <map>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/io/builtin_objects.h"
#include "planner/figures/png_image.h"
#include "planner/figures/svg_document.h"

namespace microdex {
namespace {

constexpr double kRadius = 5.0;

SampledContour Polygon() {
  ModelParams params;
  params.radius_um = kRadius;
  params.step_um = 1.0;
  return SampledContour(Contour::Make(BuiltinObject("polygon")), params);
}

PlanStep Step(StepAction action, int finger, int t, std::vector<PlanContact> contacts) {
  PlanStep step;
  step.action = action;
  step.finger = finger;
  step.rotation_index = t;
  step.contacts = std::move(contacts);
  return step;
}

// Start with fingers 0 and 1, roll 6 times, add finger 2, roll 2 times, remove
// finger 0: 11 steps.
Plan SmallPlan(const SampledContour& sampled) {
  Plan plan;
  int a = 60, b = 200, t = 0;
  const auto contact = [&](int f, int j) { return PlanContact{f, j, sampled.sample(j).s_um}; };
  plan.steps.push_back(Step(StepAction::kStart, -1, t, {contact(0, a), contact(1, b)}));
  for (int i = 0; i < 6; ++i) {
    --a, --b, ++t;
    plan.steps.push_back(Step(StepAction::kRoll, -1, t, {contact(0, a), contact(1, b)}));
  }
  int c = 130;
  plan.steps.push_back(Step(StepAction::kAdd, 2, t, {contact(0, a), contact(1, b), contact(2, c)}));
  for (int i = 0; i < 2; ++i) {
    --a, --b, --c, ++t;
    plan.steps.push_back(
        Step(StepAction::kRoll, -1, t, {contact(0, a), contact(1, b), contact(2, c)}));
  }
  plan.steps.push_back(Step(StepAction::kRemove, 0, t, {contact(1, b), contact(2, c)}));
  return plan;
}

std::string Svg(const Figure& figure) {
  SvgDocument document(figure.width, figure.height);
  SvgCanvas canvas(document);
  figure.draw(canvas);
  return document.ToString();
}

// A minimal XML well-formedness check: every element closes in order.
bool WellFormed(const std::string& xml) {
  std::vector<std::string> open;
  const std::regex tag(R"(<(/?)([A-Za-z][A-Za-z0-9]*)[^>]*?(/?)>)");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), tag); it != std::sregex_iterator();
       ++it) {
    const std::smatch& m = *it;
    if (m[3] == "/") continue;
    if (m[1] == "/") {
      if (open.empty() || open.back() != m[2]) return false;
      open.pop_back();
    } else {
      open.push_back(m[2]);
    }
  }
  return open.empty();
}

int Count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1))
    ++n;
  return n;
}

int CountMatches(const std::string& text, const std::string& pattern) {
  const std::regex re(pattern);
  return static_cast<int>(
      std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator()));
}

TEST(StoryboardKeyStepsTest, TakesStartGaitingEveryNthRollAndTheEnd) {
  const SampledContour sampled = Polygon();
  const Plan plan = SmallPlan(sampled);
  EXPECT_EQ(StoryboardKeySteps(plan, 4), (std::vector<int>{0, 4, 7, 10}));
  EXPECT_EQ(StoryboardKeySteps(plan, 2), (std::vector<int>{0, 2, 4, 6, 7, 9, 10}));
  Plan rolls_only = plan;
  rolls_only.steps.resize(6);
  EXPECT_EQ(StoryboardKeySteps(rolls_only, 4), (std::vector<int>{0, 4, 5}));
}

TEST(StoryboardKeyStepsTest, RejectsANonPositiveStride) {
  try {
    StoryboardKeySteps(Plan{}, 0);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "roll_stride must be positive, got 0");
  }
}

TEST(StepCaptionTest, NamesTheActionAndTheFinger) {
  const SampledContour sampled = Polygon();
  const Plan plan = SmallPlan(sampled);
  EXPECT_EQ(StepCaption(plan, 0), "step 0: start");
  EXPECT_EQ(StepCaption(plan, 3), "step 3: roll");
  EXPECT_EQ(StepCaption(plan, 7), "step 7: add finger 2");
  EXPECT_EQ(StepCaption(plan, 10), "step 10: remove finger 0");
}

// Verifies the SVG structure: well formed, one caption per key step, and in every
// panel one disc of each finger's colour (filled when engaged, a ring when free).
TEST(StoryboardFigureTest, DrawsOnePanelPerKeyStepWithEveryFinger) {
  const SampledContour sampled = Polygon();
  const HandModel hand(HandSpec{.preset = "triangular"}, 3, sampled.contour(), kRadius, {});
  const Plan plan = SmallPlan(sampled);
  StoryboardOptions options;
  options.mu = 0.3;
  const std::string svg = Svg(StoryboardFigure(plan, sampled, hand, options));
  ASSERT_TRUE(WellFormed(svg));
  const std::vector<int> keys = StoryboardKeySteps(plan, options.roll_stride);
  ASSERT_EQ(keys.size(), 4u);
  EXPECT_EQ(Count(svg, ">a) step 0: start<"), 1);
  EXPECT_EQ(Count(svg, ">b) step 4: roll<"), 1);
  EXPECT_EQ(Count(svg, ">c) step 7: add finger 2<"), 1);
  EXPECT_EQ(Count(svg, ">d) step 10: remove finger 0<"), 1);
  EXPECT_EQ(Count(svg, "rotation "), 4);
  for (int f = 0; f < 3; ++f) {
    EXPECT_EQ(CountMatches(svg, "<circle [^>]*fill=\"" + SvgColour(FingerColour(f)) + "\""),
              static_cast<int>(keys.size()))
        << "finger " << f;
  }
  // Free fingers (2 in panels a and b, 0 in panel d) are rings: a white disc inside;
  // and the legend's free finger.
  EXPECT_EQ(CountMatches(svg, "<circle [^>]*fill=\"#ffffff\""), 3 + 1);
  // The contact points: 2, 2, 3 and 2 contacts, and the legend's.
  EXPECT_EQ(CountMatches(svg, "<circle [^>]*fill=\"#141414\""), 9 + 1);
  // The legend names every symbol, and the scale bar its length.
  for (const char* label : {">object<", ">engaged finger (in its colour)<",
                            ">free finger (at its home)<", ">contact point<",
                            ">friction-cone edges<", ">gaiting path (add, remove)<",
                            ">finger&apos;s travel region<"}) {
    EXPECT_EQ(Count(svg, label), 1) << label;
  }
  EXPECT_EQ(CountMatches(svg, ">[0-9.]+ um<"), 1);
  // Gaiting paths: finger 2's add (panel c) and finger 0's remove (panel d) only.
  const auto path_lines = [&](int f) {
    return CountMatches(svg, "<line [^>]*stroke=\"" + SvgColour(FingerColour(f)) + "\"");
  };
  EXPECT_GE(path_lines(2), 2);
  EXPECT_GE(path_lines(0), 2);
  EXPECT_EQ(path_lines(1), 0);
}

TEST(StoryboardFigureTest, RendersAPngOfTheSameLayout) {
  const SampledContour sampled = Polygon();
  const HandModel hand(HandSpec{}, 3, sampled.contour(), kRadius, {});
  const Figure figure = StoryboardFigure(SmallPlan(sampled), sampled, hand);
  RgbImage image(figure.width, figure.height);
  PngCanvas canvas(image);
  figure.draw(canvas);
  EXPECT_EQ(figure.width, 12 * 2 + 4 * 360 + 3 * 12);
  std::map<std::uint32_t, int> colours;
  for (const Rgb& p : image.pixels()) ++colours[(p.r << 16) | (p.g << 8) | p.b];
  for (int f = 0; f < 3; ++f) {
    const Rgb c = FingerColour(f);
    EXPECT_GT(colours[(c.r << 16) | (c.g << 8) | c.b], 20) << "finger " << f;
  }
  EXPECT_GT(EncodePng(image).size(), 1000u);
}

}  // namespace
}  // namespace microdex
