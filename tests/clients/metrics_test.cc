// common/metrics: counters, histogram buckets at their bounds, the Prometheus text
// format, the HTTP endpoint, and per-RPC counts recorded by every GrpcServer.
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

// GET / on 127.0.0.1:port; the whole HTTP response.
std::string HttpGet(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  inet_pton(AF_INET, "127.0.0.1", &addr.sin_addr);
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) {
    close(fd);
    return "";
  }
  const std::string request = "GET /metrics HTTP/1.1\r\nHost: x\r\n\r\n";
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
  EXPECT_DOUBLE_EQ(counter.value(), 3.5);
}

TEST(MetricHistogramTest, AValueOnABoundCountsInThatBucket) {
  common::MetricHistogram histogram({0.1, 1.0});
  histogram.Observe(0.1);        // le="0.1"
  histogram.Observe(0.1000001);  // le="1"
  histogram.Observe(1.0);        // le="1"
  histogram.Observe(1.0000001);  // +Inf only
  EXPECT_THAT(histogram.CumulativeCounts(), ::testing::ElementsAre(1, 3, 4));
  EXPECT_NEAR(histogram.sum(), 2.2000002, 1e-9);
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
  EXPECT_EQ(registry.RenderText(),
            "# HELP demo_seconds Demo latency.\n"
            "# TYPE demo_seconds histogram\n"
            "demo_seconds_bucket{le=\"0.5\"} 1\n"
            "demo_seconds_bucket{le=\"+Inf\"} 1\n"
            "demo_seconds_sum 0.25\n"
            "demo_seconds_count 1\n"
            "# HELP demo_total Demo things.\n"
            "# TYPE demo_total counter\n"
            "demo_total{a=\"x\\\"y\",b=\"2\"} 3\n");
}

TEST(MetricRegistryTest, SameNameAndLabelsIsTheSameCounter) {
  common::MetricRegistry registry;
  registry.Counter("c_total", "C.", {{"k", "v"}}).Increment();
  registry.Counter("c_total", "ignored", {{"k", "v"}}).Increment();
  registry.Counter("c_total", "C.", {{"k", "w"}}).Increment();
  EXPECT_DOUBLE_EQ(registry.Counter("c_total", "C.", {{"k", "v"}}).value(), 2.0);
  EXPECT_THAT(registry.RenderText(), HasSubstr("# HELP c_total C.\n"));
}

TEST(MetricsEndpointTest, ServesTheRegistryOverHttp) {
  common::MetricRegistry registry;
  registry.Counter("served_total", "Served.").Increment(7);
  auto endpoint = common::MetricsEndpoint::Start("127.0.0.1:0", &registry);
  ASSERT_TRUE(endpoint.ok()) << endpoint.status();
  const std::string response = HttpGet((*endpoint)->port());
  EXPECT_THAT(response, HasSubstr("HTTP/1.0 200 OK\r\n"));
  EXPECT_THAT(response, HasSubstr("Content-Type: text/plain; version=0.0.4"));
  EXPECT_THAT(response, HasSubstr("\r\n\r\n# HELP served_total Served.\n"));
  EXPECT_THAT(response, HasSubstr("served_total 7\n"));
}

TEST(MetricsEndpointTest, RejectsMalformedAddresses) {
  for (const char* bad : {"no-port", "127.0.0.1:70000", "127.0.0.1:-1", "127.0.0.1:x",
                          "example.com:9100"}) {
    EXPECT_EQ(common::MetricsEndpoint::Start(bad).status().code(),
              absl::StatusCode::kInvalidArgument) << bad;
  }
}

TEST(MetricsEndpointTest, ABusyPortIsUnavailable) {
  auto first = common::MetricsEndpoint::Start("127.0.0.1:0");
  ASSERT_TRUE(first.ok());
  auto second = common::MetricsEndpoint::Start("127.0.0.1:" + std::to_string((*first)->port()));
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

TEST(DomainMetricsTest, HelpersCountInTheProcessRegistry) {
  common::CountStateDecided("AA");
  common::CountQuestionAsked("AA");
  common::CountQuestionAsked("AA");
  common::CountConversationEnded("grounded");
  common::CountStoreError("put");
  const std::string text = common::Metrics().RenderText();
  EXPECT_THAT(text, HasSubstr("ttr_states_decided_total{state=\"AA\"} 1\n"));
  EXPECT_THAT(text, HasSubstr("ttr_questions_asked_total{state=\"AA\"} 2\n"));
  EXPECT_THAT(text, HasSubstr("ttr_conversations_total{outcome=\"grounded\"} 1\n"));
  EXPECT_THAT(text, HasSubstr("ttr_store_errors_total{op=\"put\"} 1\n"));
}

}  // namespace
