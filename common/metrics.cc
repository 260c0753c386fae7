#include "common/metrics.h"

#include <arpa/inet.h>

#include <tuple>
#include <utility>

#include <civetweb.h>
#include <prometheus/text_serializer.h>

#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"

namespace common {
namespace {

constexpr size_t kMaxBodyBytes = 64 << 10;

const char* StatusText(int status) {
  switch (status) {
    case 200: return "OK";
    case 303: return "See Other";
    case 400: return "Bad Request";
    case 401: return "Unauthorized";
    case 403: return "Forbidden";
    case 404: return "Not Found";
    case 405: return "Method Not Allowed";
    case 503: return "Service Unavailable";
    default: return status < 400 ? "OK" : "Error";
  }
}

std::string CodeName(grpc::StatusCode code) {
  static constexpr const char* kNames[] = {
      "OK",        "CANCELLED",         "UNKNOWN",         "INVALID_ARGUMENT",
      "DEADLINE_EXCEEDED", "NOT_FOUND", "ALREADY_EXISTS", "PERMISSION_DENIED",
      "RESOURCE_EXHAUSTED", "FAILED_PRECONDITION", "ABORTED", "OUT_OF_RANGE",
      "UNIMPLEMENTED", "INTERNAL", "UNAVAILABLE", "DATA_LOSS", "UNAUTHENTICATED"};
  const int i = static_cast<int>(code);
  return i >= 0 && i < 17 ? kNames[i] : absl::StrCat(i);
}

// The two metrics of one method and code (the literal names: the dashboard test
// reads them from this file).
std::pair<MetricCounter*, MetricHistogram*> RpcMetrics(MetricRegistry* registry,
                                                      const MetricLabels& labels) {
  return {&registry->Counter("ttr_rpc_requests_total", "RPCs finished, by method and status code.",
                             labels),
          &registry->Histogram("ttr_rpc_latency_seconds",
                               "RPC latency from arrival to status, by method and status code.",
                               labels)};
}

void RecordRpc(MetricRegistry* registry, const std::string& method, int code, double seconds) {
  const auto [requests, latency] = RpcMetrics(
      registry, {{"method", method}, {"code", CodeName(static_cast<grpc::StatusCode>(code))}});
  requests->Increment();
  latency->Observe(seconds);
}

class RpcMetricsInterceptor : public grpc::experimental::Interceptor {
 public:
  RpcMetricsInterceptor(MetricRegistry* registry, std::string method)
      : registry_(registry), method_(std::move(method)), start_(absl::Now()) {}

  void Intercept(grpc::experimental::InterceptorBatchMethods* methods) override {
    if (methods->QueryInterceptionHookPoint(
            grpc::experimental::InterceptionHookPoints::PRE_SEND_STATUS)) {
      RecordRpc(registry_, method_, methods->GetSendStatus().error_code(),
                absl::ToDoubleSeconds(absl::Now() - start_));
    }
    methods->Proceed();
  }

 private:
  MetricRegistry* registry_;
  std::string method_;
  absl::Time start_;
};

class RpcMetricsInterceptorFactory
    : public grpc::experimental::ServerInterceptorFactoryInterface {
 public:
  explicit RpcMetricsInterceptorFactory(MetricRegistry* registry) : registry_(registry) {}
  grpc::experimental::Interceptor* CreateServerInterceptor(
      grpc::experimental::ServerRpcInfo* info) override {
    return new RpcMetricsInterceptor(registry_, info->method() ? info->method() : "unknown");
  }

 private:
  MetricRegistry* registry_;
};

// Silences civetweb's own stderr logging (bind failures come back as a status).
int QuietLog(const mg_connection*, const char*) { return 1; }

}  // namespace

std::vector<double> DefaultLatencyBuckets() {
  return {0.00005, 0.0001, 0.00025, 0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025,
          0.05,    0.1,    0.25,    0.5,    1.0,   2.5,    5.0,   10.0};
}

std::vector<double> TurnLatencyBuckets() {
  return {0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0, 30.0};
}

MetricRegistry::MetricRegistry() : registry_(std::make_shared<prometheus::Registry>()) {}

MetricCounter& MetricRegistry::Counter(const std::string& name, const std::string& help,
                                       const MetricLabels& labels) {
  absl::MutexLock lock(&mu_);
  auto& family = counters_[name];
  if (family == nullptr) {
    family = &prometheus::BuildCounter().Name(name).Help(help).Register(*registry_);
  }
  return family->Add(labels);
}

MetricHistogram& MetricRegistry::Histogram(const std::string& name, const std::string& help,
                                           const MetricLabels& labels,
                                           const std::vector<double>& upper_bounds) {
  absl::MutexLock lock(&mu_);
  auto& family = histograms_[name];
  if (family == nullptr) {
    family = &prometheus::BuildHistogram().Name(name).Help(help).Register(*registry_);
  }
  return family->Add(labels, upper_bounds);
}

std::string MetricRegistry::RenderText() const {
  return prometheus::TextSerializer().Serialize(registry_->Collect());
}

absl::StatusOr<std::unique_ptr<MetricsEndpoint>> MetricsEndpoint::Start(
    const std::string& address, MetricRegistry* registry) {
  const size_t colon = address.rfind(':');
  int port = 0;
  if (colon == std::string::npos || !absl::SimpleAtoi(address.substr(colon + 1), &port) ||
      port < 0 || port > 65535) {
    return absl::InvalidArgumentError(
        absl::StrCat("--metrics_address: '", address, "' is not HOST:PORT (port 0-65535)"));
  }
  std::string host = address.substr(0, colon);
  if (host.empty() || host == "*" || host == "[::]") host = "0.0.0.0";
  if (host == "localhost") host = "127.0.0.1";
  in_addr parsed{};
  if (inet_pton(AF_INET, host.c_str(), &parsed) != 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("--metrics_address: host '", host, "' is not an IPv4 address"));
  }
  const std::string listening = absl::StrCat(host, ":", port);
  const char* options[] = {"listening_ports", listening.c_str(), "num_threads", "4",
                           "request_timeout_ms", "10000", nullptr};
  mg_callbacks callbacks{};
  callbacks.log_message = QuietLog;
  std::unique_ptr<MetricsEndpoint> endpoint(new MetricsEndpoint());
  endpoint->context_ = mg_start(&callbacks, nullptr, options);
  if (endpoint->context_ == nullptr) {
    return absl::UnavailableError(absl::StrCat("--metrics_address: cannot listen on ", address));
  }
  mg_server_port ports[4];
  const int n = mg_get_server_ports(endpoint->context_, 4, ports);
  endpoint->port_ = n > 0 ? ports[0].port : port;
  endpoint->Handle("/metrics", [registry](const HttpRequest&) {
    HttpResponse response;
    response.content_type = "text/plain; version=0.0.4";
    response.body = registry->RenderText();
    return response;
  });
  return endpoint;
}

MetricsEndpoint::~MetricsEndpoint() {
  if (context_ != nullptr) mg_stop(context_);  // Joins the worker threads.
}

void MetricsEndpoint::Handle(const std::string& prefix, HttpHandler handler) {
  absl::MutexLock lock(&mu_);
  handlers_.push_back(std::move(handler));
  mg_set_request_handler(context_, prefix.c_str(), &MetricsEndpoint::Dispatch, &handlers_.back());
}

int MetricsEndpoint::Dispatch(mg_connection* connection, void* handler) {
  const mg_request_info* info = mg_get_request_info(connection);
  HttpRequest request;
  request.method = info->request_method != nullptr ? info->request_method : "";
  request.path = info->local_uri != nullptr ? info->local_uri : "";
  request.query = info->query_string != nullptr ? info->query_string : "";
  if (const char* v = mg_get_header(connection, "Authorization")) request.authorization = v;
  if (const char* v = mg_get_header(connection, "Cookie")) request.cookie = v;
  char buffer[4096];
  int n;
  while (request.body.size() < kMaxBodyBytes &&
         (n = mg_read(connection, buffer, sizeof(buffer))) > 0) {
    request.body.append(buffer, static_cast<size_t>(n));
  }
  const HttpResponse response = (*static_cast<HttpHandler*>(handler))(request);
  std::string head = absl::StrCat("HTTP/1.1 ", response.status, " ", StatusText(response.status),
                                  "\r\nContent-Type: ", response.content_type,
                                  "\r\nContent-Length: ", response.body.size(),
                                  "\r\nCache-Control: no-store\r\nConnection: close\r\n");
  for (const std::string& line : response.headers) absl::StrAppend(&head, line, "\r\n");
  head += "\r\n";
  mg_write(connection, head.data(), head.size());
  if (request.method != "HEAD") mg_write(connection, response.body.data(), response.body.size());
  return response.status;
}

std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>
NewRpcMetricsInterceptorFactory(MetricRegistry* registry) {
  return std::make_unique<RpcMetricsInterceptorFactory>(registry);
}

void CountStateDecided(MetricRegistry* registry, const std::string& state) {
  if (registry == nullptr) return;
  registry->Counter("ttr_states_decided_total", "Ambiguity states decided by a grounding.",
                    {{"state", state}}).Increment();
}

void CountQuestionAsked(MetricRegistry* registry, const std::string& state) {
  if (registry == nullptr) return;
  registry->Counter("ttr_questions_asked_total", "Questions put to a person, by state.",
                    {{"state", state}}).Increment();
}

void CountConversationEnded(MetricRegistry* registry, const std::string& outcome) {
  if (registry == nullptr) return;
  registry->Counter("ttr_conversations_total", "Conversations ended, by outcome.",
                    {{"outcome", outcome}}).Increment();
}

void CountStoreError(MetricRegistry* registry, const std::string& op) {
  if (registry == nullptr) return;
  registry->Counter("ttr_store_errors_total", "Session store operations that failed.",
                    {{"op", op}}).Increment();
}

void ObserveTurnLatency(MetricRegistry* registry, const std::string& kind, double seconds) {
  if (registry == nullptr) return;
  registry->Histogram("ttr_turn_latency_seconds", "Resolve turns, start to response, by kind.",
                      {{"kind", kind}}, TurnLatencyBuckets())
      .Observe(seconds);
}

CacheCounters::CacheCounters(const std::string& cache, MetricRegistry* registry) {
  if (registry == nullptr) return;
  const std::string help = "Cache lookups by cache and result (hit or miss).";
  hits_ = &registry->Counter("ttr_cache_lookups_total", help, {{"cache", cache}, {"result", "hit"}});
  misses_ =
      &registry->Counter("ttr_cache_lookups_total", help, {{"cache", cache}, {"result", "miss"}});
}

RpcCounters::RpcCounters(MetricRegistry* registry, std::string method)
    : registry_(registry), method_(std::move(method)) {
  if (registry_ == nullptr) return;
  std::tie(ok_, ok_latency_) = RpcMetrics(registry_, {{"method", method_}, {"code", "OK"}});
}

void RpcCounters::Record(int code, double seconds) {
  if (registry_ == nullptr) return;
  if (code != 0) {
    RecordRpc(registry_, method_, code, seconds);
    return;
  }
  ok_->Increment();
  ok_latency_->Observe(seconds);
}

}  // namespace common
