// Process-wide Prometheus metrics: labelled counters and latency histograms, the
// text exposition format (version 0.0.4), a tiny HTTP endpoint serving it, and a
// gRPC server interceptor that counts every RPC by method and status code.
//
//   common::Metrics().Counter("ttr_questions_asked_total", "Questions asked.",
//                             {{"state", "AA"}}).Increment();
//   auto endpoint = common::MetricsEndpoint::Start("127.0.0.1:9464");  // GET /metrics
//
// Servers started by common::GrpcServer get the interceptor and, with
// --metrics_address, the endpoint. Service code bumps the domain counters through
// the helpers at the end of this file. Everything here is thread-safe.
#ifndef TTR_COMMON_METRICS_H_
#define TTR_COMMON_METRICS_H_

#include <atomic>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <grpcpp/support/server_interceptor.h>

#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "absl/time/time.h"

namespace common {

// Label name -> value, rendered in name order.
using MetricLabels = std::map<std::string, std::string>;

// A monotonically increasing count. Thread-safe.
class MetricCounter {
 public:
  void Increment(double by = 1.0);
  double value() const;

 private:
  std::atomic<double> value_{0.0};
};

// Cumulative histogram over fixed upper bounds (seconds for latencies). Thread-safe.
class MetricHistogram {
 public:
  explicit MetricHistogram(std::vector<double> upper_bounds);
  void Observe(double value);
  // Cumulative counts per bound (the last entry is +Inf = total count) and the sum.
  std::vector<uint64_t> CumulativeCounts() const;
  double sum() const;
  const std::vector<double>& upper_bounds() const { return bounds_; }

 private:
  std::vector<double> bounds_;
  mutable absl::Mutex mu_;
  std::vector<uint64_t> counts_ ABSL_GUARDED_BY(mu_);  // Per bucket, bounds_.size() + 1.
  double sum_ ABSL_GUARDED_BY(mu_) = 0.0;
};

// Default latency buckets, seconds: 50 us ... 10 s.
const std::vector<double>& DefaultLatencyBuckets();

// A set of metric families. Returned metric references stay valid for the life of
// the registry. Thread-safe.
class MetricRegistry {
 public:
  // The counter of family `name` with `labels`; `help` is kept from the first call.
  MetricCounter& Counter(const std::string& name, const std::string& help,
                         const MetricLabels& labels = {});
  // The histogram of family `name` with `labels`; the buckets of the first call win.
  MetricHistogram& Histogram(const std::string& name, const std::string& help,
                             const MetricLabels& labels = {},
                             const std::vector<double>& upper_bounds = DefaultLatencyBuckets());
  // Every family in the Prometheus text format, families and series sorted.
  std::string RenderText() const;

 private:
  struct Family {
    std::string help;
    bool is_histogram = false;
    std::map<MetricLabels, std::unique_ptr<MetricCounter>> counters;
    std::map<MetricLabels, std::unique_ptr<MetricHistogram>> histograms;
  };
  mutable absl::Mutex mu_;
  std::map<std::string, Family> families_ ABSL_GUARDED_BY(mu_);
};

// The process-wide registry that the servers and the helpers below use.
MetricRegistry& Metrics();

// Serves GET /metrics (any path, in fact) with `registry`'s text over plain HTTP/1.0
// on a background thread. Stops and joins in the destructor.
class MetricsEndpoint {
 public:
  // Listens on HOST:PORT (port 0 picks a free port). Fails with INVALID_ARGUMENT
  // for a malformed address and UNAVAILABLE when it cannot bind.
  static absl::StatusOr<std::unique_ptr<MetricsEndpoint>> Start(
      const std::string& address, MetricRegistry* registry = &Metrics());
  ~MetricsEndpoint();
  int port() const { return port_; }

 private:
  MetricsEndpoint(int fd, int port, MetricRegistry* registry);
  void Serve();

  int listen_fd_;
  int port_;
  MetricRegistry* registry_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// Interceptor factory recording, for every RPC, ttr_rpc_requests_total{method,code}
// and ttr_rpc_latency_seconds{method,code} (arrival to status sent) in `registry`.
std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>
NewRpcMetricsInterceptorFactory(MetricRegistry* registry = &Metrics());

// Domain counters that the services bump (all in Metrics()):
// ttr_states_decided_total{state="AA"}: a grounding decided an ambiguity state.
void CountStateDecided(const std::string& state);
// ttr_questions_asked_total{state="AA"}: a question was put to a person.
void CountQuestionAsked(const std::string& state);
// ttr_conversations_total{outcome="grounded"|"aborted"|"cancelled"|"expired"}.
void CountConversationEnded(const std::string& outcome);
// ttr_store_errors_total{op="get"|"put"|...}: a session store operation failed.
void CountStoreError(const std::string& op);

// ttr_cache_lookups_total{cache, result="hit"|"miss"} of one named cache; keeps
// its two counters so a lookup costs one atomic add. Construct once per cache:
//   static common::CacheCounters counters("annotation");  counters.Record(hit);
class CacheCounters {
 public:
  explicit CacheCounters(const std::string& cache, MetricRegistry* registry = &Metrics());
  void Record(bool hit) { (hit ? hits_ : misses_)->Increment(); }

 private:
  MetricCounter* hits_;
  MetricCounter* misses_;
};

}  // namespace common

#endif  // TTR_COMMON_METRICS_H_
