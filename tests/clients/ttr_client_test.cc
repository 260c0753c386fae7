// ttr-client as an operator uses it, against ttr-fake-session (a real GrpcServer
// with reflection around a scripted session service): an interactive conversation
// typed at the prompts with --annotate, one-shot JSON turns, and grpcurl-style
// calls through reflection.
#include <cstdlib>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "clients/grpc_tools.h"
#include "tests/clients/pipe_process.h"
#include "tests/common/subprocess.h"

namespace {

using ::testing::HasSubstr;

// StartServer looks in TTR_BIN_DIR; the fake lives next to the tests.
const char kFakeServer[] = "../tests/ttr-fake-session";

class TtrClientTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto server = testing_util::StartServer(kFakeServer);
    ASSERT_TRUE(server.ok()) << server.status();
    server_ = std::move(*server);
  }
  // Runs ttr-client with `args` and returns its stdout; `code` gets the exit code.
  std::string Run(std::vector<std::string> args, int* code) {
    args.insert(args.begin(), testing_util::BinaryPath("ttr-client"));
    args.push_back("--address=" + server_.address());
    testing_util::PipeProcess p(args);
    p.CloseInput();
    *code = p.Wait(absl::Seconds(20));
    return p.output();
  }

  testing_util::StartedServer server_;
};

TEST_F(TtrClientTest, InteractiveConversationAtThePromptsWithAnnotation) {
  const std::string png = ::testing::TempDir() + "/interactive.png";
  std::remove(png.c_str());
  testing_util::PipeProcess p({testing_util::BinaryPath("ttr-client"), "interactive",
                               "--address=" + server_.address(), "--robot_id=cli-1",
                               "--scene=tests/clients/testdata/two_cups.json",
                               "--annotate=" + png});
  ASSERT_TRUE(p.started());
  ASSERT_TRUE(p.ReadUntil("instruction> ", 0, absl::Seconds(20))) << p.output();
  EXPECT_THAT(p.output(), HasSubstr("scene: tests/clients/testdata/two_cups.json (3 regions)"));
  size_t mark = p.output().size();
  p.Type("bring me the red cup");
  ASSERT_TRUE(p.ReadUntil("answer> ", mark, absl::Seconds(20))) << p.output();
  std::string turn = p.output().substr(mark);
  EXPECT_THAT(turn, HasSubstr("[turn 1] AWAITING_ANSWER, state AA"));
  EXPECT_THAT(turn, HasSubstr("#0 a red cup on the table (0.90) at [80, 220, 50, 60]"));
  EXPECT_THAT(turn, HasSubstr("option: the left one (#0)"));
  EXPECT_THAT(turn, HasSubstr("robot: I see two of them."));
  EXPECT_THAT(turn, HasSubstr("annotated: " + png));
  mark = p.output().size();
  p.Type("the left one");
  ASSERT_TRUE(p.ReadUntil("instruction> ", mark, absl::Seconds(20))) << p.output();
  turn = p.output().substr(mark);
  EXPECT_THAT(turn, HasSubstr("[turn 2] GROUNDED, state AA"));
  EXPECT_THAT(turn, HasSubstr("plan (complete):"));
  EXPECT_THAT(turn, HasSubstr("PICK_UP OBJECT=\"the cup\" -> \"a red cup on the table\""));
  mark = p.output().size();
  p.Type(":session");
  ASSERT_TRUE(p.ReadUntil("instruction> ", mark, absl::Seconds(20)));
  EXPECT_THAT(p.output().substr(mark), HasSubstr("\"turn\":\"2\""));
  p.Type(":quit");
  EXPECT_EQ(p.Wait(absl::Seconds(20)), 0);
  EXPECT_THAT(p.output(), HasSubstr("bye"));
  // The picture: 640x480 scene under a 48-pixel header, the chosen cup in green.
  cv::Mat image = cv::imread(png);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 640);
  EXPECT_EQ(image.rows, 528);
  EXPECT_EQ(image.at<cv::Vec3b>(220 + 48 + 30, 80), cv::Vec3b(0, 170, 0));
}

TEST_F(TtrClientTest, InteractiveWithoutSceneObservesWhenGivenOne) {
  testing_util::PipeProcess p({testing_util::BinaryPath("ttr-client"), "interactive",
                               "--address=" + server_.address(), "--robot_id=cli-2"});
  ASSERT_TRUE(p.ReadUntil("instruction> ", 0, absl::Seconds(20))) << p.output();
  size_t mark = p.output().size();
  p.Type("bring me the red cup");
  ASSERT_TRUE(p.ReadUntil("instruction> ", mark, absl::Seconds(20))) << p.output();
  EXPECT_THAT(p.output().substr(mark), HasSubstr("the robot waits for a scene"));
  mark = p.output().size();
  p.Type(":scene tests/clients/testdata/two_cups.json");
  ASSERT_TRUE(p.ReadUntil("answer> ", mark, absl::Seconds(20))) << p.output();
  mark = p.output().size();
  p.Type(":cancel");
  ASSERT_TRUE(p.ReadUntil("instruction> ", mark, absl::Seconds(20))) << p.output();
  EXPECT_THAT(p.output().substr(mark), HasSubstr("aborted: operator cancelled"));
  p.CloseInput();  // End of input leaves like :quit.
  EXPECT_EQ(p.Wait(absl::Seconds(20)), 0);
}

TEST_F(TtrClientTest, OneShotResolveTurnsPrintJsonAndFollowTheTurn) {
  int code = -1;
  std::string out = Run({"resolve", "--robot_id=cli-3", "--instruction=bring me the red cup",
                         "--scene=tests/clients/testdata/two_cups.json"}, &code);
  EXPECT_EQ(code, 0);
  EXPECT_THAT(out, HasSubstr("\"turn\":\"1\""));
  EXPECT_THAT(out, HasSubstr("\"state\":\"AMBIGUITY_STATE_AA\""));
  out = Run({"resolve", "--robot_id=cli-3", "--answer=the right one"}, &code);  // Turn via GetSession.
  EXPECT_EQ(code, 0);
  EXPECT_THAT(out, HasSubstr("\"turn\":\"2\""));
  EXPECT_THAT(out, HasSubstr("a red plastic cup"));
  out = Run({"resolve", "--robot_id=cli-3", "--turn=1", "--cancel"}, &code);  // Stale.
  EXPECT_EQ(code, 1);
  out = Run({"resolve", "--robot_id=cli-3"}, &code);
  EXPECT_EQ(code, 2);
}

TEST_F(TtrClientTest, CallGoesThroughReflectionLikeGrpcurl) {
  int code = -1;
  std::string out = Run({"call", "ttr.v1.SessionService/Resolve",
                         R"({"robotId": "cli-4", "turn": 0, "instruct": {"instruction": "bring me the cup"}})"},
                        &code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_THAT(out, HasSubstr("\"sessionState\":\"SESSION_STATE_AWAITING_SCENE\""));
  out = Run({"call", "ttr.v1.SessionService/GetSession", R"({"robotId": "cli-4"})"}, &code);
  EXPECT_EQ(code, 0);
  EXPECT_THAT(out, HasSubstr("\"turn\":\"1\""));
}

TEST_F(TtrClientTest, CallByReflectionReportsBadInput) {
  auto channel = grpc::CreateChannel(server_.address(), grpc::InsecureChannelCredentials());
  auto bad_json = clients::CallByReflection(*channel, "ttr.v1.SessionService/GetSession",
                                            R"({"robot": "x"})");
  EXPECT_EQ(bad_json.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(bad_json.status().message()), HasSubstr("robot"));
  EXPECT_EQ(clients::CallByReflection(*channel, "ttr.v1.SessionService/Nope", "{}").status().code(),
            absl::StatusCode::kNotFound);
  EXPECT_EQ(clients::CallByReflection(*channel, "ttr.v1.NoService/Resolve", "{}").status().code(),
            absl::StatusCode::kNotFound);
  EXPECT_EQ(clients::CallByReflection(*channel, "no-slash", "{}").status().code(),
            absl::StatusCode::kInvalidArgument);
  auto ok = clients::CallByReflection(*channel, "/ttr.v1.SessionService/EndSession",
                                      R"({"robotId": "nobody"})");
  ASSERT_TRUE(ok.ok()) << ok.status();
  EXPECT_EQ(*ok, R"({"existed":false})");
}

}  // namespace
