#include "planner/maps/crc64.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace microdex {
namespace {

// Bit-at-a-time CRC-64/XZ straight from its definition (reflected ECMA-182).
std::uint64_t SlowCrc64(const std::string& bytes) {
  std::uint64_t crc = ~std::uint64_t{0};
  for (unsigned char byte : bytes) {
    crc ^= byte;
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ ((crc & 1) ? 0xC96C5795D7870F42ull : 0);
  }
  return ~crc;
}

// The published check value of CRC-64/XZ.
TEST(Crc64Test, MatchesTheStandardCheckValue) {
  EXPECT_EQ(internal::Crc64("123456789"), 0x995DC9BBDF1939FAull);
}

TEST(Crc64Test, EmptyInputGivesZero) { EXPECT_EQ(internal::Crc64(""), 0u); }

TEST(Crc64Test, MatchesTheBitwiseDefinitionOnEveryLength) {
  std::mt19937_64 rng(3);
  std::string bytes;
  for (int length = 0; length < 70; ++length) {
    EXPECT_EQ(internal::Crc64(bytes), SlowCrc64(bytes)) << "length " << length;
    bytes.push_back(static_cast<char>(rng()));
  }
}

TEST(Crc64Test, ContinuingFromAPrefixEqualsOneCall) {
  const std::string text = "the maps of a micro-object, in two parts";
  const std::string first = text.substr(0, 13), second = text.substr(13);
  EXPECT_EQ(internal::Crc64(second, internal::Crc64(first)), internal::Crc64(text));
}

}  // namespace
}  // namespace microdex
