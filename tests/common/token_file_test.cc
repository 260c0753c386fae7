// common/token_file: the "TOKEN [NAME]" format and its errors.
#include "common/token_file.h"

#include <gtest/gtest.h>

namespace {

TEST(TokenFileTest, ParsesTokensAndNamesSkippingCommentsAndBlankLines) {
  auto tokens = common::ParseTokens("# operators\nabc alice\n\n  defgh\n");
  ASSERT_TRUE(tokens.ok()) << tokens.status();
  EXPECT_EQ(tokens->size(), 2u);
  EXPECT_EQ(tokens->at("abc"), "alice");
  EXPECT_EQ(tokens->at("defgh"), "defg...");
}

TEST(TokenFileTest, AFileWithoutTokensIsInvalid) {
  EXPECT_EQ(common::ParseTokens("# none\n\n").status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(TokenFileTest, AMissingFileIsInvalidAndNamesTheFlag) {
  auto tokens = common::ReadTokenFile("/nonexistent/tokens", "--console_tokens_file");
  EXPECT_EQ(tokens.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(tokens.status().message().find("--console_tokens_file"), absl::string_view::npos);
}

}  // namespace
