#include "planner/search/start_spec.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace microdex {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    ParseStartSpec(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(StartSpecTest, ParsesExplicitFingerSamplePairsInOrder) {
  const StartSpec spec = ParseStartSpec("0:123,2:301");
  EXPECT_EQ(spec.mode, StartMode::kExplicit);
  ASSERT_EQ(spec.contacts.size(), 2u);
  EXPECT_EQ(spec.contacts[0], (StartContact{0, 123}));
  EXPECT_EQ(spec.contacts[1], (StartContact{2, 301}));
}

TEST(StartSpecTest, ParsesBestAndRandomWithSeed) {
  EXPECT_EQ(ParseStartSpec("best").mode, StartMode::kBest);
  const StartSpec random = ParseStartSpec("random");
  EXPECT_EQ(random.mode, StartMode::kRandom);
  EXPECT_EQ(random.seed, 0u);
  EXPECT_EQ(ParseStartSpec("random:42").seed, 42u);
}

TEST(StartSpecTest, RejectsMalformedEntriesNamingThem) {
  EXPECT_EQ(ErrorOf("0:12,1"),
            "start entry must be finger:sample (e.g. 0:123), got \"1\" in \"0:12,1\"");
  EXPECT_EQ(ErrorOf("0:-3"),
            "start entry must be finger:sample (e.g. 0:123), got \"0:-3\" in \"0:-3\"");
  EXPECT_EQ(ErrorOf("a:3"),
            "start entry must be finger:sample (e.g. 0:123), got \"a:3\" in \"a:3\"");
  EXPECT_EQ(ErrorOf(""), "start entry must be finger:sample (e.g. 0:123), got \"\" in \"\"");
  EXPECT_EQ(ErrorOf("0:1,"),
            "start entry must be finger:sample (e.g. 0:123), got \"\" in \"0:1,\"");
}

TEST(StartSpecTest, RejectsAFingerGivenTwice) {
  EXPECT_EQ(ErrorOf("1:5,1:40"), "start names finger 1 twice in \"1:5,1:40\"");
}

TEST(StartSpecTest, RejectsABadSeed) {
  EXPECT_EQ(ErrorOf("random:x"), "start seed must be a non-negative integer, got \"x\"");
  EXPECT_EQ(ErrorOf("random:"), "start seed must be a non-negative integer, got \"\"");
}

}  // namespace
}  // namespace microdex
