// The robot client against a scripted in-process session service: turn tracking,
// retries with backoff on UNAVAILABLE only, option checks, TLS with bearer tokens.
#include "clients/robot_client.h"

#include <cstdlib>
#include <fstream>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/server.h"
#include "tests/clients/fake_session.h"

namespace {

using ::testing::ElementsAre;

class RobotClientTest : public ::testing::Test {
 protected:
  void SetUp() override {
    grpc::ServerBuilder builder;
    builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port_);
    builder.RegisterService(&fake_);
    server_ = builder.BuildAndStart();
    ASSERT_NE(port_, 0);
    channel_ = grpc::CreateChannel("127.0.0.1:" + std::to_string(port_),
                                   grpc::InsecureChannelCredentials());
    options_.sleep = [this](absl::Duration d) { sleeps_.push_back(d); };
  }
  void TearDown() override { server_->Shutdown(); }

  static ttr::v1::Scene TwoCups() {
    ttr::v1::Scene scene;
    for (int i = 0; i < 2; ++i) {
      ttr::v1::Region* r = scene.mutable_regions()->add_regions();
      r->mutable_box()->set_x(100.0f + 200.0f * static_cast<float>(i));
      r->mutable_box()->set_y(50);
      r->mutable_box()->set_w(40);
      r->mutable_box()->set_h(60);
      r->set_caption(i == 0 ? "a red cup" : "a red plastic cup");
    }
    return scene;
  }

  testing_util::FakeSessionService fake_;
  std::unique_ptr<grpc::Server> server_;
  int port_ = 0;
  std::shared_ptr<grpc::Channel> channel_;
  clients::RobotClientOptions options_;
  std::vector<absl::Duration> sleeps_;
};

TEST_F(RobotClientTest, TracksTurnAndSessionAcrossAConversation) {
  auto robot = clients::RobotClient::Create("robot-1", channel_, options_);
  ASSERT_TRUE(robot.ok()) << robot.status();
  EXPECT_EQ((*robot)->turn(), 0);
  const ttr::v1::Scene scene = TwoCups();
  auto asked = (*robot)->Instruct("bring me the red cup", &scene);
  ASSERT_TRUE(asked.ok()) << asked.status();
  EXPECT_TRUE(asked->has_question());
  EXPECT_EQ((*robot)->turn(), 1);
  EXPECT_EQ((*robot)->session_id(), "s-robot-1");
  auto planned = (*robot)->Answer("the left one");
  ASSERT_TRUE(planned.ok()) << planned.status();
  EXPECT_EQ((*robot)->turn(), 2);
  ASSERT_TRUE(planned->has_plan());
  EXPECT_EQ(planned->plan().actions(0).arguments(0).object().caption(), "a red cup");
  EXPECT_EQ((*robot)->last_attempts(), 1);
  EXPECT_TRUE(sleeps_.empty());
}

TEST_F(RobotClientTest, ObserveAfterAnInstructionWithoutScene) {
  auto robot = clients::RobotClient::Create("robot-2", channel_, options_);
  ASSERT_TRUE(robot.ok());
  auto waiting = (*robot)->Instruct("bring me the red cup");
  ASSERT_TRUE(waiting.ok());
  EXPECT_EQ(waiting->session_state(), ttr::v1::SESSION_STATE_AWAITING_SCENE);
  auto asked = (*robot)->Observe(TwoCups());
  ASSERT_TRUE(asked.ok()) << asked.status();
  EXPECT_EQ(asked->state(), ttr::v1::AMBIGUITY_STATE_AA);
  auto cancelled = (*robot)->Cancel("changed my mind");
  ASSERT_TRUE(cancelled.ok());
  EXPECT_EQ(cancelled->abort_reason(), "changed my mind");
  EXPECT_EQ((*robot)->turn(), 3);
}

TEST_F(RobotClientTest, RetriesUnavailableWithDoublingJitteredBackoff) {
  auto robot = clients::RobotClient::Create("robot-3", channel_, options_);
  ASSERT_TRUE(robot.ok());
  fake_.FailNext(2);
  auto response = (*robot)->Instruct("bring me the cup");
  ASSERT_TRUE(response.ok()) << response.status();
  EXPECT_EQ((*robot)->last_attempts(), 3);
  EXPECT_EQ(fake_.resolve_calls(), 3);
  EXPECT_EQ(fake_.applied_turns(), 1);
  ASSERT_EQ(sleeps_.size(), 2u);
  // 50 ms then 100 ms, each within +-20%.
  EXPECT_GE(sleeps_[0], absl::Milliseconds(40));
  EXPECT_LT(sleeps_[0], absl::Milliseconds(60));
  EXPECT_GE(sleeps_[1], absl::Milliseconds(80));
  EXPECT_LT(sleeps_[1], absl::Milliseconds(120));
}

TEST_F(RobotClientTest, BackoffStopsGrowingAtMaxBackoff) {
  options_.initial_backoff = absl::Seconds(1);
  options_.max_backoff = absl::Seconds(2);
  options_.max_attempts = 5;
  auto robot = clients::RobotClient::Create("robot-4", channel_, options_);
  ASSERT_TRUE(robot.ok());
  fake_.FailNext(4);
  ASSERT_TRUE((*robot)->Instruct("bring me the cup").ok());
  ASSERT_EQ(sleeps_.size(), 4u);
  for (absl::Duration d : sleeps_) EXPECT_LT(d, absl::Milliseconds(2400));
  EXPECT_GE(sleeps_[3], absl::Milliseconds(1600));
}

TEST_F(RobotClientTest, GivesUpAfterMaxAttemptsWithTheLastError) {
  options_.max_attempts = 3;
  auto robot = clients::RobotClient::Create("robot-5", channel_, options_);
  ASSERT_TRUE(robot.ok());
  fake_.FailNext(10);
  auto response = (*robot)->Instruct("bring me the cup");
  EXPECT_EQ(response.status().code(), absl::StatusCode::kUnavailable);
  EXPECT_EQ(fake_.resolve_calls(), 3);
  EXPECT_EQ(sleeps_.size(), 2u);
  EXPECT_EQ((*robot)->turn(), 0);
}

TEST_F(RobotClientTest, DoesNotRetryAStaleTurn) {
  auto robot = clients::RobotClient::Create("robot-6", channel_, options_);
  ASSERT_TRUE(robot.ok());
  (*robot)->SetTurn(5);
  auto response = (*robot)->Instruct("bring me the cup");
  EXPECT_EQ(response.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ((*robot)->last_attempts(), 1);
  EXPECT_TRUE(sleeps_.empty());
}

TEST_F(RobotClientTest, GetAndEndSessionResetTheTurn) {
  auto robot = clients::RobotClient::Create("robot-7", channel_, options_);
  ASSERT_TRUE(robot.ok());
  EXPECT_EQ((*robot)->GetSession().status().code(), absl::StatusCode::kNotFound);
  ASSERT_TRUE((*robot)->Instruct("bring me the cup").ok());
  auto info = (*robot)->GetSession();
  ASSERT_TRUE(info.ok());
  EXPECT_EQ(info->turn(), 1);
  auto existed = (*robot)->EndSession();
  ASSERT_TRUE(existed.ok());
  EXPECT_TRUE(*existed);
  EXPECT_EQ((*robot)->turn(), 0);
  EXPECT_TRUE((*robot)->Instruct("bring me the cup").ok());  // Turn 0 is current again.
}

TEST(RobotClientOptionsTest, RejectsBadRobotIdsAndOptions) {
  auto channel = grpc::CreateChannel("127.0.0.1:1", grpc::InsecureChannelCredentials());
  EXPECT_TRUE(clients::RobotClient::Create(std::string(64, 'a'), channel).ok());
  for (const std::string& id : {std::string(), std::string(65, 'a'), std::string("a b"),
                               std::string("r\xc3\xa9")}) {
    EXPECT_EQ(clients::RobotClient::Create(id, channel).status().code(),
              absl::StatusCode::kInvalidArgument) << id;
  }
  clients::RobotClientOptions options;
  options.max_attempts = 0;
  EXPECT_EQ(clients::RobotClient::Create("r", channel, options).status().code(),
            absl::StatusCode::kInvalidArgument);
  options.max_attempts = 21;
  EXPECT_EQ(clients::RobotClient::Create("r", channel, options).status().code(),
            absl::StatusCode::kInvalidArgument);
  options.max_attempts = 20;
  EXPECT_TRUE(clients::RobotClient::Create("r", channel, options).ok());
  options.deadline = absl::ZeroDuration();
  EXPECT_EQ(clients::RobotClient::Create("r", channel, options).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(NewChannelTest, RefusesATokenWithoutTls) {
  clients::ChannelOptions options;
  options.token = "secret";
  auto channel = clients::NewChannel(options);
  EXPECT_EQ(channel.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(channel.status().message()), ::testing::HasSubstr("token"));
}

// TLS with a self-signed certificate made by openssl for this test, and tokens.
class TlsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/ttr-tls-XXXXXX";
    dir_ = mkdtemp(tmpl);
    const std::string command =
        "openssl req -x509 -newkey rsa:2048 -nodes -days 2 -subj /CN=localhost "
        "-addext subjectAltName=DNS:localhost,IP:127.0.0.1 -keyout " + dir_ + "/key.pem -out " +
        dir_ + "/cert.pem >/dev/null 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << "openssl failed";
    std::ofstream(dir_ + "/tokens") << "# token name\ntok-robot-1 robot-1\ntok-robot-2 robot-2\n";
    std::ifstream in(dir_ + "/cert.pem");
    ca_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  void TearDown() override { std::system(("rm -rf " + dir_).c_str()); }

  absl::StatusOr<std::unique_ptr<common::GrpcServer>> Start(bool with_tokens) {
    common::ServerOptions options;
    options.address = "127.0.0.1:0";
    options.tls_cert_file = dir_ + "/cert.pem";
    options.tls_key_file = dir_ + "/key.pem";
    if (with_tokens) options.auth_tokens_file = dir_ + "/tokens";
    return common::GrpcServer::Start(options, {&fake_}, {"ttr.v1.SessionService"});
  }
  absl::StatusCode InstructWith(int port, bool tls, const std::string& token) {
    clients::ChannelOptions options;
    options.address = "localhost:" + std::to_string(port);
    options.tls = tls;
    options.tls_root_certs_pem = ca_;
    options.token = token;
    auto channel = clients::NewChannel(options);
    if (!channel.ok()) return channel.status().code();
    clients::RobotClientOptions robot_options;
    robot_options.max_attempts = 1;
    robot_options.deadline = absl::Seconds(5);
    auto robot = clients::RobotClient::Create("robot-1", *channel, robot_options);
    (*robot)->SetTurn(-1);  // Never current: OK means the call got through to the fake.
    return (*robot)->Instruct("bring me the cup").status().code();
  }

  std::string dir_, ca_;
  testing_util::FakeSessionService fake_;
};

TEST_F(TlsTest, AcceptsKnownTokensAndRejectsOthers) {
  auto server = Start(/*with_tokens=*/true);
  ASSERT_TRUE(server.ok()) << server.status();
  const int port = (*server)->port();
  EXPECT_EQ(InstructWith(port, true, "tok-robot-1"), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(InstructWith(port, true, "tok-robot-2"), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(InstructWith(port, true, "tok-robot-3"), absl::StatusCode::kUnauthenticated);
  EXPECT_EQ(InstructWith(port, true, ""), absl::StatusCode::kUnauthenticated);
  EXPECT_EQ(InstructWith(port, false, ""), absl::StatusCode::kUnavailable);  // Plaintext.
  EXPECT_EQ(fake_.resolve_calls(), 2);
}

TEST_F(TlsTest, TlsWithoutTokensServesAnyTlsClient) {
  auto server = Start(/*with_tokens=*/false);
  ASSERT_TRUE(server.ok()) << server.status();
  EXPECT_EQ(InstructWith((*server)->port(), true, ""), absl::StatusCode::kFailedPrecondition);
}

TEST_F(TlsTest, ServerStartRejectsTokensWithoutTlsAndHalfTls) {
  common::ServerOptions options;
  options.address = "127.0.0.1:0";
  options.auth_tokens_file = dir_ + "/tokens";
  EXPECT_EQ(common::GrpcServer::Start(options, {&fake_}, {}).status().code(),
            absl::StatusCode::kInvalidArgument);
  options.auth_tokens_file.clear();
  options.tls_cert_file = dir_ + "/cert.pem";
  EXPECT_EQ(common::GrpcServer::Start(options, {&fake_}, {}).status().code(),
            absl::StatusCode::kInvalidArgument);
  options.tls_key_file = dir_ + "/missing.pem";
  EXPECT_EQ(common::GrpcServer::Start(options, {&fake_}, {}).status().code(),
            absl::StatusCode::kInvalidArgument);
}

}  // namespace
