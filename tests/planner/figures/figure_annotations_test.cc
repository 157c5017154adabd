// The pieces that make figures readable without help: scale bars, wrapped titles,
// the comparison table and the execution figure's input checks.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "planner/figures/execution_figure.h"
#include "planner/figures/plan_comparison.h"
#include "planner/figures/plot_axes.h"
#include "planner/figures/scale_bar.h"

namespace microdex {
namespace {

// A quarter of the view, rounded down to 1, 2 or 5 times a power of ten.
TEST(ScaleBarTest, LengthIsTheLargestRoundValueInAQuarterOfTheView) {
  EXPECT_DOUBLE_EQ(ScaleBarLengthUm(100), 20);   // 25
  EXPECT_DOUBLE_EQ(ScaleBarLengthUm(40), 10);    // 10
  EXPECT_DOUBLE_EQ(ScaleBarLengthUm(7), 1);      // 1.75
  EXPECT_DOUBLE_EQ(ScaleBarLengthUm(300), 50);   // 75
  EXPECT_DOUBLE_EQ(ScaleBarLengthUm(0.9), 0.2);  // 0.225
}

// The font advances 6 px per character at scale 1: 10 characters in 60 px.
TEST(WrapTextTest, BreaksAtSpacesWithinTheWidth) {
  EXPECT_EQ(WrapText("aaaa bbbb cccc", 60, 1), (std::vector<std::string>{"aaaa bbbb", "cccc"}));
  EXPECT_EQ(WrapText("short", 600, 2), (std::vector<std::string>{"short"}));
  EXPECT_EQ(WrapText("averyveryverylongword x", 30, 1),
            (std::vector<std::string>{"averyveryverylongword", "x"}));
  EXPECT_TRUE(WrapText("", 100, 1).empty());
}

TEST(ComparisonTableTest, PadsColumnsToTheirWidestCell) {
  const std::vector<std::array<std::string, 3>> rows = {
      {"", "sticky", "non-sticky"}, {"cost (um)", "8.000", "157.531"}, {"adds", "0", "3"}};
  EXPECT_EQ(ComparisonTableText(rows),
            "           sticky  non-sticky\n"
            "cost (um)  8.000   157.531\n"
            "adds       0       3\n");
}

TEST(ExecutionFigureTest, RefusesATraceWithoutPoses) {
  ExecutionTrace trace;
  trace.planned = {{0, 0, {}}, {1, 10, {}}};
  try {
    ExecutionFigure(trace, "no tracking");
    FAIL() << "accepted a trace without tracked poses";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "an execution figure needs planned and tracked poses, got 2 and 0");
  }
}

}  // namespace
}  // namespace microdex
