// Large scenes against a real ttr-stack (a child process on a free loopback
// port, stopped by its PID): Resolve with 200, 1,000 and 10,000 regions of
// distinct captions (10,000 is common/validation.h's limit) answers with a
// question or a plan within the session's backend deadline (--session_backend_timeout,
// 5 s), never an internal service's limit or deadline; and four clients sending
// that 10,000-region attack over and over do not hold up another robot's small
// turns, while each attacker gets an answer, RESOURCE_EXHAUSTED "busy ... retry
// after" or its own DEADLINE_EXCEEDED within its deadline.
#include <algorithm>
#include <fstream>
#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "clients/grpc_tools.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/common/subprocess.h"
#include "tests/session/distinct_scene.h"
#include "ttr/v1/session.grpc.pb.h"

namespace {

using namespace ttr::v1;  // NOLINT: test brevity.
using Clock = std::chrono::steady_clock;

double MillisSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// One ttr-stack for the whole suite (loading the models takes seconds).
class LargeSceneTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto started = testing_util::StartServer("ttr-stack", {"--log_level=debug"});
    ASSERT_TRUE(started.ok()) << started.status();
    server_ = new testing_util::StartedServer(std::move(*started));
    channel_ = new std::shared_ptr<grpc::Channel>(clients::InsecureChannel(server_->address()));
    ASSERT_TRUE(clients::WaitUntilServing(**channel_, {"ttr.v1.SessionService"}, absl::Seconds(60)).ok());
  }
  static void TearDownTestSuite() {
    delete channel_;
    delete server_;  // SIGKILL to its PID, then reaped.
  }

  static std::unique_ptr<SessionService::Stub> Stub() {
    // Each client its own channel, as separate robots would have.
    return SessionService::NewStub(clients::InsecureChannel(server_->address()));
  }

  static ResolveRequest Instruct(const std::string& robot, Scene scene) {
    ResolveRequest r;
    r.set_robot_id(robot);
    r.mutable_instruct()->set_instruction("bring me the red cup");
    *r.mutable_instruct()->mutable_scene() = std::move(scene);
    return r;
  }

  static Scene SmallScene() {
    Scene s;
    auto* regions = s.mutable_regions();
    for (const auto& [caption, x] : {std::pair<const char*, float>{"a red cup on the table", 40},
                                     {"a blue cup on the table", 300}}) {
      Region* r = regions->add_regions();
      r->set_caption(caption);
      r->mutable_box()->set_x(x);
      r->mutable_box()->set_y(200);
      r->mutable_box()->set_w(50);
      r->mutable_box()->set_h(60);
      r->set_score(0.9f);
    }
    return s;
  }

  static testing_util::StartedServer* server_;
  static std::shared_ptr<grpc::Channel>* channel_;
};

testing_util::StartedServer* LargeSceneTest::server_ = nullptr;
std::shared_ptr<grpc::Channel>* LargeSceneTest::channel_ = nullptr;

TEST_F(LargeSceneTest, DistinctCaptionScenesGetAQuestionOrAPlanWithinTheBackendDeadline) {
  auto stub = Stub();
  uint64_t seed = 1;
  for (int regions : {200, 1000, 10000}) {
    ResolveResponse response;
    grpc::ClientContext context;
    // Longer than the session's own 5 s backend deadline: that one must not be hit.
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
    const auto start = Clock::now();
    const grpc::Status status = stub->Resolve(
        &context, Instruct("big-" + std::to_string(regions),
                           testing_util::DistinctCaptionScene(regions, seed++)),
        &response);
    const double ms = MillisSince(start);
    ASSERT_TRUE(status.ok()) << regions << " regions: " << status.error_code() << " "
                             << status.error_message();
    EXPECT_TRUE(response.has_question() || response.has_plan()) << regions << " regions";
    EXPECT_LT(ms, 5000) << regions << " regions";
    std::printf("%d distinct captions: %s in %.0f ms\n", regions,
                response.has_question() ? "question" : "plan", ms);
  }
}

TEST_F(LargeSceneTest, SmallTurnsKeepTheirLatencyWhileFourClientsSendTenThousandRegionScenes) {
  constexpr int kAttackers = 4;
  constexpr int kTurnsPerAttacker = 4;
  constexpr int kSmallTurns = 200;
  constexpr auto kAttackDeadline = std::chrono::seconds(5);
  constexpr double kSlackMs = 1000;  // A loaded 2-core machine answers a deadline late.
  // Every attack scene is new to the caches (cold), made before the clock starts.
  std::vector<std::vector<ResolveRequest>> attacks(kAttackers);
  for (int a = 0; a < kAttackers; ++a) {
    for (int t = 0; t < kTurnsPerAttacker; ++t) {
      // A new robot per turn: each is a new task (turn 0) on a cold scene.
      attacks[a].push_back(Instruct(absl::StrCat("attacker-", a, "-", t),
                                    testing_util::DistinctCaptionScene(10000, 100 + a * 10 + t)));
    }
  }
  auto small = Stub();
  // Warm (the small scene's captions are annotated once), then the small turns'
  // latency on this machine right now, without the attack: the bound below is
  // relative to it, so other load on the machine does not fail the test while a
  // small turn queued behind a large one (seconds) still does.
  std::vector<double> quiet_ms;
  for (int i = 0; i < 45; ++i) {
    ResolveResponse r;
    grpc::ClientContext c;
    c.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
    const auto start = Clock::now();
    ASSERT_TRUE(small->Resolve(&c, Instruct("warm-" + std::to_string(i), SmallScene()), &r).ok());
    if (i >= 5) quiet_ms.push_back(MillisSince(start));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::sort(quiet_ms.begin(), quiet_ms.end());
  const double quiet_p90 = quiet_ms[quiet_ms.size() * 9 / 10];
  // 100 ms on a quiet machine; scaled by how many runnable processes share each core
  // (the 1-minute load average, other than this test's) when the machine is busy.
  double load = 0;
  std::ifstream("/proc/loadavg") >> load;
  const double cores = std::max(1u, std::thread::hardware_concurrency());
  const double share = std::max(1.0, load / cores);
  const double bound_ms = std::max(100.0 * share, 20.0 * quiet_p90);

  struct Outcome {
    grpc::StatusCode code;
    std::string message;
    double ms;
  };
  std::vector<std::vector<Outcome>> outcomes(kAttackers);
  std::atomic<bool> small_done{false};
  std::vector<std::thread> attackers;
  for (int a = 0; a < kAttackers; ++a) {
    attackers.emplace_back([&, a] {
      auto stub = Stub();
      for (int t = 0; t < kTurnsPerAttacker && !small_done.load(); ++t) {
        const ResolveRequest& request = attacks[a][t];
        ResolveResponse response;
        grpc::ClientContext context;
        context.set_deadline(std::chrono::system_clock::now() + kAttackDeadline);
        const auto start = Clock::now();
        const grpc::Status s = stub->Resolve(&context, request, &response);
        outcomes[a].push_back({s.error_code(), s.error_message(), MillisSince(start)});
        // A refused attacker retries after the trailer's time, as told.
        if (s.error_code() == grpc::StatusCode::RESOURCE_EXHAUSTED) {
          std::this_thread::sleep_for(std::chrono::milliseconds(500));
        }
      }
    });
  }
  // Small turns of other robots, paced so that they span the attack.
  std::vector<double> small_ms;
  int small_errors = 0;
  std::string first_error;
  for (int i = 0; i < kSmallTurns; ++i) {
    ResolveResponse r;
    grpc::ClientContext c;
    c.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
    const auto start = Clock::now();
    const grpc::Status s = small->Resolve(&c, Instruct("small-" + std::to_string(i), SmallScene()), &r);
    small_ms.push_back(MillisSince(start));
    if (small_ms.back() > 100) std::printf("small turn %d: %.0f ms\n", i, small_ms.back());
    if (!s.ok() && small_errors++ == 0) first_error = s.error_message();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  small_done = true;
  for (std::thread& t : attackers) t.join();

  EXPECT_EQ(small_errors, 0) << first_error;
  std::sort(small_ms.begin(), small_ms.end());
  const double p50 = small_ms[small_ms.size() / 2];
  const double p99 = small_ms[static_cast<size_t>(0.99 * small_ms.size()) - 1];
  std::printf("small turns during the attack: p50 %.1f ms, p99 %.1f ms, max %.1f ms "
              "(before it: p90 %.1f ms; load average %.1f; bound %.0f ms)\n",
              p50, p99, small_ms.back(), quiet_p90, load, bound_ms);
  EXPECT_LT(p99, bound_ms);
  if (p99 >= bound_ms) {  // The server's own timings (debug log), for the slow ones.
    for (absl::string_view line : absl::StrSplit(server_->process->Output(), '\n')) {
      if (absl::StrContains(line, "took")) std::printf("%s\n", std::string(line).c_str());
    }
  }
  int answered = 0, busy = 0, late = 0;
  for (int a = 0; a < kAttackers; ++a) {
    for (const Outcome& o : outcomes[a]) {
      std::printf("attacker %d: %d %.0f ms %s\n", a, static_cast<int>(o.code), o.ms,
                  o.message.substr(0, 100).c_str());
      EXPECT_LT(o.ms, std::chrono::milliseconds(kAttackDeadline).count() + kSlackMs);
      switch (o.code) {
        case grpc::StatusCode::OK: ++answered; break;
        case grpc::StatusCode::RESOURCE_EXHAUSTED:
          ++busy;
          EXPECT_THAT(o.message, ::testing::HasSubstr("busy")) << o.message;
          break;
        case grpc::StatusCode::DEADLINE_EXCEEDED: ++late; break;
        default: ADD_FAILURE() << "attacker " << a << ": " << o.code << " " << o.message;
      }
    }
  }
  std::printf("attack turns: %d answered, %d busy, %d past their deadline\n", answered, busy, late);
}

}  // namespace
