// The Redis session store against a real redis-server started on a free
// loopback port: atomic compare-and-set, paging, a session surviving a
// session-server restart, two session servers continuing each other's
// conversation, and Redis going down (UNAVAILABLE, nothing lost) and coming back.
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "services/session/redis_session_store.h"
#include "tests/common/subprocess.h"
#include "tests/session/fake_backends.h"

namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing_util::MakeCandidate;
using testing_util::MakeRegion;
using testing_util::Meaning;
using testing_util::SessionHarness;
using testing_util::Subprocess;
using namespace ttr::v1;  // NOLINT

int FreePort() {
  int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr));
  socklen_t len = sizeof(addr);
  getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  close(fd);
  return ntohs(addr.sin_port);
}

// A redis-server child with an append-only file in a temporary directory, so a
// restart on the same port and directory finds its data again.
class RedisServer {
 public:
  RedisServer() : port_(FreePort()) {
    char dir[] = "/tmp/ttr-redis-XXXXXX";
    dir_ = mkdtemp(dir);
  }
  ~RedisServer() {
    Stop();
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  absl::Status Start() {
    auto p = Subprocess::Spawn({"/usr/bin/redis-server", "--port", std::to_string(port_), "--bind",
                                "127.0.0.1", "--save", "", "--appendonly", "yes", "--appendfsync",
                                "always", "--dir", dir_, "--daemonize", "no"});
    if (!p.ok()) return p.status();
    process_ = std::move(*p);
    return process_->WaitForOutput("(Ready to accept connections)", absl::Seconds(20)).status();
  }
  void Stop() {
    if (!process_) return;
    process_->Signal(SIGTERM);
    (void)process_->WaitForExit(absl::Seconds(20));
    process_.reset();
  }
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }

 private:
  int port_;
  std::string dir_;
  std::unique_ptr<Subprocess> process_;
};

session::SessionStoreOptions RedisOptions(const RedisServer& redis) {
  session::SessionStoreOptions o;
  o.backend = "redis";
  o.redis_address = redis.address();
  o.redis_timeout = absl::Milliseconds(500);
  o.redis_key_prefix = "test:session:";
  return o;
}

std::unique_ptr<session::SessionStore> RedisStore(const RedisServer& redis) {
  auto store = session::NewSessionStore(RedisOptions(redis), common::RealClock::Get());
  EXPECT_TRUE(store.ok()) << store.status();
  return std::move(*store);
}

StoredSession Session(const std::string& robot, int64_t turn) {
  StoredSession s;
  s.set_robot_id(robot);
  s.set_turn(turn);
  s.set_instruction("bring me the cup");
  return s;
}

class RedisSessionTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(redis_.Start().ok()); }

  // A session server on the shared Redis with scripted fakes: "bring me the cup"
  // finds two cups (AA); "the left one" selects the first.
  std::unique_ptr<SessionHarness> SessionServer() {
    auto h = std::make_unique<SessionHarness>(session::SessionServiceOptions{}, RedisStore(redis_));
    EXPECT_TRUE(h->start_status.ok()) << h->start_status;
    Task task;
    task.set_type(TASK_TYPE_BRINGING);
    task.add_arguments()->set_role(ROLE_OBJECT);
    task.mutable_arguments(0)->set_text("the cup");
    h->language.tasks["bring me the cup"] = task;
    GroundResponse g;
    g.set_state(AMBIGUITY_STATE_AA);
    *g.add_candidates() = MakeCandidate("red cup", 10);
    *g.add_candidates() = MakeCandidate("blue cup", 300);
    g.set_grounded_index(-1);
    h->grounding.scripts["the cup"] = g;
    h->dialogue.meanings["the left one"] = Meaning(ANSWER_ACT_SELECT, 0);
    return h;
  }
  static ResolveRequest Instruct() {
    ResolveRequest r;
    r.set_robot_id("r7");
    r.mutable_instruct()->set_instruction("bring me the cup");
    auto* regions = r.mutable_instruct()->mutable_scene()->mutable_regions();
    *regions->add_regions() = MakeRegion("a red cup", 10, 10, 40, 50);
    *regions->add_regions() = MakeRegion("a blue cup", 300, 10, 40, 50);
    return r;
  }
  static ResolveRequest Answer(int64_t turn) {
    ResolveRequest r;
    r.set_robot_id("r7");
    r.set_turn(turn);
    r.mutable_answer()->set_text("the left one");
    return r;
  }

  RedisServer redis_;
};

TEST_F(RedisSessionTest, CompareAndSetWritesOnlyOnTheExpectedTurn) {
  auto store = RedisStore(redis_);
  EXPECT_FALSE(*store->CompareAndSet("r1", 1, Session("r1", 2)));
  EXPECT_TRUE(*store->CompareAndSet("r1", 0, Session("r1", 1)));
  EXPECT_FALSE(*store->CompareAndSet("r1", 0, Session("r1", 1)));
  EXPECT_TRUE(*store->CompareAndSet("r1", 1, Session("r1", 2)));
  auto got = store->Get("r1");
  ASSERT_TRUE(got.ok() && got->has_value()) << got.status();
  EXPECT_EQ((*got)->turn(), 2);
  EXPECT_EQ((*got)->instruction(), "bring me the cup");
  EXPECT_FALSE(store->Get("nobody")->has_value());
  EXPECT_TRUE(*store->Delete("r1"));
  EXPECT_FALSE(*store->Delete("r1"));
}

TEST_F(RedisSessionTest, ConcurrentWritersOfOneTurnHaveExactlyOneWinner) {
  auto a = RedisStore(redis_);
  auto b = RedisStore(redis_);
  ASSERT_TRUE(*a->CompareAndSet("r1", 0, Session("r1", 1)));
  std::atomic<int> wins{0};
  std::vector<std::thread> threads;
  for (int i = 0; i < 8; ++i) {
    threads.emplace_back([&, i] {
      if (*(i % 2 ? a : b)->CompareAndSet("r1", 1, Session("r1", 2))) ++wins;
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(wins.load(), 1);
}

TEST_F(RedisSessionTest, ListPagesThroughEverySession) {
  auto store = RedisStore(redis_);
  for (int i = 0; i < 25; ++i) {
    ASSERT_TRUE(*store->CompareAndSet("r" + std::to_string(i), 0, Session("r" + std::to_string(i), 1)));
  }
  std::set<std::string> seen;
  std::string token;
  int pages = 0;
  do {
    auto page = store->List(10, token);
    ASSERT_TRUE(page.ok()) << page.status();
    for (const auto& s : page->sessions) seen.insert(s.robot_id());
    token = page->next_page_token;
  } while (!token.empty() && ++pages < 100);
  EXPECT_EQ(seen.size(), 25u);
  EXPECT_EQ(store->List(10, "not-a-cursor").status().code(), absl::StatusCode::kInvalidArgument);
}

TEST_F(RedisSessionTest, ASessionSurvivesASessionServerRestart) {
  ResolveResponse q;
  {
    auto first = SessionServer();
    ASSERT_TRUE(first->Resolve(Instruct(), &q).ok());
    ASSERT_EQ(q.session_state(), SESSION_STATE_AWAITING_ANSWER);
  }  // The session server stops.
  auto second = SessionServer();
  ResolveResponse r;
  grpc::Status s = second->Resolve(Answer(q.turn()), &r);
  ASSERT_TRUE(s.ok()) << s.error_message();
  EXPECT_EQ(r.session_id(), q.session_id());
  EXPECT_EQ(r.turn(), 2);
  EXPECT_EQ(r.session_state(), SESSION_STATE_GROUNDED);
  EXPECT_EQ(r.plan().actions(0).arguments(0).object().caption(), "red cup");
}

TEST_F(RedisSessionTest, TwoSessionServersContinueEachOthersConversationsWithoutDoubleApplying) {
  auto a = SessionServer();
  auto b = SessionServer();
  ResolveResponse q;
  ASSERT_TRUE(a->Resolve(Instruct(), &q).ok());
  // The robot's retry of the first turn lands on the other server: same response.
  ResolveResponse q_again;
  ASSERT_TRUE(b->Resolve(Instruct(), &q_again).ok());
  EXPECT_EQ(q_again.SerializeAsString(), q.SerializeAsString());
  EXPECT_EQ(b->grounding.calls, 0);
  ResolveResponse r;
  ASSERT_TRUE(b->Resolve(Answer(q.turn()), &r).ok());
  EXPECT_EQ(r.session_state(), SESSION_STATE_GROUNDED);
  ResolveResponse r_again;
  ASSERT_TRUE(a->Resolve(Answer(q.turn()), &r_again).ok());
  EXPECT_EQ(r_again.SerializeAsString(), r.SerializeAsString());
  EXPECT_EQ(a->dialogue.interpret_calls, 0);
  EXPECT_EQ(b->dialogue.interpret_calls, 1);
  // A stale turn on either server is rejected.
  ResolveRequest stale = Answer(q.turn());
  stale.mutable_answer()->set_text("the right one");
  ResolveResponse unused;
  EXPECT_EQ(a->Resolve(stale, &unused).error_code(), grpc::StatusCode::FAILED_PRECONDITION);
}

TEST_F(RedisSessionTest, PingFollowsRedisDownAndBack) {
  auto store = RedisStore(redis_);
  EXPECT_TRUE(store->Ping().ok());
  redis_.Stop();
  const absl::Status down = store->Ping();
  EXPECT_EQ(down.code(), absl::StatusCode::kUnavailable);
  EXPECT_THAT(std::string(down.message()), HasSubstr("session store: redis"));
  EXPECT_THAT(std::string(down.message()), Not(HasSubstr(redis_.address())));
  ASSERT_TRUE(redis_.Start().ok());
  EXPECT_TRUE(store->Ping().ok()) << store->Ping();
}

TEST_F(RedisSessionTest, RedisDownGivesUnavailableAndTheSessionIsIntactWhenItIsBack) {
  auto server = SessionServer();
  ResolveResponse q;
  ASSERT_TRUE(server->Resolve(Instruct(), &q).ok());
  redis_.Stop();
  ResolveResponse r;
  grpc::Status down = server->Resolve(Answer(q.turn()), &r);
  EXPECT_EQ(down.error_code(), grpc::StatusCode::UNAVAILABLE);
  EXPECT_THAT(down.error_message(), HasSubstr("session store: redis"));
  EXPECT_THAT(down.error_message(), Not(HasSubstr(redis_.address())));  // Never the address.
  ASSERT_TRUE(redis_.Start().ok());
  grpc::Status up = server->Resolve(Answer(q.turn()), &r);
  ASSERT_TRUE(up.ok()) << up.error_message();
  EXPECT_EQ(r.session_id(), q.session_id());
  EXPECT_EQ(r.turn(), 2);
  EXPECT_EQ(r.session_state(), SESSION_STATE_GROUNDED);
  grpc::ClientContext c;
  GetSessionRequest get;
  get.set_robot_id("r7");
  SessionInfo info;
  ASSERT_TRUE(server->stub->GetSession(&c, get, &info).ok());
  EXPECT_EQ(info.history_size(), 2);
}

}  // namespace
