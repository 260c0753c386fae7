// common/metrics: counters, histogram buckets at their bounds, the Prometheus text
// format (prometheus-cpp's), the HTTP endpoint and its extra handlers, per-RPC
// counts recorded by every GrpcServer, and the domain helpers.
#include "common/metrics.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/server.h"
#include "tests/clients/fake_session.h"

namespace {

using ::testing::HasSubstr;

// GET `path` on 127.0.0.1:port; the whole HTTP response.
std::string HttpGet(int port, const std::string& path = "/metrics") {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  inet_pton(AF_INET, "127.0.0.1", &addr.sin_addr);
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) {
    close(fd);
    return "";
  }
  const std::string request = "GET " + path + " HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n";
  (void)!write(fd, request.data(), request.size());
  std::string response;
  char buffer[4096];
  ssize_t n;
  while ((n = read(fd, buffer, sizeof(buffer))) > 0) response.append(buffer, static_cast<size_t>(n));
  close(fd);
  return response;
}

TEST(MetricCounterTest, AddsIncrements) {
  common::MetricCounter counter;
  counter.Increment();
  counter.Increment(2.5);
  EXPECT_DOUBLE_EQ(counter.Value(), 3.5);
}

TEST(MetricHistogramTest, AValueOnABoundCountsInThatBucket) {
  common::MetricHistogram histogram({0.1, 1.0});
  histogram.Observe(0.1);        // le="0.1"
  histogram.Observe(0.1000001);  // le="1"
  histogram.Observe(1.0);        // le="1"
  histogram.Observe(1.0000001);  // +Inf only
  const prometheus::ClientMetric::Histogram h = histogram.Collect().histogram;
  ASSERT_EQ(h.bucket.size(), 3u);
  EXPECT_EQ(h.bucket[0].cumulative_count, 1u);
  EXPECT_EQ(h.bucket[1].cumulative_count, 3u);
  EXPECT_EQ(h.bucket[2].cumulative_count, 4u);
  EXPECT_EQ(h.sample_count, 4u);
  EXPECT_NEAR(h.sample_sum, 2.2000002, 1e-9);
}

TEST(CacheCountersTest, CountsHitsAndMissesOfOneCache) {
  common::MetricRegistry registry;
  common::CacheCounters cache("annotation", &registry);
  cache.Record(true);
  cache.Record(true);
  cache.Record(false);
  const std::string text = registry.RenderText();
  EXPECT_THAT(text, HasSubstr("ttr_cache_lookups_total{cache=\"annotation\",result=\"hit\"} 2"));
  EXPECT_THAT(text, HasSubstr("ttr_cache_lookups_total{cache=\"annotation\",result=\"miss\"} 1"));
}

TEST(MetricRegistryTest, RendersPrometheusTextFormat) {
  common::MetricRegistry registry;
  registry.Counter("demo_total", "Demo things.", {{"b", "2"}, {"a", "x\"y"}}).Increment(3);
  registry.Histogram("demo_seconds", "Demo latency.", {}, {0.5}).Observe(0.25);
  // prometheus-cpp's order: counters before histograms, each histogram's
  // _count and _sum before its buckets; labels sorted, values escaped.
  EXPECT_EQ(registry.RenderText(),
            "# HELP demo_total Demo things.\n"
            "# TYPE demo_total counter\n"
            "demo_total{a=\"x\\\"y\",b=\"2\"} 3\n"
            "# HELP demo_seconds Demo latency.\n"
            "# TYPE demo_seconds histogram\n"
            "demo_seconds_count 1\n"
            "demo_seconds_sum 0.25\n"
            "demo_seconds_bucket{le=\"0.5\"} 1\n"
            "demo_seconds_bucket{le=\"+Inf\"} 1\n");
}

TEST(MetricRegistryTest, SameNameAndLabelsIsTheSameCounter) {
  common::MetricRegistry registry;
  registry.Counter("c_total", "C.", {{"k", "v"}}).Increment();
  registry.Counter("c_total", "ignored", {{"k", "v"}}).Increment();
  registry.Counter("c_total", "C.", {{"k", "w"}}).Increment();
  EXPECT_DOUBLE_EQ(registry.Counter("c_total", "C.", {{"k", "v"}}).Value(), 2.0);
  EXPECT_THAT(registry.RenderText(), HasSubstr("# HELP c_total C.\n"));
}

TEST(MetricsEndpointTest, ServesTheRegistryOverHttp) {
  common::MetricRegistry registry;
  registry.Counter("served_total", "Served.").Increment(7);
  auto endpoint = common::MetricsEndpoint::Start("127.0.0.1:0", &registry);
  ASSERT_TRUE(endpoint.ok()) << endpoint.status();
  const std::string response = HttpGet((*endpoint)->port());
  EXPECT_THAT(response, HasSubstr("HTTP/1.1 200 OK\r\n"));
  EXPECT_THAT(response, HasSubstr("Content-Type: text/plain; version=0.0.4"));
  EXPECT_THAT(response, HasSubstr("\r\n\r\n# HELP served_total Served.\n"));
  EXPECT_THAT(response, HasSubstr("served_total 7\n"));
}

TEST(MetricsEndpointTest, RejectsMalformedAddresses) {
  for (const char* bad : {"no-port", "127.0.0.1:70000", "127.0.0.1:-1", "127.0.0.1:x",
                          "example.com:9100"}) {
    common::MetricRegistry registry;
    EXPECT_EQ(common::MetricsEndpoint::Start(bad, &registry).status().code(),
              absl::StatusCode::kInvalidArgument) << bad;
  }
}

TEST(MetricsEndpointTest, ABusyPortIsUnavailable) {
  common::MetricRegistry registry;
  auto first = common::MetricsEndpoint::Start("127.0.0.1:0", &registry);
  ASSERT_TRUE(first.ok());
  auto second = common::MetricsEndpoint::Start(
      "127.0.0.1:" + std::to_string((*first)->port()), &registry);
  EXPECT_EQ(second.status().code(), absl::StatusCode::kUnavailable);
}

TEST(ServerMetricsTest, CountsEveryRpcByMethodAndStatusCode) {
  testing_util::FakeSessionService fake;
  common::ServerOptions options;
  options.address = "127.0.0.1:0";
  options.metrics_address = "127.0.0.1:0";
  auto server = common::GrpcServer::Start(options, {&fake}, {"ttr.v1.SessionService"});
  ASSERT_TRUE(server.ok()) << server.status();
  ASSERT_GT((*server)->metrics_port(), 0);
  auto stub = ttr::v1::SessionService::NewStub(grpc::CreateChannel(
      (*server)->bound_address(), grpc::InsecureChannelCredentials()));
  for (const char* robot : {"a", "b"}) {
    grpc::ClientContext context;
    ttr::v1::GetSessionRequest request;
    request.set_robot_id(robot);
    ttr::v1::SessionInfo info;
    EXPECT_EQ(stub->GetSession(&context, request, &info).error_code(), grpc::StatusCode::NOT_FOUND);
  }
  {
    grpc::ClientContext context;
    ttr::v1::EndSessionRequest request;
    ttr::v1::EndSessionResponse response;
    EXPECT_TRUE(stub->EndSession(&context, request, &response).ok());
  }
  const std::string text = HttpGet((*server)->metrics_port());
  EXPECT_THAT(text, HasSubstr("ttr_rpc_requests_total{code=\"NOT_FOUND\",method=\"/ttr.v1."
                              "SessionService/GetSession\"} 2\n"));
  EXPECT_THAT(text, HasSubstr("ttr_rpc_requests_total{code=\"OK\",method=\"/ttr.v1."
                              "SessionService/EndSession\"} 1\n"));
  EXPECT_THAT(text, HasSubstr("ttr_rpc_latency_seconds_count{code=\"OK\",method=\"/ttr.v1."
                              "SessionService/EndSession\"} 1\n"));
}

TEST(MetricsEndpointTest, ServesExtraHandlersUnderTheirPrefix) {
  common::MetricRegistry registry;
  auto endpoint = common::MetricsEndpoint::Start("127.0.0.1:0", &registry);
  ASSERT_TRUE(endpoint.ok()) << endpoint.status();
  (*endpoint)->Handle("/page", [](const common::HttpRequest& request) {
    common::HttpResponse response;
    response.status = request.path == "/page/missing" ? 404 : 200;
    response.body = "path=" + request.path + " query=" + request.query;
    response.headers.push_back("X-Test: yes");
    return response;
  });
  const std::string ok = HttpGet((*endpoint)->port(), "/page/a?b=c");
  EXPECT_THAT(ok, HasSubstr("HTTP/1.1 200 OK\r\n"));
  EXPECT_THAT(ok, HasSubstr("X-Test: yes\r\n"));
  EXPECT_THAT(ok, HasSubstr("\r\n\r\npath=/page/a query=b=c"));
  EXPECT_THAT(HttpGet((*endpoint)->port(), "/page/missing"), HasSubstr("HTTP/1.1 404 "));
  EXPECT_THAT(HttpGet((*endpoint)->port(), "/metrics"), HasSubstr("HTTP/1.1 200 OK\r\n"));
}

TEST(DomainMetricsTest, HelpersCountInTheGivenRegistry) {
  common::MetricRegistry registry;
  common::CountStateDecided(&registry, "AA");
  common::CountQuestionAsked(&registry, "AA");
  common::CountQuestionAsked(&registry, "AA");
  common::CountConversationEnded(&registry, "grounded");
  common::CountConversationEnded(&registry, "expired");
  common::CountStoreError(&registry, "put");
  common::ObserveTurnLatency(&registry, "answer", 0.004);
  const std::string text = registry.RenderText();
  EXPECT_THAT(text, HasSubstr("ttr_states_decided_total{state=\"AA\"} 1\n"));
  EXPECT_THAT(text, HasSubstr("ttr_questions_asked_total{state=\"AA\"} 2\n"));
  EXPECT_THAT(text, HasSubstr("ttr_conversations_total{outcome=\"grounded\"} 1\n"));
  EXPECT_THAT(text, HasSubstr("ttr_conversations_total{outcome=\"expired\"} 1\n"));
  EXPECT_THAT(text, HasSubstr("ttr_store_errors_total{op=\"put\"} 1\n"));
  EXPECT_THAT(text, HasSubstr("ttr_turn_latency_seconds_bucket{kind=\"answer\",le=\"0.0025\"} 0\n"));
  EXPECT_THAT(text, HasSubstr("ttr_turn_latency_seconds_bucket{kind=\"answer\",le=\"0.005\"} 1\n"));
  EXPECT_THAT(text, HasSubstr("ttr_turn_latency_seconds_count{kind=\"answer\"} 1\n"));
}

TEST(DomainMetricsTest, ANullRegistryCountsNothing) {
  common::CountStateDecided(nullptr, "AA");
  common::ObserveTurnLatency(nullptr, "answer", 1.0);
  common::CacheCounters cache("annotation", nullptr);
  cache.Record(true);
}

}  // namespace
