// Cost of one Resolve turn inside the session service: validation, the worker
// pool hop, the store round trip (in memory), planning, and the five downstream
// calls through an in-process channel to trivially cheap fake services, with a
// 60-region scene. The client calls over loopback TCP, like a robot. Reports
// p50 / p99 latency (us) and turns/s. The real services' own costs come on top;
// measure those with ttr-load against ttr-stack.
#include <algorithm>
#include <atomic>
#include <map>
#include <mutex>

#include "benchmark/benchmark.h"
#include "tests/session/fake_backends.h"

namespace {

using namespace ttr::v1;  // NOLINT

testing_util::SessionHarness* Harness() {
  static testing_util::SessionHarness* h = [] {
    auto* harness = new testing_util::SessionHarness();
    Task task;
    task.set_type(TASK_TYPE_BRINGING);
    task.add_arguments()->set_role(ROLE_OBJECT);
    task.mutable_arguments(0)->set_text("the red cup");
    harness->language.tasks["bring me the red cup"] = task;
    GroundResponse g;
    g.set_state(AMBIGUITY_STATE_NQ);
    *g.add_candidates() = testing_util::MakeCandidate("red cup", 10);
    g.set_grounded_index(0);
    harness->grounding.scripts["the red cup"] = g;
    return harness;
  }();
  return h;
}

ResolveRequest SixtyRegionInstruct() {
  ResolveRequest r;
  r.mutable_instruct()->set_instruction("bring me the red cup");
  auto* regions = r.mutable_instruct()->mutable_scene()->mutable_regions();
  const char* colours[] = {"red", "blue", "white", "green", "black", "yellow"};
  const char* objects[] = {"cup", "mug", "bottle", "plate", "book", "bowl", "glass", "box", "can", "phone"};
  for (int i = 0; i < 60; ++i) {
    *regions->add_regions() = testing_util::MakeRegion(
        std::string("a ") + colours[i % 6] + " " + objects[i % 10] + " on the table",
        static_cast<float>(10 * i), 20, 40, 50);
  }
  return r;
}

void BM_InstructTurnWith60Regions(benchmark::State& state) {
  testing_util::SessionHarness* h = Harness();
  static std::atomic<int> next_robot{0};
  const std::string robot = "bench-" + std::to_string(next_robot++);
  ResolveRequest request = SixtyRegionInstruct();
  request.set_robot_id(robot);
  std::vector<double> micros;
  micros.reserve(1 << 16);
  int64_t turn = 0;
  for (auto _ : state) {
    request.set_turn(turn);
    ResolveResponse response;
    const absl::Time start = absl::Now();
    grpc::Status s = h->Resolve(request, &response);
    micros.push_back(absl::ToDoubleMicroseconds(absl::Now() - start));
    if (!s.ok()) {
      state.SkipWithError(s.error_message().c_str());
      break;
    }
    turn = response.turn();
  }
  std::sort(micros.begin(), micros.end());
  if (!micros.empty()) {
    state.counters["p50_us"] = benchmark::Counter(micros[micros.size() / 2], benchmark::Counter::kAvgThreads);
    state.counters["p99_us"] = benchmark::Counter(
        micros[std::min(micros.size() - 1, micros.size() * 99 / 100)], benchmark::Counter::kAvgThreads);
  }
  state.counters["turns_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_InstructTurnWith60Regions)->UseRealTime()->Threads(1)->Threads(4)->Threads(8);

}  // namespace

BENCHMARK_MAIN();
