// The link timeout of the bridge's commands (server/device_bridge_command.h): the
// message says what the check accepts (issue 14: it said "positive" but took 0).
#include "server/device_bridge_command.h"

#include <limits>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace microdex::server {
namespace {

using ::testing::HasSubstr;

std::string HomeError(double link_timeout_ms) {
  v1::HomeRequest request;
  request.set_link_timeout_ms(link_timeout_ms);
  try {
    HomeCommand(request);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(DeviceBridgeCommandTest, LinkTimeoutIsZeroForTheDevicesDefaultOrPositive) {
  EXPECT_EQ(HomeError(0), "");
  EXPECT_EQ(HomeError(250), "");
  v1::HomeRequest zero;
  zero.set_link_timeout_ms(0);
  EXPECT_EQ(HomeCommand(zero).link_timeout_ms, 0.0);
  const std::string must = "link_timeout_ms must be 0 (the device's default) or a finite positive number, got ";
  EXPECT_THAT(HomeError(-1), HasSubstr(must + "-1"));
  EXPECT_THAT(HomeError(std::numeric_limits<double>::infinity()), HasSubstr(must + "inf"));
}

}  // namespace
}  // namespace microdex::server
