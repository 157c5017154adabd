#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "planner/io/builtin_objects.h"
#include "planner/maps/full_maps.h"
#include "tests/support/random_contacts.h"

namespace microdex {
namespace {

FullMaps Maps(const ModelParams& params, int max_k = 3) {
  const auto model = test::ModelWithSamples(BuiltinObject("polygon"), params, 60);
  FullMaps maps;
  EXPECT_EQ(ComputeFullMaps(*model, max_k, 2, StopCondition(), nullptr, maps),
            MapStatus::kComplete);
  return maps;
}

ModelParams Sticky() {
  ModelParams params;
  params.pull_off_uN = 0.6;
  return params;
}

void ExpectRejected(const std::string& bytes, const std::string& message) {
  try {
    DeserializeMaps(bytes);
    FAIL() << "expected runtime_error: " << message;
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(e.what(), message);
  }
}

TEST(MapSerializationTest, RoundTripGivesEqualMaps) {
  ModelParams substrate = Sticky();
  substrate.w_sub = {0.3, 0, 0};  // I stored separately
  for (const FullMaps& maps : {Maps(Sticky()), Maps(substrate), Maps(ModelParams{}, 2)}) {
    const FullMaps back = DeserializeMaps(SerializeMaps(maps));
    EXPECT_EQ(back, maps);
    EXPECT_GT(back.M[2].Count(), 0u);
  }
}

TEST(MapSerializationTest, StartsWithTheMagicAndVersion) {
  const std::string bytes = SerializeMaps(Maps(Sticky()));
  EXPECT_EQ(bytes.substr(0, 7), "MDXMAPS");
  EXPECT_EQ(bytes.substr(7, 4), std::string("\x01\x00\x00\x00", 4));
}

TEST(MapSerializationTest, RejectsAnyFlippedByteOfTheBody) {
  const std::string bytes = SerializeMaps(Maps(Sticky()));
  for (std::size_t at : {std::size_t{40}, bytes.size() / 2, bytes.size() - 9, bytes.size() - 1}) {
    std::string corrupt = bytes;
    corrupt[at] ^= 0x10;
    ExpectRejected(corrupt, "maps encoding: checksum mismatch (the data is corrupt)");
  }
}

TEST(MapSerializationTest, RejectsAFlippedHeaderByte) {
  std::string corrupt = SerializeMaps(Maps(Sticky()));
  corrupt[11] ^= 0x01;  // samples 60 -> 61
  EXPECT_THROW(DeserializeMaps(corrupt), std::runtime_error);
}

TEST(MapSerializationTest, RejectsTruncation) {
  const std::string bytes = SerializeMaps(Maps(Sticky()));
  const std::string expected_size = std::to_string(bytes.size());
  ExpectRejected(bytes.substr(0, bytes.size() - 1),
                 "maps encoding: truncated, " + std::to_string(bytes.size() - 1) +
                     " bytes where the header needs " + expected_size);
  ExpectRejected(bytes.substr(0, 20),
                 "maps encoding: truncated, 20 bytes is shorter than the header");
  ExpectRejected("", "maps encoding: truncated, 0 bytes is shorter than the header");
}

TEST(MapSerializationTest, RejectsTrailingBytes) {
  const std::string bytes = SerializeMaps(Maps(Sticky()));
  ExpectRejected(bytes + "x", "maps encoding: trailing bytes, " + std::to_string(bytes.size() + 1) +
                                  " bytes where the header needs " + std::to_string(bytes.size()));
}

TEST(MapSerializationTest, RejectsAWrongMagic) {
  std::string bytes = SerializeMaps(Maps(Sticky()));
  bytes[0] = 'X';
  ExpectRejected(bytes, "maps encoding: wrong magic (not a microdex maps encoding)");
  ExpectRejected("PNG", "maps encoding: wrong magic (not a microdex maps encoding)");
}

TEST(MapSerializationTest, RejectsAnotherFormatVersion) {
  std::string bytes = SerializeMaps(Maps(Sticky()));
  bytes[7] = 2;
  ExpectRejected(bytes,
                 "maps encoding: format version 2 is not supported (this build reads version 1)");
}

}  // namespace
}  // namespace microdex
