#include "server/problem.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planner/io/builtin_objects.h"

namespace microdex::server {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Verifies the finding "object registration has no cap": past the count of objects
// or of their points, a new object is refused; one already held is still accepted.
TEST(ProblemBuilderTest, RegistrationStopsAtTheLimits) {
  ServerLimits limits;
  limits.max_registered_objects = 2;
  ProblemBuilder problems(limits, nullptr);
  problems.Register(BuiltinObject("polygon"));
  problems.Register(BuiltinObject("square200"));
  EXPECT_NO_THROW(problems.Register(BuiltinObject("polygon")));
  EXPECT_THAT([&] { problems.Register(BuiltinObject("arbitrary")); },
              ThrowsMessage<LimitError>(HasSubstr("holds 2 registered objects")));

  ServerLimits few_points;
  few_points.max_registered_points = BuiltinObject("polygon").points_um.size() + 1;
  ProblemBuilder small(few_points, nullptr);
  small.Register(BuiltinObject("polygon"));
  EXPECT_THAT([&] { small.Register(BuiltinObject("arbitrary")); },
              ThrowsMessage<LimitError>(HasSubstr("its limit is 1000 objects of")));
}

}  // namespace
}  // namespace microdex::server
