#include "server/token_auth.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace microdex::server {
namespace {

TEST(TokenAuthTest, LetsInOnlyExactBearerTokens) {
  const TokenAuth auth({"alpha", "beta-2"});
  EXPECT_TRUE(auth.required());
  EXPECT_TRUE(auth.Allows("Bearer alpha"));
  EXPECT_TRUE(auth.Allows("Bearer beta-2"));
  for (const char* header : {"", "alpha", "Bearer ", "Bearer alph", "Bearer alphaa", "bearer alpha",
                             "Basic alpha", "Bearer  alpha"}) {
    EXPECT_FALSE(auth.Allows(header)) << "'" << header << "'";
  }
}

TEST(TokenAuthTest, WithoutTokensEveryCallIsLetIn) {
  EXPECT_FALSE(TokenAuth().required());
  EXPECT_TRUE(TokenAuth().Allows(""));
}

TEST(TokenAuthTest, ReadsOneTokenALineSkippingCommentsAndBlanks) {
  const auto path = std::filesystem::temp_directory_path() / ("tokens-" + std::to_string(getpid()));
  std::ofstream(path) << "# comment\n\n  first \r\nsecond\n";
  const TokenAuth auth = TokenAuth::FromFile(path.string());
  std::ofstream(path) << "# only a comment\n";
  std::string empty_error;
  try {
    TokenAuth::FromFile(path.string());
  } catch (const std::invalid_argument& e) {
    empty_error = e.what();
  }
  std::filesystem::remove(path);
  EXPECT_TRUE(auth.Allows("Bearer first"));
  EXPECT_TRUE(auth.Allows("Bearer second"));
  EXPECT_FALSE(auth.Allows("Bearer # comment"));
  EXPECT_EQ(empty_error, "tokens file '" + path.string() + "' holds no token");
}

}  // namespace
}  // namespace microdex::server
