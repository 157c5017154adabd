#include "planner/experiment/split_mix64.h"

#include <cstdint>
#include <stdexcept>

#include <gtest/gtest.h>

namespace microdex {
namespace {

// Verifies the published outputs of Vigna's reference splitmix64.c for the seed 1234567
// (also the test vector of Java's SplittableRandom); checked against a transcription of
// the reference algorithm in Python.
TEST(SplitMix64Test, MatchesTheReferenceOutputsForSeed1234567) {
  SplitMix64 rng(1234567);
  EXPECT_EQ(rng.Next(), 6457827717110365317ull);
  EXPECT_EQ(rng.Next(), 3203168211198807973ull);
  EXPECT_EQ(rng.Next(), 9817491932198370423ull);
  EXPECT_EQ(rng.Next(), 4593380528125082431ull);
  EXPECT_EQ(rng.Next(), 16408922859458223821ull);
}

// A power of two divides 2^64, so no draw is rejected and Below is the low bits.
TEST(SplitMix64Test, BelowAPowerOfTwoTakesEveryDrawModuloTheBound) {
  SplitMix64 below(42), raw(42);
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(below.Below(1024), raw.Next() % 1024);
}

// n = 2^63 + 1 leaves 2^64 mod n = 2^63 - 1: draws at or above 2^63 + 1 are rejected
// and an accepted draw x < n is returned as is, so Below returns the first raw draw
// below n.
TEST(SplitMix64Test, BelowRejectsTheDrawsAboveTheLargestMultipleOfTheBound) {
  const std::uint64_t n = (std::uint64_t{1} << 63) + 1;
  SplitMix64 below(7), raw(7);
  int rejected = 0;
  for (int i = 0; i < 200; ++i) {
    std::uint64_t x = raw.Next();
    while (x >= n) {
      x = raw.Next();
      ++rejected;
    }
    EXPECT_EQ(below.Below(n), x);
  }
  EXPECT_GT(rejected, 50);  // about half of the draws are rejected
}

TEST(SplitMix64Test, BelowZeroIsAnError) {
  SplitMix64 rng(1);
  try {
    rng.Below(0);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "SplitMix64::Below needs a positive bound, got 0");
  }
}

TEST(SplitMix64Test, TrialSeedChangesWithEachOfItsParts) {
  const std::uint64_t base = TrialSeed(1, "polygon", 90.0, 3);
  EXPECT_EQ(TrialSeed(1, "polygon", 90.0, 3), base);
  EXPECT_NE(TrialSeed(2, "polygon", 90.0, 3), base);
  EXPECT_NE(TrialSeed(1, "arbitrary", 90.0, 3), base);
  EXPECT_NE(TrialSeed(1, "polygon", 45.0, 3), base);
  EXPECT_NE(TrialSeed(1, "polygon", 90.0, 4), base);
}

// Verifies the folding order of the documented derivation: FNV-1a of the name, then the
// bits of the amplitude, then the trial, each through one SplitMix64 output.
TEST(SplitMix64Test, TrialSeedFoldsNameAmplitudeAndTrialInOrder) {
  // FNV-1a 64 of "a": offset basis xor 0x61, times the FNV prime.
  const std::uint64_t fnv_a = (0xcbf29ce484222325ull ^ 0x61) * 0x100000001b3ull;
  EXPECT_EQ(fnv_a, 0xaf63dc4c8601ec8cull);  // the published FNV-1a 64 value of "a"
  std::uint64_t state = SplitMix64(5 ^ fnv_a).Next();
  state = SplitMix64(state ^ 0x4046800000000000ull).Next();  // the IEEE-754 bits of 45.0
  state = SplitMix64(state ^ 2).Next();
  EXPECT_EQ(TrialSeed(5, "a", 45.0, 2), state);
}

}  // namespace
}  // namespace microdex
