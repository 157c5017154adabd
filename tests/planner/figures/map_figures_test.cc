#include "planner/figures/map_figures.h"
#include "planner/maps/d3_share.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planner/io/config_file.h"
#include "planner/maps/combinatorics.h"

namespace microdex {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Maps of `samples` samples with every bit clear (step 2 um).
FullMaps EmptyMaps(int samples) {
  FullMaps maps;
  maps.samples = samples;
  maps.step_um = 2;
  maps.max_k = 3;
  maps.i_equals_m = true;
  for (int k = 1; k <= 3; ++k) {
    maps.M[k] = BitVector(Binomial(samples, k));
    if (k >= 2) maps.D[k] = BitVector(k * Binomial(samples, k));
  }
  return maps;
}

void AddPair(FullMaps& maps, int a, int b) {
  const int set[] = {std::min(a, b), std::max(a, b)};
  maps.M[2].Set(RankOf(set));
}

void AddTriple(FullMaps& maps, std::array<int, 3> set) {
  std::sort(set.begin(), set.end());
  maps.M[3].Set(RankOf(set));
}

// Marks member `removed` (a sample) of the triple as removable.
void AddRemovable(FullMaps& maps, std::array<int, 3> set, int removed) {
  std::sort(set.begin(), set.end());
  const auto position = std::find(set.begin(), set.end(), removed) - set.begin();
  maps.D[3].Set(RankOf(set) * 3 + position);
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

std::uint32_t BigEndian32(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (int i = 0; i < 4; ++i) value = (value << 8) | static_cast<unsigned char>(bytes[at + i]);
  return value;
}

std::filesystem::path TempPath(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) / name;
}

TEST(M2GridTest, CodesWhichMapsHoldEachPairSymmetrically) {
  FullMaps first = EmptyMaps(6), second = EmptyMaps(6);
  AddPair(first, 1, 4);
  AddPair(second, 2, 5);
  AddPair(first, 0, 3);
  AddPair(second, 0, 3);
  const CategoryGrid grid = M2Grid(first, &second);
  EXPECT_EQ(grid.columns, 6);
  EXPECT_EQ(grid.rows, 6);
  EXPECT_EQ(grid.at(1, 4), kFirstOnly);
  EXPECT_EQ(grid.at(4, 1), kFirstOnly);
  EXPECT_EQ(grid.at(2, 5), kSecondOnly);
  EXPECT_EQ(grid.at(5, 2), kSecondOnly);
  EXPECT_EQ(grid.at(0, 3), kBoth);
  EXPECT_EQ(grid.at(3, 0), kBoth);
  EXPECT_EQ(grid.Count(0), 36u - 6u);  // the six marked cells
}

TEST(M2GridTest, SingleMapUsesTheFirstCode) {
  FullMaps maps = EmptyMaps(4);
  AddPair(maps, 0, 1);
  const CategoryGrid grid = M2Grid(maps, nullptr);
  EXPECT_EQ(grid.Count(kFirstOnly), 2u);
  EXPECT_EQ(grid.Count(0), 14u);
}

TEST(M2GridTest, RejectsMapsOfDifferentSampleCounts) {
  const FullMaps first = EmptyMaps(5), second = EmptyMaps(6);
  EXPECT_THAT([&] { M2Grid(first, &second); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("overlaid maps must have the same samples, got 5 and 6")));
}

TEST(M2GridTest, RejectsMapsWithoutPairs) {
  FullMaps maps = EmptyMaps(5);
  maps.max_k = 1;
  EXPECT_THAT([&] { M2Grid(maps, nullptr); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("got max_k = 1")));
}

TEST(D3SliceGridTest, ShowsThePairsLeftWhenTheRemovedSampleGoes) {
  FullMaps first = EmptyMaps(6), second = EmptyMaps(6);
  AddRemovable(first, {1, 3, 4}, 3);   // in the slice of 3 as pair (1, 4)
  AddRemovable(first, {1, 3, 4}, 1);   // removing 1: not in the slice of 3
  AddRemovable(second, {0, 3, 5}, 3);  // pair (0, 5)
  AddRemovable(first, {2, 3, 5}, 3);
  AddRemovable(second, {2, 3, 5}, 3);  // pair (2, 5), both
  const CategoryGrid grid = D3SliceGrid(first, &second, 3);
  EXPECT_EQ(grid.at(1, 4), kFirstOnly);
  EXPECT_EQ(grid.at(4, 1), kFirstOnly);
  EXPECT_EQ(grid.at(0, 5), kSecondOnly);
  EXPECT_EQ(grid.at(2, 5), kBoth);
  EXPECT_EQ(grid.at(5, 2), kBoth);
  EXPECT_EQ(grid.Count(0), 36u - 6u);
  for (int j = 0; j < 6; ++j) {
    EXPECT_EQ(grid.at(3, j), 0);
    EXPECT_EQ(grid.at(j, 3), 0);
  }
}

TEST(D3SliceGridTest, RejectsRemovedSampleOutOfRange) {
  const FullMaps maps = EmptyMaps(6);
  EXPECT_THAT([&] { D3SliceGrid(maps, nullptr, 6); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("removed sample must be in [0, 6), got 6")));
  EXPECT_THAT([&] { D3SliceGrid(maps, nullptr, -1); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("got -1")));
}

// Verifies ComputeD3Share against the definition, evaluated by brute force over every
// (pair {a, b}, third sample i) of random maps.
// The titles name the object, the condition and every parameter of the figure.
TEST(MapTitlesTest, NameTheObjectConditionAndParameters) {
  ModelParams params = ApplyConfigJson(
      R"({"fingers": 3, "radius_um": 5, "mu": 0.3, "pull_off_uN": 0.6, "step_um": 1,
          "hand": "rectangular"})",
      ModelParams{});
  const std::string parameters =
      "3 fingers r 5 um, mu 0.3, pull-off 0.6 uN (sticky), step 1 um, rectangular hand";
  EXPECT_EQ(M2Title("polygon", params), "M_2 of polygon (sticky, pull-off 0.6 uN); " + parameters);
  EXPECT_EQ(D3SliceTitle("polygon", 12.34, params),
            "D_3 of polygon, removed s = 12.3 um; " + parameters);
  params.pull_off_uN = 0;
  EXPECT_THAT(M2Title("gear", params), testing::StartsWith("M_2 of gear (non-sticky); 3 fingers"));
}

TEST(ComputeD3ShareTest, MatchesBruteForceOnRandomMaps) {
  std::mt19937 random(7);
  for (int trial = 0; trial < 20; ++trial) {
    const int s = 5 + trial % 9;
    FullMaps maps = EmptyMaps(s);
    std::bernoulli_distribution coin(0.5);
    for (std::uint64_t r = 0; r < maps.M[2].size(); ++r) if (coin(random)) maps.M[2].Set(r);
    for (std::uint64_t r = 0; r < maps.M[3].size(); ++r) if (coin(random)) maps.M[3].Set(r);
    for (std::uint64_t r = 0; r < maps.D[3].size(); ++r) if (coin(random)) maps.D[3].Set(r);
    const D3ShareTable table = ComputeD3Share(maps);
    ASSERT_EQ(table.per_sample.size(), static_cast<std::size_t>(s));
    D3Share total;
    for (int i = 0; i < s; ++i) {
      D3Share expected;
      for (int b = 0; b < s; ++b) {
        for (int a = 0; a < b; ++a) {
          if (a == i || b == i) continue;
          std::array<int, 3> set = {a, b, i};
          std::sort(set.begin(), set.end());
          const int pair[] = {a, b};
          if (!maps.InM(pair) || !maps.InM(set)) continue;
          ++expected.compatible;
          const int position = static_cast<int>(std::find(set.begin(), set.end(), i) - set.begin());
          expected.removable += maps.InD(set, position);
        }
      }
      EXPECT_EQ(table.per_sample[i].compatible, expected.compatible) << "trial " << trial << " i " << i;
      EXPECT_EQ(table.per_sample[i].removable, expected.removable) << "trial " << trial << " i " << i;
      total.compatible += expected.compatible;
      total.removable += expected.removable;
    }
    EXPECT_EQ(table.total.compatible, total.compatible);
    EXPECT_EQ(table.total.removable, total.removable);
  }
}

TEST(ComputeD3ShareTest, FractionIsZeroWhenNothingIsCompatible) {
  EXPECT_EQ(D3Share{}.fraction(), 0.0);
  EXPECT_DOUBLE_EQ((D3Share{4, 1}).fraction(), 0.25);
}

// A 40 um square sampled every 10 um: 16 samples, samples 0, 4, 8, 12 on the corners.
SampledContour Square40() {
  ModelParams params;
  params.step_um = 10;
  return SampledContour(Contour::Make({"square40", ContourKind::kPolygon, {{0, 0}, {40, 0}, {40, 40}, {0, 40}}}),
                        params);
}

TEST(DefaultD3RemovedSampleTest, PicksTheSampleWithMostRemovablePairsLowestFirst) {
  const SampledContour sampled = Square40();
  D3ShareTable table;
  table.per_sample.resize(16);
  table.per_sample[9].removable = 3;
  table.per_sample[6].removable = 3;
  table.per_sample[2].removable = 1;
  EXPECT_EQ(DefaultD3RemovedSample(table, sampled), 6);
}

TEST(DefaultD3RemovedSampleTest, WithoutD3TakesFirstAdmissibleFromAQuarterOfThePerimeter) {
  const SampledContour sampled = Square40();
  ASSERT_EQ(sampled.size(), 16);
  ASSERT_TRUE(sampled.sample(4).vertex);  // the corner (40, 0)
  D3ShareTable table;
  table.per_sample.resize(16);
  EXPECT_EQ(DefaultD3RemovedSample(table, sampled), 5);
}

TEST(MapFiguresTest, PngHasTheFigureSize) {
  FullMaps maps = EmptyMaps(10);
  AddPair(maps, 2, 7);
  const Figure figure = M2Figure(maps, "M_2 test");
  const auto path = TempPath("map_figures_test_m2.png");
  WriteFigure(figure, path.string());
  const std::string png = ReadFile(path);
  ASSERT_GE(png.size(), 24u);
  EXPECT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n");
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(BigEndian32(png, 16), static_cast<std::uint32_t>(figure.width));
  EXPECT_EQ(BigEndian32(png, 20), static_cast<std::uint32_t>(figure.height));
}

TEST(MapFiguresTest, OverlaySvgDrawsOneRectanglePerRunOfCells) {
  // Pairs {0, 1} (sticky only) and {2, 3} (both): cells (0,1), (1,0), (2,3), (3,2),
  // each a run of its own.
  FullMaps sticky = EmptyMaps(4), non_sticky = EmptyMaps(4);
  AddPair(sticky, 0, 1);
  AddPair(sticky, 2, 3);
  AddPair(non_sticky, 2, 3);
  const auto path = TempPath("map_figures_test_overlay.svg");
  WriteFigure(M2OverlayFigure(sticky, non_sticky, "overlay"), path.string());
  const std::string svg = ReadFile(path);
  const std::size_t grid = svg.find("<g id=\"grid\">");
  ASSERT_NE(grid, std::string::npos);
  const std::string cells = svg.substr(grid, svg.find("</g>", grid) - grid);
  std::size_t rects = 0;
  for (std::size_t at = cells.find("<rect"); at != std::string::npos; at = cells.find("<rect", at + 1)) ++rects;
  EXPECT_EQ(rects, 4u);
  EXPECT_THAT(svg, HasSubstr(">sticky only</text>"));
  EXPECT_THAT(svg, HasSubstr(">non-sticky only</text>"));
  EXPECT_THAT(svg, HasSubstr(">overlay</text>"));
}

TEST(MapFiguresTest, ObjectSvgDrawsEverySample) {
  const SampledContour sampled = Square40();
  const auto path = TempPath("map_figures_test_object.svg");
  WriteFigure(ObjectFigure(sampled, "square"), path.string());
  const std::string svg = ReadFile(path);
  std::size_t circles = 0;
  for (std::size_t at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1)) ++circles;
  EXPECT_EQ(circles, 16u);
  EXPECT_THAT(svg, HasSubstr(">admissible (12)</text>"));
  EXPECT_THAT(svg, HasSubstr(">vertex sample (4)</text>"));
}

TEST(MapFiguresTest, D3SliceFigureRejectsRemovedSampleOutOfRange) {
  const FullMaps maps = EmptyMaps(4);
  EXPECT_THAT([&] { D3SliceFigure(maps, nullptr, 9, "slice"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("got 9")));
}

}  // namespace
}  // namespace microdex
