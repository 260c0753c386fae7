// Bounded work in the session service: large turns (an image, or many regions)
// are limited so small turns always find a worker, a full limit answers
// RESOURCE_EXHAUSTED "busy ... retry after" at once, a turn stops at its
// deadline, and the memory store refuses a session past its caps. The fake
// language service holds large Annotate calls, so nothing here depends on timing.
#include <future>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "absl/flags/declare.h"
#include "absl/flags/flag.h"
#include "services/session/service_factory.h"
#include "tests/session/fake_backends.h"

ABSL_DECLARE_FLAG(int, session_inline_turns);

namespace {

using ::testing::HasSubstr;
using namespace ttr::v1;  // NOLINT: test brevity.
using testing_util::MakeRegion;
using testing_util::SessionHarness;

constexpr char kBring[] = "bring me the cup";

ResolveRequest Instruct(const std::string& robot, int regions) {
  ResolveRequest r;
  r.set_robot_id(robot);
  r.mutable_instruct()->set_instruction(kBring);
  auto* scene = r.mutable_instruct()->mutable_scene()->mutable_regions();
  for (int i = 0; i < regions; ++i) {
    *scene->add_regions() = MakeRegion("a cup number " + std::to_string(i), 10, 10, 40, 50);
  }
  return r;
}

session::SessionServiceOptions Options() {
  session::SessionServiceOptions o;
  o.worker_threads = 4;
  o.max_large_turns = 1;
  o.large_turn_regions = 100;
  return o;
}

class BoundedWorkTest : public ::testing::Test {
 protected:
  BoundedWorkTest() : h_(Options()) {}
  void SetUp() override {
    ASSERT_TRUE(h_.start_status.ok()) << h_.start_status;
    Task task;
    task.set_type(TASK_TYPE_BRINGING);
    task.add_arguments()->set_role(ROLE_OBJECT);
    task.mutable_arguments(0)->set_text("the cup");
    h_.language.tasks[kBring] = task;
    // Large scenes' Annotate calls wait for us (a 200-region scene's captions go
    // out in two calls of 100).
    h_.language.hold_phrases_over = 50;
  }
  grpc::Status Resolve(const ResolveRequest& request, absl::Duration deadline,
                       std::multimap<std::string, std::string>* trailers = nullptr) {
    grpc::ClientContext c;
    c.set_deadline(absl::ToChronoTime(absl::Now() + deadline));
    ResolveResponse response;
    grpc::Status s = h_.stub->Resolve(&c, request, &response);
    if (trailers != nullptr) {
      for (const auto& [k, v] : c.GetServerTrailingMetadata()) {
        trailers->emplace(std::string(k.data(), k.size()), std::string(v.data(), v.size()));
      }
    }
    return s;
  }
  // Waits (at most 20 s) until the fake holds `n` Annotate calls.
  bool WaitForHeld(int n) {
    const absl::Time until = absl::Now() + absl::Seconds(20);
    while (h_.language.held_calls() < n) {
      if (absl::Now() > until) return false;
      absl::SleepFor(absl::Milliseconds(5));
    }
    return true;
  }

  SessionHarness h_;
};

TEST_F(BoundedWorkTest, SmallTurnsCompleteWhileALargeTurnIsInFlightAndMoreLargeOnesAreRefused) {
  auto large = std::async(std::launch::async,
                          [&] { return Resolve(Instruct("big-1", 200), absl::Seconds(30)); });
  ASSERT_TRUE(WaitForHeld(2));

  std::multimap<std::string, std::string> trailers;
  const grpc::Status refused = Resolve(Instruct("big-2", 200), absl::Seconds(30), &trailers);
  EXPECT_EQ(refused.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_EQ(refused.error_message(),
            "session service: busy: 1 large turns (an image, or more than 100 regions) are "
            "already running; retry after 500 ms");
  auto retry = trailers.find("retry-after-ms");
  ASSERT_NE(retry, trailers.end());
  EXPECT_EQ(retry->second, "500");

  for (int i = 0; i < 5; ++i) {  // Small turns of other robots go through meanwhile.
    const grpc::Status small = Resolve(Instruct("small-" + std::to_string(i), 2), absl::Seconds(30));
    EXPECT_TRUE(small.ok()) << small.error_message();
  }
  EXPECT_EQ(h_.language.held_calls(), 2);
  h_.language.ReleaseHeld();
  const grpc::Status done = large.get();
  EXPECT_TRUE(done.ok()) << done.error_message();
  EXPECT_TRUE(Resolve(Instruct("big-2", 200), absl::Seconds(30)).ok());
}

TEST_F(BoundedWorkTest, ATurnStopsAtItsDeadlineAndFreesItsLargeTurnSlot) {
  auto pending = std::async(std::launch::async, [&] {
    return Resolve(Instruct("big-1", 200), absl::Milliseconds(300));
  });
  // The turn is waiting in Annotate (held by the fake) when its deadline passes.
  const bool held = WaitForHeld(1);
  const grpc::Status late = pending.get();
  ASSERT_TRUE(held) << "the large turn never reached Annotate: " << late.error_message();
  EXPECT_EQ(late.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED) << late.error_message();
  // The worker gave up at the deadline: the slot is free for the next large turn.
  // (The client may see its deadline a moment before the server's worker does.)
  h_.language.ReleaseHeld();
  grpc::Status next;
  for (int i = 0; i < 200; ++i) {
    next = Resolve(Instruct("big-2", 200), absl::Seconds(30));
    if (next.error_code() != grpc::StatusCode::RESOURCE_EXHAUSTED) break;
    absl::SleepFor(absl::Milliseconds(50));
  }
  EXPECT_TRUE(next.ok()) << next.error_message();
  // The late turn was applied whole or not at all. Usually nothing was stored (the
  // worker stopped at the deadline; the resolver also refuses to store after it), but a
  // turn stored just before the deadline can reach the client after it, so a robot that
  // saw DEADLINE_EXCEEDED asks GetSession (its turn number) before it retries.
  grpc::ClientContext c;
  GetSessionRequest get;
  get.set_robot_id("big-1");
  SessionInfo info;
  const grpc::Status got = h_.stub->GetSession(&c, get, &info);
  if (got.ok()) {
    EXPECT_EQ(info.turn(), 1) << info.DebugString();
  } else {
    EXPECT_EQ(got.error_code(), grpc::StatusCode::NOT_FOUND) << got.error_message();
  }
}

TEST_F(BoundedWorkTest, AQuestionOffersTheBest64CandidatesNeverTheDialogueLimitError) {
  GroundResponse g;
  g.set_state(AMBIGUITY_STATE_AOA);
  g.set_grounded_index(-1);
  for (int i = 0; i < 188; ++i) *g.add_candidates() = testing_util::MakeCandidate("cup", 10.0f + i);
  h_.grounding.scripts["the cup"] = g;
  grpc::ClientContext c;
  c.set_deadline(absl::ToChronoTime(absl::Now() + absl::Seconds(30)));
  ResolveResponse response;
  const grpc::Status s = h_.stub->Resolve(&c, Instruct("r1", 2), &response);
  ASSERT_TRUE(s.ok()) << s.error_message();
  ASSERT_EQ(response.candidates_size(), 64);
  EXPECT_EQ(response.candidates(63).box().x(), 10.0f + 63);  // The first (best) 64.
}

TEST(SessionCapsTest, TheMemoryStoreRefusesANewRobotPastItsSessionCap) {
  session::SessionStoreOptions store_options;
  store_options.max_sessions = 2;
  testing_util::FakeClock clock;
  auto store = session::NewSessionStore(store_options, &clock);
  ASSERT_TRUE(store.ok());
  SessionHarness h(session::SessionServiceOptions{}, std::move(*store));
  ASSERT_TRUE(h.start_status.ok());
  ResolveResponse r;
  EXPECT_TRUE(h.Resolve(Instruct("r1", 2), &r).ok());
  EXPECT_TRUE(h.Resolve(Instruct("r2", 2), &r).ok());
  const grpc::Status full = h.Resolve(Instruct("r3", 2), &r);
  EXPECT_EQ(full.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_THAT(full.error_message(), HasSubstr("2 live sessions, the limit (--session_max_sessions)"));
  // Live robots keep going; ending one makes room.
  ResolveRequest again = Instruct("r1", 2);
  again.set_turn(1);
  EXPECT_TRUE(h.Resolve(again, &r).ok());
  grpc::ClientContext c;
  EndSessionRequest end;
  end.set_robot_id("r2");
  EndSessionResponse ended;
  ASSERT_TRUE(h.stub->EndSession(&c, end, &ended).ok());
  EXPECT_TRUE(h.Resolve(Instruct("r3", 2), &r).ok());
}

TEST(SessionCapsTest, TheMemoryStoreRefusesAWritePastItsByteCap) {
  session::SessionStoreOptions store_options;
  store_options.max_bytes = 1 << 20;
  testing_util::FakeClock clock;
  auto store = session::NewSessionStore(store_options, &clock);
  ASSERT_TRUE(store.ok());
  ttr::v1::StoredSession s;
  s.set_robot_id("r1");
  s.set_turn(1);
  s.set_instruction(std::string(600 << 10, 'x'));
  EXPECT_TRUE((*store)->CompareAndSet("r1", 0, s).value());
  s.set_robot_id("r2");
  auto over = (*store)->CompareAndSet("r2", 0, s);
  EXPECT_EQ(over.status().code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(std::string(over.status().message()), HasSubstr("--session_max_store_bytes"));
  ASSERT_TRUE((*store)->Delete("r1").value());
  EXPECT_TRUE((*store)->CompareAndSet("r2", 0, s).value());
}

TEST(SessionFlagsTest, InlineTurnsOutsideItsRangeIsRefusedNamingTheFlagAndTheRange) {
  for (int bad : {-1, 65}) {
    absl::SetFlag(&FLAGS_session_inline_turns, bad);
    auto service = session::NewServiceFromFlags(nullptr);
    EXPECT_EQ(service.status().code(), absl::StatusCode::kInvalidArgument) << bad;
    EXPECT_THAT(std::string(service.status().message()),
                HasSubstr("session_inline_turns: must be in [0, 64] (got " + std::to_string(bad)));
  }
  absl::SetFlag(&FLAGS_session_inline_turns, 0);
  EXPECT_TRUE(session::NewServiceFromFlags(nullptr).ok());
  absl::SetFlag(&FLAGS_session_inline_turns, 1);
}

}  // namespace
