// One cold Resolve (an Instruct whose scene's captions were never seen before)
// against a real ttr-stack started as a child process on a free loopback port,
// over 10 ... 10,000 regions of distinct captions (tests/session/distinct_scene.h).
// Reports wall time per turn, client side (what a robot waits), the server's
// CPU time per turn (all threads, from /proc), errors and questions asked.
//   build/bench/large_scene_benchmark      (TTR_BIN_DIR, default build/bin)
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <sstream>
#include <memory>
#include <string>

#include "benchmark/benchmark.h"
#include "clients/grpc_tools.h"
#include "tests/common/subprocess.h"
#include "tests/session/distinct_scene.h"
#include "ttr/v1/session.grpc.pb.h"

namespace {

// CPU seconds (user + system) the process `pid` has used, from /proc.
double ProcessCpuSeconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Fields after the ")" that ends the command name: state is field 3, utime 14, stime 15.
  std::istringstream rest(stat.substr(stat.rfind(')') + 2));
  std::string field;
  double utime = 0, stime = 0;
  for (int i = 3; i <= 15 && rest >> field; ++i) {
    if (i == 14) utime = std::stod(field);
    if (i == 15) stime = std::stod(field);
  }
  return (utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

struct Stack {
  testing_util::StartedServer server;
  std::unique_ptr<ttr::v1::SessionService::Stub> stub;
  std::string error;
};

std::unique_ptr<Stack> stack_holder;  // Reset at exit: stops the child (SIGKILL by its PID).

Stack& GetStack() {
  static Stack* s = [] {
    stack_holder = std::make_unique<Stack>();
    Stack* s = stack_holder.get();
    auto started = testing_util::StartServer("ttr-stack");
    if (!started.ok()) {
      s->error = std::string(started.status().message());
      return s;
    }
    s->server = std::move(*started);
    auto channel = clients::InsecureChannel(s->server.address());
    if (!clients::WaitUntilServing(*channel, {"ttr.v1.SessionService"}, absl::Seconds(60)).ok()) {
      s->error = "ttr-stack did not become SERVING";
    }
    s->stub = ttr::v1::SessionService::NewStub(channel);
    return s;
  }();
  return *s;
}

void BM_ColdInstructDistinctCaptions(benchmark::State& state) {
  Stack& stack = GetStack();
  if (!stack.error.empty()) {
    state.SkipWithError(stack.error.c_str());
    return;
  }
  const int regions = static_cast<int>(state.range(0));
  static uint64_t seed = 1000;
  int errors = 0, questions = 0;
  const double cpu_before = ProcessCpuSeconds(stack.server.process->pid());
  for (auto _ : state) {
    state.PauseTiming();
    ttr::v1::ResolveRequest request;
    request.set_robot_id("bench-" + std::to_string(seed));
    request.mutable_instruct()->set_instruction("bring me the red cup");
    *request.mutable_instruct()->mutable_scene() = testing_util::DistinctCaptionScene(regions, ++seed);
    ttr::v1::ResolveResponse response;
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
    state.ResumeTiming();
    const grpc::Status status = stack.stub->Resolve(&context, request, &response);
    if (!status.ok()) ++errors;
    if (response.has_question()) ++questions;
  }
  // What the server spent per turn on all its threads (the machine is shared:
  // wall time includes waiting for other processes' work).
  state.counters["server_cpu_ms"] =
      1000 * (ProcessCpuSeconds(stack.server.process->pid()) - cpu_before) /
      static_cast<double>(state.iterations());
  state.counters["errors"] = errors;
  state.counters["questions"] = questions;
}

// Few iterations for the big scenes: a turn there takes hundreds of milliseconds.
// Issue 15's curve: 10, 60, 250, 1,000, 2,500 and 10,000 regions.
BENCHMARK(BM_ColdInstructDistinctCaptions)->Arg(10)->Iterations(30)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ColdInstructDistinctCaptions)->Arg(60)->Iterations(30)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ColdInstructDistinctCaptions)->Arg(250)->Iterations(20)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ColdInstructDistinctCaptions)->Arg(1000)->Iterations(10)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ColdInstructDistinctCaptions)->Arg(2500)->Iterations(5)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ColdInstructDistinctCaptions)->Arg(10000)->Iterations(3)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  stack_holder.reset();
  return 0;
}
