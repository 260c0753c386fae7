// Cost of what the RPC interceptor does per call: find the labelled counter and
// histogram in the registry and record one observation. Run:
//   build/bench/metrics_benchmark
#include <benchmark/benchmark.h>

#include "common/metrics.h"

namespace {

void BM_RecordRpc(benchmark::State& state) {
  common::MetricRegistry registry;
  const common::MetricLabels labels = {{"method", "/ttr.v1.SessionService/Resolve"},
                                       {"code", "OK"}};
  for (auto _ : state) {
    registry.Counter("ttr_rpc_requests_total", "RPCs.", labels).Increment();
    registry.Histogram("ttr_rpc_latency_seconds", "Latency.", labels).Observe(0.0042);
  }
}
BENCHMARK(BM_RecordRpc)->Threads(1)->Threads(2);

void BM_RenderText(benchmark::State& state) {
  common::MetricRegistry registry;
  for (int m = 0; m < 16; ++m) {
    for (const char* code : {"OK", "INVALID_ARGUMENT", "UNAVAILABLE"}) {
      const common::MetricLabels labels = {{"method", "/m" + std::to_string(m)}, {"code", code}};
      registry.Counter("ttr_rpc_requests_total", "RPCs.", labels).Increment();
      registry.Histogram("ttr_rpc_latency_seconds", "Latency.", labels).Observe(0.001);
    }
  }
  for (auto _ : state) benchmark::DoNotOptimize(registry.RenderText());
}
BENCHMARK(BM_RenderText);

}  // namespace

BENCHMARK_MAIN();
