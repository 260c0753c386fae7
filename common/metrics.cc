#include "common/metrics.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"

namespace common {
namespace {

std::string FormatValue(double v) {
  if (std::isinf(v)) return v > 0 ? "+Inf" : "-Inf";
  if (std::isnan(v)) return "NaN";
  return absl::StrCat(v);
}

std::string EscapeLabelValue(const std::string& value) {
  return absl::StrReplaceAll(value, {{"\\", "\\\\"}, {"\"", "\\\""}, {"\n", "\\n"}});
}

// {a="x",b="y"} with `extra` appended (used for le=); "" when there are no labels.
std::string RenderLabels(const MetricLabels& labels,
                         const std::pair<std::string, std::string>* extra = nullptr) {
  std::string out;
  for (const auto& [name, value] : labels) {
    absl::StrAppend(&out, out.empty() ? "" : ",", name, "=\"", EscapeLabelValue(value), "\"");
  }
  if (extra != nullptr) {
    absl::StrAppend(&out, out.empty() ? "" : ",", extra->first, "=\"", extra->second, "\"");
  }
  return out.empty() ? "" : absl::StrCat("{", out, "}");
}

class RpcMetricsInterceptor : public grpc::experimental::Interceptor {
 public:
  RpcMetricsInterceptor(MetricRegistry* registry, std::string method)
      : registry_(registry), method_(std::move(method)), start_(absl::Now()) {}

  void Intercept(grpc::experimental::InterceptorBatchMethods* methods) override {
    if (methods->QueryInterceptionHookPoint(
            grpc::experimental::InterceptionHookPoints::PRE_SEND_STATUS)) {
      const grpc::Status status = methods->GetSendStatus();
      const MetricLabels labels = {{"method", method_}, {"code", CodeName(status.error_code())}};
      registry_->Counter("ttr_rpc_requests_total", "RPCs finished, by method and status code.",
                         labels)
          .Increment();
      registry_->Histogram("ttr_rpc_latency_seconds",
                           "RPC latency from arrival to status, by method and status code.",
                           labels)
          .Observe(absl::ToDoubleSeconds(absl::Now() - start_));
    }
    methods->Proceed();
  }

 private:
  static std::string CodeName(grpc::StatusCode code) {
    static const char* const kNames[] = {
        "OK",        "CANCELLED",         "UNKNOWN",         "INVALID_ARGUMENT",
        "DEADLINE_EXCEEDED", "NOT_FOUND", "ALREADY_EXISTS", "PERMISSION_DENIED",
        "RESOURCE_EXHAUSTED", "FAILED_PRECONDITION", "ABORTED", "OUT_OF_RANGE",
        "UNIMPLEMENTED", "INTERNAL", "UNAVAILABLE", "DATA_LOSS", "UNAUTHENTICATED"};
    const int i = static_cast<int>(code);
    return i >= 0 && i < 17 ? kNames[i] : absl::StrCat(i);
  }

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

}  // namespace

void MetricCounter::Increment(double by) {
  double current = value_.load(std::memory_order_relaxed);
  while (!value_.compare_exchange_weak(current, current + by, std::memory_order_relaxed)) {
  }
}

double MetricCounter::value() const { return value_.load(std::memory_order_relaxed); }

MetricHistogram::MetricHistogram(std::vector<double> upper_bounds)
    : bounds_(std::move(upper_bounds)), counts_(bounds_.size() + 1, 0) {
  std::sort(bounds_.begin(), bounds_.end());
}

void MetricHistogram::Observe(double value) {
  const size_t bucket =
      std::lower_bound(bounds_.begin(), bounds_.end(), value) - bounds_.begin();
  absl::MutexLock lock(&mu_);
  ++counts_[bucket];
  sum_ += value;
}

std::vector<uint64_t> MetricHistogram::CumulativeCounts() const {
  absl::MutexLock lock(&mu_);
  std::vector<uint64_t> out(counts_.size());
  uint64_t running = 0;
  for (size_t i = 0; i < counts_.size(); ++i) out[i] = running += counts_[i];
  return out;
}

double MetricHistogram::sum() const {
  absl::MutexLock lock(&mu_);
  return sum_;
}

const std::vector<double>& DefaultLatencyBuckets() {
  static const auto* kBuckets = new std::vector<double>{
      0.00005, 0.0001, 0.00025, 0.0005, 0.001, 0.0025, 0.005, 0.01,
      0.025,   0.05,   0.1,     0.25,   0.5,   1.0,    2.5,   5.0, 10.0};
  return *kBuckets;
}

MetricCounter& MetricRegistry::Counter(const std::string& name, const std::string& help,
                                       const MetricLabels& labels) {
  absl::MutexLock lock(&mu_);
  Family& family = families_[name];
  if (family.help.empty()) family.help = help;
  std::unique_ptr<MetricCounter>& counter = family.counters[labels];
  if (counter == nullptr) counter = std::make_unique<MetricCounter>();
  return *counter;
}

MetricHistogram& MetricRegistry::Histogram(const std::string& name, const std::string& help,
                                           const MetricLabels& labels,
                                           const std::vector<double>& upper_bounds) {
  absl::MutexLock lock(&mu_);
  Family& family = families_[name];
  if (family.help.empty()) family.help = help;
  family.is_histogram = true;
  std::unique_ptr<MetricHistogram>& histogram = family.histograms[labels];
  if (histogram == nullptr) histogram = std::make_unique<MetricHistogram>(upper_bounds);
  return *histogram;
}

std::string MetricRegistry::RenderText() const {
  absl::MutexLock lock(&mu_);
  std::string out;
  for (const auto& [name, family] : families_) {
    absl::StrAppend(&out, "# HELP ", name, " ", family.help, "\n# TYPE ", name, " ",
                    family.is_histogram ? "histogram" : "counter", "\n");
    for (const auto& [labels, counter] : family.counters) {
      absl::StrAppend(&out, name, RenderLabels(labels), " ", FormatValue(counter->value()), "\n");
    }
    for (const auto& [labels, histogram] : family.histograms) {
      const std::vector<uint64_t> counts = histogram->CumulativeCounts();
      const std::vector<double>& bounds = histogram->upper_bounds();
      for (size_t i = 0; i < counts.size(); ++i) {
        const std::pair<std::string, std::string> le = {
            "le", i < bounds.size() ? FormatValue(bounds[i]) : "+Inf"};
        absl::StrAppend(&out, name, "_bucket", RenderLabels(labels, &le), " ", counts[i], "\n");
      }
      absl::StrAppend(&out, name, "_sum", RenderLabels(labels), " ",
                      FormatValue(histogram->sum()), "\n", name, "_count", RenderLabels(labels),
                      " ", counts.back(), "\n");
    }
  }
  return out;
}

MetricRegistry& Metrics() {
  static auto* registry = new MetricRegistry();
  return *registry;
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
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  if (inet_pton(AF_INET, host.c_str(), &addr.sin_addr) != 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("--metrics_address: host '", host, "' is not an IPv4 address"));
  }
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return absl::UnavailableError(absl::StrCat("metrics socket: ", strerror(errno)));
  const int one = 1;
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  if (bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 || listen(fd, 16) != 0) {
    const std::string error = strerror(errno);
    close(fd);
    return absl::UnavailableError(
        absl::StrCat("--metrics_address: cannot listen on ", address, ": ", error));
  }
  socklen_t len = sizeof(addr);
  getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  return std::unique_ptr<MetricsEndpoint>(new MetricsEndpoint(fd, ntohs(addr.sin_port), registry));
}

MetricsEndpoint::MetricsEndpoint(int fd, int port, MetricRegistry* registry)
    : listen_fd_(fd), port_(port), registry_(registry), thread_([this] { Serve(); }) {}

MetricsEndpoint::~MetricsEndpoint() {
  stop_.store(true);
  thread_.join();
  close(listen_fd_);
}

void MetricsEndpoint::Serve() {
  while (!stop_.load()) {
    pollfd pfd{listen_fd_, POLLIN, 0};
    if (poll(&pfd, 1, 100) <= 0) continue;  // Wakes every 100 ms to check stop_.
    const int client = accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (client < 0) continue;
    // Read the request head (bounded); the path is not inspected.
    char buffer[2048];
    std::string request;
    while (request.find("\r\n\r\n") == std::string::npos && request.size() < 8192) {
      pollfd cfd{client, POLLIN, 0};
      if (poll(&cfd, 1, 1000) <= 0) break;
      const ssize_t n = read(client, buffer, sizeof(buffer));
      if (n <= 0) break;
      request.append(buffer, static_cast<size_t>(n));
    }
    const std::string body = registry_->RenderText();
    const std::string response =
        absl::StrCat("HTTP/1.0 200 OK\r\nContent-Type: text/plain; version=0.0.4\r\n",
                     "Content-Length: ", body.size(), "\r\nConnection: close\r\n\r\n", body);
    size_t sent = 0;
    while (sent < response.size()) {
      const ssize_t n = send(client, response.data() + sent, response.size() - sent, MSG_NOSIGNAL);
      if (n <= 0) break;
      sent += static_cast<size_t>(n);
    }
    close(client);
  }
}

std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>
NewRpcMetricsInterceptorFactory(MetricRegistry* registry) {
  return std::make_unique<RpcMetricsInterceptorFactory>(registry);
}

void CountStateDecided(const std::string& state) {
  Metrics().Counter("ttr_states_decided_total", "Ambiguity states decided by a grounding.",
                    {{"state", state}}).Increment();
}

void CountQuestionAsked(const std::string& state) {
  Metrics().Counter("ttr_questions_asked_total", "Questions put to a person, by state.",
                    {{"state", state}}).Increment();
}

void CountConversationEnded(const std::string& outcome) {
  Metrics().Counter("ttr_conversations_total", "Conversations ended, by outcome.",
                    {{"outcome", outcome}}).Increment();
}

void CountStoreError(const std::string& op) {
  Metrics().Counter("ttr_store_errors_total", "Session store operations that failed.",
                    {{"op", op}}).Increment();
}

CacheCounters::CacheCounters(const std::string& cache, MetricRegistry* registry) {
  static const char* kHelp = "Cache lookups by cache and result (hit or miss).";
  hits_ = &registry->Counter("ttr_cache_lookups_total", kHelp, {{"cache", cache}, {"result", "hit"}});
  misses_ =
      &registry->Counter("ttr_cache_lookups_total", kHelp, {{"cache", cache}, {"result", "miss"}});
}

}  // namespace common
