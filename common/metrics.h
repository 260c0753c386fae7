// Prometheus metrics through prometheus-cpp: a registry of labelled counters and
// histograms, the HTTP endpoint serving them at /metrics (civetweb, the server
// prometheus-cpp itself uses) that other pages can join, a gRPC server
// interceptor counting every RPC, and the domain counters the services bump.
//
//   common::MetricRegistry metrics;                       // owned by main, injected
//   metrics.Counter("ttr_questions_asked_total", "Questions asked.",
//                   {{"state", "AA"}}).Increment();
//   auto endpoint = common::MetricsEndpoint::Start("127.0.0.1:9464", &metrics);
//
// There is no process-wide registry: main builds one and passes it to
// common::GrpcServer (ServerOptions::metrics_registry) and to the services. The
// domain helpers take a possibly-null registry (null: counted nowhere), so library
// code and tests that do not care pass nothing. Everything here is thread-safe.
#ifndef TTR_COMMON_METRICS_H_
#define TTR_COMMON_METRICS_H_

#include <functional>
#include <list>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <grpcpp/support/server_interceptor.h>
#include <prometheus/counter.h>
#include <prometheus/histogram.h>
#include <prometheus/registry.h>

#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"

struct mg_context;
struct mg_connection;

namespace common {

// Label name -> value.
using MetricLabels = std::map<std::string, std::string>;
using MetricCounter = prometheus::Counter;
using MetricHistogram = prometheus::Histogram;

// Latency buckets, seconds: 50 us ... 10 s (RPCs).
std::vector<double> DefaultLatencyBuckets();
// Turn latency buckets, seconds: 1 ms ... 30 s (a turn calls up to four services).
std::vector<double> TurnLatencyBuckets();

// A set of metric families over a prometheus::Registry. Returned references stay
// valid for the life of the registry. Names and label names must be valid
// Prometheus identifiers (they are constants in this code base). Thread-safe.
class MetricRegistry {
 public:
  MetricRegistry();

  // The counter of family `name` with `labels`; `help` is kept from the first call.
  MetricCounter& Counter(const std::string& name, const std::string& help,
                         const MetricLabels& labels = {});
  // The histogram of family `name` with `labels`; the buckets of the first call win.
  MetricHistogram& Histogram(const std::string& name, const std::string& help,
                             const MetricLabels& labels = {},
                             const std::vector<double>& upper_bounds = DefaultLatencyBuckets());
  // Every family in the Prometheus text format (prometheus-cpp's TextSerializer).
  std::string RenderText() const;
  const std::shared_ptr<prometheus::Registry>& registry() const { return registry_; }

 private:
  std::shared_ptr<prometheus::Registry> registry_;
  mutable absl::Mutex mu_;
  // Family lookups by name (prometheus::Registry::Add scans a vector).
  std::map<std::string, prometheus::Family<prometheus::Counter>*> counters_ ABSL_GUARDED_BY(mu_);
  std::map<std::string, prometheus::Family<prometheus::Histogram>*> histograms_
      ABSL_GUARDED_BY(mu_);
};

// One HTTP request as a handler of MetricsEndpoint sees it.
struct HttpRequest {
  std::string method;         // "GET", "POST", ...
  std::string path;           // Decoded path, e.g. "/console/api/sessions".
  std::string query;          // Raw query string without '?'.
  std::string authorization;  // The Authorization header, "" when absent.
  std::string cookie;         // The Cookie header, "" when absent.
  std::string body;           // At most 64 KiB are read.
};

struct HttpResponse {
  int status = 200;
  std::string content_type = "text/plain; charset=utf-8";
  std::string body;
  // Extra header lines without CRLF, e.g. "Set-Cookie: a=b".
  std::vector<std::string> headers;
};

using HttpHandler = std::function<HttpResponse(const HttpRequest&)>;

// Serves GET /metrics with a registry's text over HTTP/1.1 (civetweb, 4 threads),
// and any handler added with Handle(). Stops in the destructor.
class MetricsEndpoint {
 public:
  // Listens on HOST:PORT (IPv4 host; port 0 picks a free port). Fails with
  // INVALID_ARGUMENT for a malformed address and UNAVAILABLE when it cannot bind.
  // `registry` is not owned and must outlive the endpoint.
  static absl::StatusOr<std::unique_ptr<MetricsEndpoint>> Start(const std::string& address,
                                                                MetricRegistry* registry);
  ~MetricsEndpoint();
  int port() const { return port_; }
  // Serves every path under `prefix` (e.g. "/console") with `handler`, called on
  // the endpoint's threads. What `handler` uses must outlive the endpoint.
  void Handle(const std::string& prefix, HttpHandler handler);

 private:
  MetricsEndpoint() = default;
  static int Dispatch(mg_connection* connection, void* handler);

  mg_context* context_ = nullptr;
  int port_ = 0;
  absl::Mutex mu_;
  std::list<HttpHandler> handlers_ ABSL_GUARDED_BY(mu_);  // Stable addresses for civetweb.
};

// Interceptor factory recording, for every RPC, ttr_rpc_requests_total{method,code}
// and ttr_rpc_latency_seconds{method,code} (arrival to status sent) in `registry`
// (not owned, must outlive the server).
std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>
NewRpcMetricsInterceptorFactory(MetricRegistry* registry);

// The same two metrics for one method's calls that reach its handler without
// gRPC (ttr-stack's direct backends), so the stack's dashboards read as before.
// The OK pair is looked up once; a null registry counts nothing. Thread-safe.
class RpcCounters {
 public:
  RpcCounters(MetricRegistry* registry, std::string method);
  void Record(int code, double seconds);  // `code`: the canonical status code.

 private:
  MetricRegistry* const registry_;
  const std::string method_;
  MetricCounter* ok_ = nullptr;
  MetricHistogram* ok_latency_ = nullptr;
};

// Domain counters that the services bump in `registry`; a null registry counts nothing.
// ttr_states_decided_total{state="AA"}: a grounding decided an ambiguity state.
void CountStateDecided(MetricRegistry* registry, const std::string& state);
// ttr_questions_asked_total{state="AA"}: a question was put to a person.
void CountQuestionAsked(MetricRegistry* registry, const std::string& state);
// ttr_conversations_total{outcome="grounded"|"aborted"|"cancelled"|"expired"}.
void CountConversationEnded(MetricRegistry* registry, const std::string& outcome);
// ttr_store_errors_total{op="get"|"put"|...}: a session store operation failed.
void CountStoreError(MetricRegistry* registry, const std::string& op);
// ttr_turn_latency_seconds{kind="instruct"|...}: one Resolve turn, start to response.
void ObserveTurnLatency(MetricRegistry* registry, const std::string& kind, double seconds);

// ttr_cache_lookups_total{cache, result="hit"|"miss"} of one named cache; keeps
// its two counters so a lookup costs one atomic add. Construct once per cache
// (a member of the object owning the cache). A null registry counts nothing.
class CacheCounters {
 public:
  explicit CacheCounters(const std::string& cache, MetricRegistry* registry);
  void Record(bool hit) {
    MetricCounter* counter = hit ? hits_ : misses_;
    if (counter != nullptr) counter->Increment();
  }

 private:
  MetricCounter* hits_ = nullptr;
  MetricCounter* misses_ = nullptr;
};

}  // namespace common

#endif  // TTR_COMMON_METRICS_H_
