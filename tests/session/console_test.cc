// services/session/console: routes, the operator-token check (operator grants of
// the tokens file only; bearer header, login form and cookie), and the JSON it
// serves from the Resolver's
// ListSessions/GetSession (a session put straight into an in-memory store).
#include "services/session/console/console.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "services/session/in_memory_session_store.h"
#include "tests/common/fake_clock.h"

namespace session {
namespace {

using ::testing::Contains;
using ::testing::HasSubstr;

// Grants as common::ParseTokensFile makes them.
std::map<std::string, common::Grant> Grants(const std::string& tokens_file) {
  absl::StatusOr<std::map<std::string, common::Grant>> grants = common::ParseTokensFile(tokens_file);
  EXPECT_TRUE(grants.ok()) << grants.status();
  return grants.ok() ? *grants : std::map<std::string, common::Grant>{};
}

common::HttpRequest Get(const std::string& path, const std::string& query = "") {
  common::HttpRequest request;
  request.method = "GET";
  request.path = path;
  request.query = query;
  return request;
}

class ConsoleTest : public ::testing::Test {
 protected:
  ConsoleTest()
      : store_(SessionStoreOptions{}, &clock_),
        resolver_(ResolverOptions{}, &backends_, &store_, &map_, &clock_) {
    ttr::v1::StoredSession s;
    s.set_robot_id("r1");
    s.set_session_id("s1");
    s.set_turn(2);
    s.set_session_state(ttr::v1::SESSION_STATE_AWAITING_ANSWER);
    s.set_instruction("bring me the cup");
    auto* region = s.mutable_scene_regions()->add_regions();
    region->set_caption("a red cup");
    s.add_candidates()->set_caption("red cup");
    s.add_grounding_trace()->set_action("kept");
    s.mutable_pending_question()->set_text("Which one did you mean?");
    EXPECT_TRUE(*store_.CompareAndSet("r1", 0, s));
  }

  Console Make(ConsoleOptions options, bool connected = true) {
    return Console(std::move(options), [this, connected] { return connected ? &resolver_ : nullptr; },
                   &clock_);
  }

  testing_util::FakeClock clock_;
  InMemorySessionStore store_;
  Backends backends_;
  DeploymentMap map_;
  Resolver resolver_;
};

TEST_F(ConsoleTest, ServesThePageAndItsScript) {
  Console console = Make({});
  EXPECT_THAT(console.Handle(Get("/console/")).body, HasSubstr("<canvas id=\"scene\""));
  EXPECT_EQ(console.Handle(Get("/console/console.js")).content_type,
            "text/javascript; charset=utf-8");
  common::HttpResponse moved = console.Handle(Get("/console"));
  EXPECT_EQ(moved.status, 303);
  EXPECT_THAT(moved.headers, Contains("Location: /console/"));
  EXPECT_EQ(console.Handle(Get("/console/nope")).status, 404);
}

TEST_F(ConsoleTest, ListsSessionsAndShowsOneWithSceneAndTrace) {
  Console console = Make({});
  common::HttpResponse list = console.Handle(Get("/console/api/sessions"));
  EXPECT_EQ(list.status, 200);
  EXPECT_THAT(list.body, HasSubstr("\"robot_id\":\"r1\""));
  EXPECT_THAT(list.body, HasSubstr("\"session_state\":\"SESSION_STATE_AWAITING_ANSWER\""));
  EXPECT_THAT(list.body, ::testing::Not(HasSubstr("scene_regions")));  // GetSession only.
  common::HttpResponse one = console.Handle(Get("/console/api/session", "robot=r1"));
  EXPECT_EQ(one.status, 200);
  EXPECT_THAT(one.body, HasSubstr("\"caption\":\"a red cup\""));
  EXPECT_THAT(one.body, HasSubstr("\"grounding_trace\":[{\"action\":\"kept\"}]"));
  EXPECT_THAT(one.body, HasSubstr("\"instruction\":\"bring me the cup\""));
  EXPECT_EQ(console.Handle(Get("/console/api/session", "robot=r2")).status, 404);
  EXPECT_EQ(console.Handle(Get("/console/api/session", "robot=a%20b")).status, 400);
}

TEST_F(ConsoleTest, AnUnconnectedServiceIsUnavailable) {
  Console console = Make({}, /*connected=*/false);
  EXPECT_EQ(console.Handle(Get("/console/api/sessions")).status, 503);
}

TEST_F(ConsoleTest, WithTokensEveryPageButLoginNeedsOne) {
  Console console = Make({Grants("secret alice operator\n")});
  EXPECT_EQ(console.Handle(Get("/console/api/sessions")).status, 401);
  common::HttpResponse page = console.Handle(Get("/console/"));
  EXPECT_EQ(page.status, 303);
  EXPECT_THAT(page.headers, Contains("Location: /console/login"));
  EXPECT_EQ(console.Handle(Get("/console/login")).status, 200);

  common::HttpRequest bearer = Get("/console/api/sessions");
  bearer.authorization = "Bearer secret";
  EXPECT_EQ(console.Handle(bearer).status, 200);
  bearer.authorization = "Bearer secre";
  EXPECT_EQ(console.Handle(bearer).status, 401);
  common::HttpRequest cookie = Get("/console/api/sessions");
  cookie.cookie = "other=1; ttr_console=secret";
  EXPECT_EQ(console.Handle(cookie).status, 200);
}

TEST_F(ConsoleTest, RobotAndServiceTokensDoNotOpenIt) {
  Console console = Make({Grants("op alice operator\nrob robot-1\nfleet gw robots=*\n"
                                 "svc session service\n")});
  for (const std::string token : {"rob", "fleet", "svc"}) {
    common::HttpRequest bearer = Get("/console/api/sessions");
    bearer.authorization = "Bearer " + token;
    EXPECT_EQ(console.Handle(bearer).status, 401) << token;
    common::HttpRequest cookie = Get("/console/");
    cookie.cookie = "ttr_console=" + token;
    EXPECT_EQ(console.Handle(cookie).status, 303) << token;
    common::HttpRequest login = Get("/console/login");
    login.method = "POST";
    login.body = "token=" + token;
    EXPECT_EQ(console.Handle(login).status, 401) << token;
  }
  common::HttpRequest bearer = Get("/console/api/sessions");
  bearer.authorization = "Bearer op";
  EXPECT_EQ(console.Handle(bearer).status, 200);
}

TEST_F(ConsoleTest, TheLoginFormSetsTheCookieOnlyForAnOperatorToken) {
  Console console = Make({Grants("se+cret alice operator\nrobot-token robot-1\n")});
  common::HttpRequest login = Get("/console/login");
  login.method = "POST";
  login.body = "token=se%2Bcret";
  common::HttpResponse ok = console.Handle(login);
  EXPECT_EQ(ok.status, 303);
  EXPECT_THAT(ok.headers, Contains("Set-Cookie: ttr_console=se+cret; Path=/console; HttpOnly; "
                                   "SameSite=Strict"));
  login.body = "token=wrong";
  common::HttpResponse refused = console.Handle(login);
  EXPECT_EQ(refused.status, 401);
  EXPECT_THAT(refused.body, HasSubstr("not an operator token"));
  login.body = "token=robot-token";
  EXPECT_EQ(console.Handle(login).status, 401);
}

}  // namespace
}  // namespace session
