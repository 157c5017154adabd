#include "planner/io/maps_json.h"

#include <string>

#include <gtest/gtest.h>

namespace microdex {
namespace {

// A report of 10 samples: C(10, 1) = 10, C(10, 2) = 45, C(10, 3) = 120.
MapsReport TenSampleReport() {
  MapsReport report;
  report.object = "builtin:square200";
  report.object_name = "square200";
  report.params.mu = 0.25;
  report.samples = 10;
  report.step_um = 80;
  report.admissible_samples = 6;
  report.vertex_samples = 4;
  report.max_k = 3;
  report.maps.sizes.M = {0, 0, 18, 60};
  report.maps.sizes.D = {0, 0, 0, 90};
  report.maps.sizes.I = {0, 0, 9, 30};
  report.maps.seconds = 1.5;
  report.maps.total_share = {200, 90};
  report.maps.slice_share = {8, 2};
  report.d3_removed_sample = 3;
  report.d3_removed_s_um = 240;
  return report;
}

TEST(MapsToJsonTest, ReportsCountsOfEveryK) {
  const nlohmann::json j = MapsToJson(TenSampleReport());
  EXPECT_EQ(j["samples"], 10);
  EXPECT_EQ(j["step_um"], 80.0);
  EXPECT_EQ(j["M"], (nlohmann::json{{"1", 0}, {"2", 18}, {"3", 60}}));
  EXPECT_EQ(j["D"], (nlohmann::json{{"2", 0}, {"3", 90}}));  // D_k starts at k = 2
  EXPECT_EQ(j["I"], (nlohmann::json{{"1", 0}, {"2", 9}, {"3", 30}}));
  EXPECT_EQ(j["seconds"], 1.5);
  EXPECT_EQ(j["object"], "builtin:square200");
  EXPECT_EQ(j["object_name"], "square200");
  EXPECT_EQ(j["admissible_samples"], 6);
  EXPECT_EQ(j["vertex_samples"], 4);
}

TEST(MapsToJsonTest, FractionsAreOverAllKSets) {
  // MODEL.md section 5: fractions over C(S, k), also for D_k.
  const nlohmann::json f = MapsToJson(TenSampleReport())["fractions"];
  EXPECT_DOUBLE_EQ(f["M"]["2"].get<double>(), 18.0 / 45);
  EXPECT_DOUBLE_EQ(f["M"]["3"].get<double>(), 60.0 / 120);
  EXPECT_DOUBLE_EQ(f["D"]["3"].get<double>(), 90.0 / 120);
  EXPECT_DOUBLE_EQ(f["I"]["2"].get<double>(), 9.0 / 45);
  EXPECT_FALSE(f["D"].contains("1"));
}

TEST(MapsToJsonTest, ReportsTheShareOfD3AmongM2) {
  const nlohmann::json share = MapsToJson(TenSampleReport())["d3_share"];
  EXPECT_EQ(share["removed_sample"], 3);
  EXPECT_EQ(share["removed_s_um"], 240.0);
  EXPECT_EQ(share["all"], (nlohmann::json{{"compatible", 200}, {"removable", 90}, {"fraction", 0.45}}));
  EXPECT_EQ(share["slice"]["fraction"], 0.25);
}

TEST(MapsToJsonTest, OmitsTheSliceWithoutARemovedSample) {
  MapsReport report = TenSampleReport();
  report.d3_removed_sample = -1;
  const nlohmann::json share = MapsToJson(report)["d3_share"];
  EXPECT_FALSE(share.contains("slice"));
  EXPECT_FALSE(share.contains("removed_sample"));
  EXPECT_TRUE(share.contains("all"));
}

TEST(MapsToJsonTest, EchoesTheParameters) {
  EXPECT_EQ(MapsToJson(TenSampleReport())["params"]["mu"], 0.25);
}

TEST(MapsToJsonTest, NonStickyAndImagesOnlyWhenPresent) {
  MapsReport report = TenSampleReport();
  nlohmann::json j = MapsToJson(report);
  EXPECT_FALSE(j.contains("non_sticky"));
  EXPECT_FALSE(j.contains("images"));

  report.non_sticky = MapsStats{};
  report.non_sticky->sizes.M = {0, 0, 5, 40};
  report.non_sticky->total_share = {10, 10};
  report.images = {{"m2_png", "out/square200_m2.png"}, {"object_svg", "out/square200_object.svg"}};
  j = MapsToJson(report);
  EXPECT_EQ(j["non_sticky"]["M"]["2"], 5);
  EXPECT_DOUBLE_EQ(j["non_sticky"]["fractions"]["M"]["3"].get<double>(), 40.0 / 120);
  EXPECT_EQ(j["non_sticky"]["d3_share"]["all"]["fraction"], 1.0);
  EXPECT_EQ(j["images"], (nlohmann::json{{"m2_png", "out/square200_m2.png"},
                                          {"object_svg", "out/square200_object.svg"}}));
}

}  // namespace
}  // namespace microdex
