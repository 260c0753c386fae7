// services/session/console/console_flags: --console takes its operator tokens from
// the server's --auth_tokens_file (operator grants only), refuses to start with TLS
// on and no operator token, and has no check on a plaintext server. Only the page
// (/console/) is requested, which never reads sessions, so no service is needed.
#include "services/session/console/console_flags.h"

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "absl/flags/declare.h"
#include "absl/flags/flag.h"

ABSL_DECLARE_FLAG(bool, console);

namespace session {
namespace {

using ::testing::HasSubstr;

class ConsoleFlagsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    absl::SetFlag(&FLAGS_console, true);
    server_.metrics_address = "127.0.0.1:0";
  }
  void TearDown() override { absl::SetFlag(&FLAGS_console, false); }

  // Writes `text` as a tokens file and points the server options at it.
  void TokensFile(const std::string& name, const std::string& text) {
    const std::string path = ::testing::TempDir() + "/" + name;
    std::ofstream(path) << text;
    server_.tls_cert_file = "cert.pem";  // Only checked for presence here.
    server_.auth_tokens_file = path;
  }

  static int PageStatus(const Console& console, const std::string& token) {
    common::HttpRequest request;
    request.method = "GET";
    request.path = "/console/";
    if (!token.empty()) request.authorization = "Bearer " + token;
    return console.Handle(request).status;
  }

  common::ServerOptions server_;
};

TEST_F(ConsoleFlagsTest, OffMeansNoConsole) {
  absl::SetFlag(&FLAGS_console, false);
  auto console = NewConsoleFromFlags(nullptr, server_);
  ASSERT_TRUE(console.ok()) << console.status();
  EXPECT_EQ(*console, nullptr);
}

TEST_F(ConsoleFlagsTest, NeedsTheMetricsListener) {
  server_.metrics_address.clear();
  auto console = NewConsoleFromFlags(nullptr, server_);
  EXPECT_EQ(console.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(console.status().message()), HasSubstr("--metrics_address"));
}

TEST_F(ConsoleFlagsTest, PlaintextWithoutTokensHasNoCheck) {
  auto console = NewConsoleFromFlags(nullptr, server_);
  ASSERT_TRUE(console.ok()) << console.status();
  EXPECT_EQ(PageStatus(**console, ""), 200);
}

TEST_F(ConsoleFlagsTest, TlsWithoutATokensFileIsRefused) {
  server_.tls_cert_file = "cert.pem";
  auto console = NewConsoleFromFlags(nullptr, server_);
  EXPECT_EQ(console.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(console.status().message()),
              HasSubstr("the console needs operator tokens: --auth_tokens_file"));
}

TEST_F(ConsoleFlagsTest, ATokensFileWithoutAnOperatorIsRefused) {
  TokensFile("console_no_operator", "tok-a robot-a\ntok-svc session service\n");
  auto console = NewConsoleFromFlags(nullptr, server_);
  EXPECT_EQ(console.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(console.status().message()), HasSubstr("has no operator token"));
}

TEST_F(ConsoleFlagsTest, AMalformedTokensFileIsRefusedNamingTheLine) {
  TokensFile("console_bad", "tok-op console operator\ntok-x n admin\n");
  auto console = NewConsoleFromFlags(nullptr, server_);
  EXPECT_EQ(console.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(console.status().message()), HasSubstr("line 2: unknown scope 'admin'"));
}

TEST_F(ConsoleFlagsTest, OnlyOperatorTokensOfTheTokensFileOpenIt) {
  TokensFile("console_ok", "tok-op console operator\ntok-a robot-a\ntok-svc session service\n");
  auto console = NewConsoleFromFlags(nullptr, server_);
  ASSERT_TRUE(console.ok()) << console.status();
  ASSERT_NE(*console, nullptr);
  EXPECT_EQ(PageStatus(**console, "tok-op"), 200);
  EXPECT_EQ(PageStatus(**console, "tok-a"), 303);    // To the login page.
  EXPECT_EQ(PageStatus(**console, "tok-svc"), 303);
  EXPECT_EQ(PageStatus(**console, ""), 303);
}

}  // namespace
}  // namespace session
