#include "planner/io/flag_value.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace microdex {
namespace {

TEST(FlagValue, ParsesWholeFiniteNumbers) {
  EXPECT_DOUBLE_EQ(ParseNumberFlag("rate-hz", "200"), 200.0);
  EXPECT_DOUBLE_EQ(ParseNumberFlag("rate-hz", "-2.5e-3"), -2.5e-3);
  EXPECT_EQ(ParseIntegerFlag("domain", "42"), 42);
  EXPECT_EQ(ParseIntegerFlag("domain", "-7"), -7);
}

TEST(FlagValue, RefusesNamingTheFlagAndTheText) {
  for (const char* text : {"", "12x", "x", "nan", "inf", "1 "}) {
    try {
      ParseNumberFlag("rate-hz", text);
      ADD_FAILURE() << "accepted '" << text << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), std::string("--rate-hz expects a number, got '") + text + "'");
    }
  }
  for (const char* text : {"1.5", "1e16"}) {
    try {
      ParseIntegerFlag("domain", text);
      ADD_FAILURE() << "accepted '" << text << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), std::string("--domain expects an integer, got '") + text + "'");
    }
  }
}

}  // namespace
}  // namespace microdex
