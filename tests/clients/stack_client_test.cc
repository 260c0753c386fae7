// The clients against the real ttr-stack: the README's grpcurl-style calls (one
// per RPC, tests/clients/testdata/reflection_calls.jsonl) through a reflection
// client, and an interactive ttr-client conversation with --annotate.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "clients/grpc_tools.h"
#include "tests/clients/pipe_process.h"
#include "tests/common/subprocess.h"

namespace {

using ::testing::HasSubstr;

std::vector<std::string> StackEnvironment() {
  const char* build = std::getenv("TTR_BUILD_DIR");
  const std::string models = std::string(build ? build : "build") + "/models";
  return {"TTR_CAPTIONING_MODELS_DIR=" + models, "TTR_LANGUAGE_MODELS_DIR=" + models,
          "TTR_GROUNDING_MODELS_DIR=" + models};
}

class StackClientTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto stack = testing_util::StartServer("ttr-stack", {"--metrics_address=127.0.0.1:0"},
                                           StackEnvironment());
    ASSERT_TRUE(stack.ok()) << stack.status();
    stack_ = std::move(*stack);
    auto metrics_port = stack_.process->WaitForOutput("metrics on http://127.0.0.1:([0-9]+)/metrics",
                                                      absl::Seconds(5));
    ASSERT_TRUE(metrics_port.ok()) << metrics_port.status();
    metrics_port_ = std::stoi(*metrics_port);
    channel_ = grpc::CreateChannel(stack_.address(), grpc::InsecureChannelCredentials());
    ASSERT_TRUE(clients::WaitUntilServing(*channel_, {""}, absl::Seconds(60)).ok());
  }
  testing_util::StartedServer stack_;
  std::shared_ptr<grpc::Channel> channel_;
  int metrics_port_ = 0;
};

// GET /metrics on 127.0.0.1:port; the whole HTTP response.
std::string Scrape(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  inet_pton(AF_INET, "127.0.0.1", &addr.sin_addr);
  std::string response;
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) == 0) {
    const std::string request = "GET /metrics HTTP/1.0\r\n\r\n";
    (void)!write(fd, request.data(), request.size());
    char buffer[4096];
    ssize_t n;
    while ((n = read(fd, buffer, sizeof(buffer))) > 0) response.append(buffer, static_cast<size_t>(n));
  }
  close(fd);
  return response;
}

TEST_F(StackClientTest, EveryReadmeCallWorksThroughReflection) {
  std::ifstream in("tests/clients/testdata/reflection_calls.jsonl");
  ASSERT_TRUE(in.good());
  std::string line;
  int calls = 0;
  while (std::getline(in, line)) {
    const nlohmann::json call = nlohmann::json::parse(line);
    const std::string method = call["method"];
    auto response = clients::CallByReflection(*channel_, method, call["request"].dump());
    ASSERT_TRUE(response.ok()) << method << ": " << response.status();
    EXPECT_THAT(*response, HasSubstr(call["expect"].get<std::string>())) << method;
    ++calls;
  }
  EXPECT_EQ(calls, 11);
  // The stack's metrics saw the calls and the conversation: Resolve asked about the
  // two red cups (AA), after grounding decided that state.
  const std::string metrics = Scrape(metrics_port_);
  EXPECT_THAT(metrics, HasSubstr("ttr_rpc_requests_total{code=\"OK\",method=\"/ttr.v1.SessionService/Resolve\"} 1\n"));
  EXPECT_THAT(metrics, HasSubstr("ttr_rpc_requests_total{code=\"OK\",method=\"/ttr.v1.LanguageService/ParseInstruction\"} 2\n"));
  EXPECT_THAT(metrics, HasSubstr("ttr_states_decided_total{state=\"AA\"} 1\n"));
  EXPECT_THAT(metrics, HasSubstr("ttr_questions_asked_total{state=\"AA\"} 1\n"));
  EXPECT_THAT(metrics, HasSubstr("ttr_rpc_latency_seconds_count{code=\"OK\",method=\"/ttr.v1.SessionService/Resolve\"} 1\n"));
}

TEST_F(StackClientTest, InteractiveConversationGroundsAndAnnotates) {
  const std::string png = ::testing::TempDir() + "/stack-interactive.png";
  std::remove(png.c_str());
  testing_util::PipeProcess p({testing_util::BinaryPath("ttr-client"), "interactive",
                               "--address=" + stack_.address(), "--robot_id=stack-cli",
                               "--scene=tests/clients/testdata/two_cups.json",
                               "--annotate=" + png});
  ASSERT_TRUE(p.ReadUntil("instruction> ", 0, absl::Seconds(30))) << p.output();
  size_t mark = p.output().size();
  p.Type("bring me the red cup");
  // Two red cups: the robot asks which one.
  ASSERT_TRUE(p.ReadUntil("answer> ", mark, absl::Seconds(30))) << p.output();
  EXPECT_THAT(p.output().substr(mark), HasSubstr("AWAITING_ANSWER"));
  for (const char* answer : {"the left one", "yes", "the first one"}) {
    mark = p.output().size();
    p.Type(answer);
    // Either another question or back at the instruction prompt with a plan.
    const int prompt = p.ReadUntilAny({"instruction> ", "answer> "}, mark, absl::Seconds(30));
    ASSERT_GE(prompt, 0) << p.output();
    if (prompt == 0) break;
  }
  EXPECT_THAT(p.output(), HasSubstr("plan ("));
  EXPECT_THAT(p.output(), HasSubstr("GROUNDED"));
  p.Type(":quit");
  EXPECT_EQ(p.Wait(absl::Seconds(20)), 0) << p.output();
  cv::Mat image = cv::imread(png);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.rows, 528);
  // The chosen cup is the left one, [80, 220, 50, 60]: its left edge is green.
  EXPECT_EQ(image.at<cv::Vec3b>(220 + 48 + 30, 80), cv::Vec3b(0, 170, 0));
}

}  // namespace
