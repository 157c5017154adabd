#include "planner/base/number_text.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

namespace microdex {
namespace {

TEST(NumberTextTest, PrintsTheShortestTextThatReadsBack) {
  EXPECT_EQ(NumberText(45), "45");
  EXPECT_EQ(NumberText(0.1), "0.1");
  EXPECT_EQ(NumberText(-2.5), "-2.5");
  EXPECT_EQ(NumberText(1e-9), "1e-09");
  EXPECT_EQ(NumberText(600), "600");
  EXPECT_EQ(NumberText(std::numeric_limits<double>::infinity()), "inf");
}

// Verifies the rule of std::to_chars that the outputs keep: the exponent form when it
// is shorter (fmt's "{}" would print "100000"), the fixed one on a tie.
TEST(NumberTextTest, PrefersTheShorterOfFixedAndExponentForms) {
  EXPECT_EQ(NumberText(100000), "1e+05");
  EXPECT_EQ(NumberText(0.0001), "1e-04");
  EXPECT_EQ(NumberText(12345), "12345");
  EXPECT_EQ(NumberText(0.001), "0.001");
}

TEST(NumberTextTest, ListsNumbersInBrackets) {
  EXPECT_EQ(NumberListText({1.5, -2, 0.25}), "[1.5, -2, 0.25]");
  EXPECT_EQ(NumberListText({}), "[]");
}

// Verifies that fmt's printf-style specifications print as printf does, exact binary
// ties (0.125 to two places) included, so that the former snprintf call sites keep
// their output.
TEST(NumberTextTest, FmtPrecisionPrintsAsPrintfDoes) {
  for (double value : {0.125, 0.375, 2.5, -0.0, 1e-5, 123456.789, 1.0 / 3.0}) {
    char expected[64];
    std::snprintf(expected, sizeof(expected), "%.2f %.1f %g %.4g %.3e", value, value, value, value, value);
    EXPECT_EQ(fmt::format("{:.2f} {:.1f} {:g} {:.4g} {:.3e}", value, value, value, value, value), expected);
  }
}

}  // namespace
}  // namespace microdex
