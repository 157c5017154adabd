#include "planner/io/object_warnings.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace microdex {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

/// A square of side `side_um`, centred on the origin.
Contour Square(double side_um) {
  const double h = side_um / 2;
  return Contour::Make({"square", ContourKind::kPolygon, {{-h, -h}, {h, -h}, {h, h}, {-h, h}}});
}

TEST(ObjectWarningsTest, UsualObjectHasNone) {
  EXPECT_THAT(ObjectWarnings("square", Square(50), ModelParams{}), IsEmpty());
}

TEST(ObjectWarningsTest, TooLargeAndTooSmallObjectsNameTheirSize) {
  ModelParams params;
  params.step_um = 100;
  EXPECT_THAT(ObjectWarnings("big", Square(5000), params),
              ElementsAre(HasSubstr("object 'big' is 5000 x 5000 um, outside the usual 1 to "
                                    "200 um: check the file's units (--um-per-unit)")));
  params.step_um = 0.01;
  params.radius_um = 0.1;
  EXPECT_THAT(ObjectWarnings("dust", Square(0.5), params),
              ElementsAre(HasSubstr("object 'dust' is 0.5 x 0.5 um, outside the usual")));
}

TEST(ObjectWarningsTest, FingerLargerThanTheObjectIsNamed) {
  ModelParams params;
  params.radius_um = 20;
  // L_c of a 20 um square: half its diagonal, 14.14 um.
  EXPECT_THAT(ObjectWarnings("small", Square(20), params),
              ElementsAre("the finger radius 20 um is larger than object 'small' (14.14 um from "
                          "its centroid to its farthest point): few or no contacts will be "
                          "admissible"));
}

TEST(ObjectWarningsTest, ManySamplesAreCounted) {
  ModelParams params;
  params.step_um = 0.1;  // a 200 um square: 800 um of perimeter, 8000 samples
  EXPECT_THAT(ObjectWarnings("fine", Square(200), params),
              ElementsAre(HasSubstr("object 'fine' gives 8000 samples (perimeter 800 um at step "
                                    "0.1 um), more than 5000")));
}

}  // namespace
}  // namespace microdex
