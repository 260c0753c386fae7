// Who may touch which session: a real TLS server with bearer tokens on a port the
// OS picks, the session service and the four (fake) internal services on it.
// Robot tokens act only for their own robots; operators list, read and end any
// session; only operator and service tokens reach the internal services.
#include "common/authorization.h"

#include <cstdlib>
#include <fstream>
#include <iterator>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <grpcpp/health_check_service_interface.h>

#include "tests/session/fake_backends.h"
#include "grpc/health/v1/health.grpc.pb.h"

namespace {

using ::testing::HasSubstr;
using ::testing::UnorderedElementsAre;
using namespace ttr::v1;  // NOLINT: test brevity.
using testing_util::SessionHarness;

TEST(ParseTokensFileTest, ANameWithoutScopesIsTheRobotId) {
  auto tokens = common::ParseTokensFile("# comment\ntok-a robot-a\n\ntok-op ops operator # x\n");
  ASSERT_TRUE(tokens.ok()) << tokens.status();
  ASSERT_EQ(tokens->size(), 2u);
  EXPECT_THAT(tokens->at("tok-a").robots, ::testing::ElementsAre("robot-a"));
  EXPECT_FALSE(tokens->at("tok-a").operator_scope);
  EXPECT_TRUE(tokens->at("tok-op").operator_scope);
  EXPECT_TRUE(tokens->at("tok-op").robots.empty());
}

TEST(ParseTokensFileTest, ReadsRobotListsWildcardsAndServiceScopes) {
  auto tokens = common::ParseTokensFile("t1 gw robots=r1,r2\nt2 fleet robots=*\nt3 session service\n");
  ASSERT_TRUE(tokens.ok()) << tokens.status();
  EXPECT_THAT(tokens->at("t1").robots, ::testing::ElementsAre("r1", "r2"));
  EXPECT_TRUE(tokens->at("t2").all_robots);
  EXPECT_TRUE(tokens->at("t3").service_scope);
}

TEST(ParseTokensFileTest, RejectsBadLinesNamingTheLine) {
  auto nameless = common::ParseTokensFile("ok robot-1\nlonely\n");
  EXPECT_EQ(nameless.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(nameless.status().message()), HasSubstr("line 2: a token needs a NAME"));
  auto unknown = common::ParseTokensFile("t n admin\n");
  EXPECT_THAT(std::string(unknown.status().message()), HasSubstr("unknown scope 'admin'"));
  auto empty_id = common::ParseTokensFile("t n robots=a,,b\n");
  EXPECT_THAT(std::string(empty_id.status().message()), HasSubstr("empty robot id"));
  EXPECT_EQ(common::ParseTokensFile("# nothing\n").status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(ReadTokensFileTest, ReadsTheFileAndNamesItInErrors) {
  const std::string dir = ::testing::TempDir();
  std::ofstream(dir + "/read_tokens_ok") << "tok-op console operator\ntok-a robot-a\n";
  auto tokens = common::ReadTokensFile(dir + "/read_tokens_ok");
  ASSERT_TRUE(tokens.ok()) << tokens.status();
  EXPECT_TRUE(tokens->at("tok-op").operator_scope);
  EXPECT_THAT(tokens->at("tok-a").robots, ::testing::ElementsAre("robot-a"));

  auto missing = common::ReadTokensFile(dir + "/no_such_tokens");
  EXPECT_EQ(missing.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(missing.status().message()),
              HasSubstr("--auth_tokens_file: cannot read '" + dir + "/no_such_tokens'"));
  std::ofstream(dir + "/read_tokens_bad") << "t n admin\n";
  auto bad = common::ReadTokensFile(dir + "/read_tokens_bad");
  EXPECT_EQ(bad.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(bad.status().message()), HasSubstr("line 1: unknown scope 'admin'"));
  EXPECT_THAT(std::string(bad.status().message()), HasSubstr(dir + "/read_tokens_bad"));
}

TEST(AuthorizeRobotTest, RobotGrantsActOnlyForTheirRobots) {
  common::Caller unchecked;
  EXPECT_TRUE(common::AuthorizeRobot(unchecked, "anyone").ok());
  common::Caller robot;
  robot.checked = true;
  robot.grant.name = "robot-a";
  robot.grant.robots = {"robot-a"};
  EXPECT_TRUE(common::AuthorizeRobot(robot, "robot-a").ok());
  absl::Status denied = common::AuthorizeRobot(robot, "robot-b");
  EXPECT_EQ(denied.code(), absl::StatusCode::kPermissionDenied);
  EXPECT_EQ(denied.message(), "robot_id: client 'robot-a' may not act for robot 'robot-b'");
  EXPECT_FALSE(common::MayListAll(robot));
  robot.grant.all_robots = true;
  EXPECT_TRUE(common::MayActFor(robot, "robot-b"));
  EXPECT_TRUE(common::MayListAll(robot));
}

TEST(AuthorizeRobotTest, OnlyOperatorAndServiceGrantsCallInternalMethods) {
  common::Grant robot;
  robot.robots = {"r"};
  EXPECT_TRUE(common::MayCallMethod(robot, "/ttr.v1.SessionService/Resolve"));
  EXPECT_TRUE(common::MayCallMethod(robot, "/grpc.health.v1.Health/Check"));
  EXPECT_FALSE(common::MayCallMethod(robot, "/ttr.v1.GroundingService/Ground"));
  EXPECT_FALSE(common::MayCallMethod(robot, ""));
  common::Grant service;
  service.service_scope = true;
  EXPECT_TRUE(common::MayCallMethod(service, "/ttr.v1.GroundingService/Ground"));
}

class SessionAuthorizationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/ttr-authz-XXXXXX";
    dir_ = mkdtemp(tmpl);
    const std::string command =
        "openssl req -x509 -newkey rsa:2048 -nodes -days 2 -subj /CN=localhost "
        "-addext subjectAltName=DNS:localhost,IP:127.0.0.1 -keyout " + dir_ + "/key.pem -out " +
        dir_ + "/cert.pem >/dev/null 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << "openssl failed";
    std::ofstream(dir_ + "/tokens") << "tok-a robot-a\ntok-b robot-b\ntok-op console operator\n"
                                       "tok-svc session service\ntok-fleet gateway robots=*\n";
    std::ifstream in(dir_ + "/cert.pem");
    ca_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    common::ServerOptions options;
    options.tls_cert_file = dir_ + "/cert.pem";
    options.tls_key_file = dir_ + "/key.pem";
    options.auth_tokens_file = dir_ + "/tokens";
    h_ = std::make_unique<SessionHarness>(session::SessionServiceOptions{}, nullptr,
                                          session::DeploymentMap(), &options);
    ASSERT_TRUE(h_->start_status.ok()) << h_->start_status;
    Task task;
    task.set_type(TASK_TYPE_BRINGING);
    task.add_arguments()->set_role(ROLE_OBJECT);
    task.mutable_arguments(0)->set_text("the cup");
    h_->language.tasks["bring me the cup"] = task;
  }
  void TearDown() override {
    h_.reset();
    std::system(("rm -rf " + dir_).c_str());
  }

  std::shared_ptr<grpc::Channel> ChannelWith(const std::string& token) {
    grpc::SslCredentialsOptions ssl;
    ssl.pem_root_certs = ca_;
    std::shared_ptr<grpc::ChannelCredentials> credentials = grpc::SslCredentials(ssl);
    if (!token.empty()) {
      credentials = grpc::CompositeChannelCredentials(credentials,
                                                      grpc::AccessTokenCredentials(token));
    }
    grpc::ChannelArguments args;
    args.SetSslTargetNameOverride("localhost");
    return grpc::CreateCustomChannel(h_->server->bound_address(), credentials, args);
  }
  static void Deadline(grpc::ClientContext* c) {
    c->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
  }
  grpc::Status Instruct(const std::string& token, const std::string& robot, int64_t turn = 0) {
    ResolveRequest request;
    request.set_robot_id(robot);
    request.set_turn(turn);
    request.mutable_instruct()->set_instruction("bring me the cup");
    ResolveResponse response;
    grpc::ClientContext c;
    Deadline(&c);
    return SessionService::NewStub(ChannelWith(token))->Resolve(&c, request, &response);
  }
  grpc::Status Answer(const std::string& token, const std::string& robot) {
    ResolveRequest request;
    request.set_robot_id(robot);
    request.set_turn(1);
    request.mutable_answer()->set_text("the red one");
    ResolveResponse response;
    grpc::ClientContext c;
    Deadline(&c);
    return SessionService::NewStub(ChannelWith(token))->Resolve(&c, request, &response);
  }
  grpc::Status Get(const std::string& token, const std::string& robot, SessionInfo* info) {
    GetSessionRequest request;
    request.set_robot_id(robot);
    grpc::ClientContext c;
    Deadline(&c);
    return SessionService::NewStub(ChannelWith(token))->GetSession(&c, request, info);
  }
  grpc::Status End(const std::string& token, const std::string& robot) {
    EndSessionRequest request;
    request.set_robot_id(robot);
    EndSessionResponse response;
    grpc::ClientContext c;
    Deadline(&c);
    return SessionService::NewStub(ChannelWith(token))->EndSession(&c, request, &response);
  }
  std::vector<std::string> List(const std::string& token) {
    ListSessionsRequest request;
    ListSessionsResponse response;
    grpc::ClientContext c;
    Deadline(&c);
    grpc::Status s = SessionService::NewStub(ChannelWith(token))->ListSessions(&c, request, &response);
    EXPECT_TRUE(s.ok()) << s.error_message();
    std::vector<std::string> robots;
    for (const SessionInfo& info : response.sessions()) robots.push_back(info.robot_id());
    return robots;
  }
  grpc::Status Ground(const std::string& token) {
    GroundRequest request;
    request.mutable_argument()->set_text("the cup");
    GroundResponse response;
    grpc::ClientContext c;
    Deadline(&c);
    return GroundingService::NewStub(ChannelWith(token))->Ground(&c, request, &response);
  }

  std::string dir_, ca_;
  std::unique_ptr<SessionHarness> h_;
};

TEST_F(SessionAuthorizationTest, ARobotTokenCannotTouchAnotherRobotsSession) {
  const grpc::Status own = Instruct("tok-a", "robot-a");
  ASSERT_TRUE(own.ok()) << own.error_code() << " " << own.error_message();
  ASSERT_TRUE(Instruct("tok-b", "robot-b").ok());
  SessionInfo before;
  ASSERT_TRUE(Get("tok-b", "robot-b", &before).ok());

  const grpc::Status instruct = Instruct("tok-a", "robot-b", 1);
  EXPECT_EQ(instruct.error_code(), grpc::StatusCode::PERMISSION_DENIED);
  EXPECT_EQ(instruct.error_message(), "robot_id: client 'robot-a' may not act for robot 'robot-b'");
  const grpc::Status answer = Answer("tok-a", "robot-b");
  EXPECT_EQ(answer.error_code(), grpc::StatusCode::PERMISSION_DENIED);
  EXPECT_THAT(answer.error_message(), HasSubstr("robot 'robot-b'"));
  SessionInfo info;
  const grpc::Status get = Get("tok-a", "robot-b", &info);
  EXPECT_EQ(get.error_code(), grpc::StatusCode::PERMISSION_DENIED);
  EXPECT_THAT(get.error_message(), HasSubstr("robot 'robot-b'"));
  EXPECT_EQ(End("tok-a", "robot-b").error_code(), grpc::StatusCode::PERMISSION_DENIED);
  // A robot without a session is denied the same way: the answer never tells.
  EXPECT_EQ(Get("tok-a", "robot-z", &info).error_message(),
            "robot_id: client 'robot-a' may not act for robot 'robot-z'");

  SessionInfo after;
  ASSERT_TRUE(Get("tok-b", "robot-b", &after).ok());
  EXPECT_EQ(after.turn(), before.turn());
  EXPECT_EQ(after.session_id(), before.session_id());
}

TEST_F(SessionAuthorizationTest, ARobotListsOnlyItsOwnSessionsAndOperatorsListAndEndAny) {
  ASSERT_TRUE(Instruct("tok-a", "robot-a").ok());
  ASSERT_TRUE(Instruct("tok-b", "robot-b").ok());
  EXPECT_THAT(List("tok-a"), UnorderedElementsAre("robot-a"));
  EXPECT_THAT(List("tok-b"), UnorderedElementsAre("robot-b"));
  EXPECT_THAT(List("tok-op"), UnorderedElementsAre("robot-a", "robot-b"));
  EXPECT_THAT(List("tok-fleet"), UnorderedElementsAre("robot-a", "robot-b"));
  SessionInfo info;
  EXPECT_TRUE(Get("tok-op", "robot-b", &info).ok());
  EXPECT_TRUE(End("tok-op", "robot-b").ok());
  EXPECT_EQ(Get("tok-b", "robot-b", &info).error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_TRUE(Instruct("tok-fleet", "robot-c").ok());
}

TEST_F(SessionAuthorizationTest, OnlyServiceAndOperatorTokensReachTheInternalServices) {
  const grpc::Status robot = Ground("tok-a");
  EXPECT_EQ(robot.error_code(), grpc::StatusCode::PERMISSION_DENIED);
  EXPECT_THAT(robot.error_message(), HasSubstr("/ttr.v1.GroundingService/Ground"));
  EXPECT_TRUE(Ground("tok-svc").ok());
  EXPECT_TRUE(Ground("tok-op").ok());
  // A robot's own turn still reaches them, over ttr-stack's in-process channel.
  EXPECT_TRUE(Instruct("tok-a", "robot-a").ok());
  grpc::ClientContext c;
  Deadline(&c);
  grpc::health::v1::HealthCheckRequest health;
  grpc::health::v1::HealthCheckResponse serving;
  EXPECT_TRUE(grpc::health::v1::Health::NewStub(ChannelWith("tok-a"))->Check(&c, health, &serving).ok());
}

TEST_F(SessionAuthorizationTest, NoTokenOrAnUnknownTokenIsUnauthenticated) {
  EXPECT_EQ(Instruct("", "robot-a").error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(Instruct("tok-nobody", "robot-a").error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(Ground("").error_code(), grpc::StatusCode::UNAUTHENTICATED);
}

}  // namespace
