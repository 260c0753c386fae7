// End to end: whole Resolve conversations through the real services, in the
// embedded ttr-stack and in the multi-process stack (five processes, addresses
// through the environment), with scenes given as regions.
#include <cctype>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "clients/grpc_tools.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/common/subprocess.h"
#include "ttr/v1/session.grpc.pb.h"

namespace {

using ::testing::HasSubstr;
using testing_util::StartedServer;
using testing_util::StartServer;
using namespace ttr::v1;  // NOLINT

Region R(const std::string& caption, float x, float y, float w, float h, float score) {
  Region r;
  r.set_caption(caption);
  r.mutable_box()->set_x(x);
  r.mutable_box()->set_y(y);
  r.mutable_box()->set_w(w);
  r.mutable_box()->set_h(h);
  r.set_score(score);
  return r;
}

// Model directories of the build under test (CTest sets TTR_BUILD_DIR).
std::vector<std::string> ModelEnv() {
  const char* build = std::getenv("TTR_BUILD_DIR");
  const std::string models = std::string(build ? build : "build") + "/models";
  return {"TTR_LANGUAGE_MODELS_DIR=" + models, "TTR_CAPTIONING_MODELS_DIR=" + models};
}

// Both topologies are started once for the whole suite (model loading takes
// seconds) and stopped after it; each test uses its own robot id.
class StackConversationTest : public ::testing::TestWithParam<bool> {
 protected:
  struct Topology {
    std::vector<StartedServer> servers;
    std::unique_ptr<SessionService::Stub> stub;
  };
  static std::map<bool, Topology>& Topologies() {
    static auto* topologies = new std::map<bool, Topology>();
    return *topologies;
  }
  static void TearDownTestSuite() { Topologies().clear(); }

  static void Start(bool multi_process, Topology& t) {
    if (multi_process) {
      std::vector<std::string> env = ModelEnv();
      for (const char* name : {"captioning", "language", "grounding", "dialogue"}) {
        auto s = StartServer(std::string("ttr-") + name, {}, ModelEnv());
        ASSERT_TRUE(s.ok()) << name << ": " << s.status();
        std::string upper = name;
        for (char& c : upper) c = static_cast<char>(std::toupper(c));
        env.push_back("TTR_" + upper + "_ADDRESS=" + s->address());
        t.servers.push_back(std::move(*s));
      }
      auto session = StartServer("ttr-session", {}, env);
      ASSERT_TRUE(session.ok()) << session.status();
      t.servers.push_back(std::move(*session));
    } else {
      auto stack = StartServer("ttr-stack", {}, ModelEnv());
      ASSERT_TRUE(stack.ok()) << stack.status();
      t.servers.push_back(std::move(*stack));
    }
    auto channel = clients::InsecureChannel(t.servers.back().address());
    ASSERT_TRUE(clients::WaitUntilServing(*channel, {"ttr.v1.SessionService"}, absl::Seconds(60)).ok());
    t.stub = SessionService::NewStub(channel);
  }

  void SetUp() override {
    Topology& t = Topologies()[GetParam()];
    if (t.stub == nullptr) {
      t.servers.clear();
      Start(GetParam(), t);
    }
    ASSERT_NE(t.stub, nullptr);
    stub_ = t.stub.get();
    robot_ = std::string("e2e-") + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    for (char& c : robot_) {
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '-';
    }
    robot_ = robot_.substr(0, 64);
  }
  ResolveResponse Send(ResolveRequest request) {
    request.set_robot_id(robot_);
    request.set_turn(turn_);
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(20));
    ResolveResponse response;
    grpc::Status s = stub_->Resolve(&context, request, &response);
    EXPECT_TRUE(s.ok()) << s.error_code() << ": " << s.error_message();
    turn_ = response.turn();
    return response;
  }
  ResolveResponse Instruct(const std::string& text, const std::vector<Region>& regions) {
    ResolveRequest r;
    r.mutable_instruct()->set_instruction(text);
    if (!regions.empty()) {
      Scene* scene = r.mutable_instruct()->mutable_scene();
      for (const Region& region : regions) *scene->mutable_regions()->add_regions() = region;
      scene->mutable_image_size()->set_width(640);
      scene->mutable_image_size()->set_height(480);
    }
    return Send(r);
  }
  ResolveResponse Answer(const std::string& text) {
    ResolveRequest r;
    r.mutable_answer()->set_text(text);
    return Send(r);
  }

  SessionService::Stub* stub_ = nullptr;
  std::string robot_;
  int64_t turn_ = 0;
};

// The grounded object of the plan (the first argument carrying a candidate).
std::string GroundedCaption(const Plan& plan) {
  for (const auto& action : plan.actions()) {
    for (const auto& arg : action.arguments()) {
      if (arg.has_object()) return arg.object().caption();
    }
  }
  return "";
}

TEST_P(StackConversationTest, TwoCupsAskWhichOneAndTheAnswerGroundsIt) {
  ResolveResponse q = Instruct("bring me the cup from the kitchen",
                               {R("a red cup on the table", 92, 210, 58, 70, 0.93f),
                                R("a white cup", 388, 205, 60, 74, 0.9f),
                                R("a wooden table", 20, 180, 600, 260, 0.88f)});
  ASSERT_EQ(q.session_state(), SESSION_STATE_AWAITING_ANSWER) << q.DebugString();
  EXPECT_EQ(q.state(), AMBIGUITY_STATE_AA);
  EXPECT_FALSE(q.question().text().empty());
  EXPECT_EQ(q.question().expected_answer(), ANSWER_KIND_CHOICE);
  ResolveResponse r = Answer("the white one");
  ASSERT_EQ(r.session_state(), SESSION_STATE_GROUNDED) << r.DebugString();
  EXPECT_THAT(GroundedCaption(r.plan()), HasSubstr("white"));
  EXPECT_FALSE(r.say().empty());
}

TEST_P(StackConversationTest, AClearSceneIsGroundedWithoutAQuestion) {
  ResolveResponse r = Instruct("bring me the red cup",
                               {R("a red cup on the table", 92, 210, 58, 70, 0.93f),
                                R("a wooden table", 20, 180, 600, 260, 0.88f),
                                R("a green plant", 420, 150, 70, 120, 0.77f)});
  ASSERT_EQ(r.session_state(), SESSION_STATE_GROUNDED) << r.DebugString();
  EXPECT_EQ(r.state(), AMBIGUITY_STATE_NQ);
  EXPECT_THAT(GroundedCaption(r.plan()), HasSubstr("cup"));
  EXPECT_TRUE(r.plan().complete());
}

TEST_P(StackConversationTest, AWrongColourAsksAndNoThenANewDescriptionIsGroundedAgain) {
  ResolveResponse q = Instruct("bring me the green bottle",
                               {R("a blue plastic bottle", 120, 150, 40, 110, 0.9f),
                                R("a black laptop on the desk", 300, 220, 150, 100, 0.91f),
                                R("a white mug next to the laptop", 470, 240, 50, 60, 0.86f)});
  ASSERT_EQ(q.session_state(), SESSION_STATE_AWAITING_ANSWER) << q.DebugString();
  EXPECT_EQ(q.state(), AMBIGUITY_STATE_AM);
  ResolveResponse d = Answer("no");
  ASSERT_EQ(d.session_state(), SESSION_STATE_AWAITING_ANSWER) << d.DebugString();
  ResolveResponse r = Answer("the white mug next to the laptop");
  ASSERT_EQ(r.session_state(), SESSION_STATE_GROUNDED) << r.DebugString();
  EXPECT_THAT(GroundedCaption(r.plan()), HasSubstr("mug"));
}

TEST_P(StackConversationTest, InstructWithoutSceneWaitsAndCancelAborts) {
  ResolveResponse w = Instruct("bring me the red cup from the kitchen", {});
  ASSERT_EQ(w.session_state(), SESSION_STATE_AWAITING_SCENE) << w.DebugString();
  ASSERT_GT(w.plan().actions_size(), 0);
  EXPECT_EQ(w.plan().actions(0).type(), ACTION_TYPE_MOVE_TO);
  EXPECT_EQ(w.plan().actions(0).arguments(0).location().name(), "kitchen");
  ResolveRequest cancel;
  cancel.mutable_cancel()->set_reason("test over");
  ResolveResponse c = Send(cancel);
  EXPECT_EQ(c.session_state(), SESSION_STATE_ABORTED);
}

// "Grab the mug": a red cup on the left, a white cup in the middle and a laptop
// just right of the white cup; no caption links the cup and the laptop.
std::vector<Region> CupsAndLaptop() {
  return {R("a red cup", 60, 220, 50, 60, 0.92f), R("a white cup", 300, 215, 50, 62, 0.9f),
          R("a black laptop", 362, 180, 160, 100, 0.91f)};
}

// Spatial dialogue (issue 13): the answer picks a candidate by its relation to
// another region of the scene, read from the boxes (AskRequest/InterpretRequest
// scene_regions).
TEST_P(StackConversationTest, TheOneNextToTheLaptopIsTheWhiteCup) {
  ResolveResponse q = Instruct("grab the mug", CupsAndLaptop());
  ASSERT_EQ(q.session_state(), SESSION_STATE_AWAITING_ANSWER) << q.DebugString();
  EXPECT_EQ(q.state(), AMBIGUITY_STATE_AA);
  ResolveResponse r = Answer("the one next to the laptop");
  ASSERT_EQ(r.session_state(), SESSION_STATE_GROUNDED) << r.DebugString();
  EXPECT_THAT(GroundedCaption(r.plan()), HasSubstr("white"));
}

// One of dialogue's phrasings names an option by its landmark; the phrasing is
// drawn from the session's seed, so new sessions are started until one does (a
// miss in 40 would mean the phrasing is never chosen: 2/3 ^ 40 < 1e-7).
TEST_P(StackConversationTest, TheQuestionNamesTheLaptopAsALandmark) {
  const std::string base = robot_.substr(0, 56);
  ResolveResponse q;
  for (int i = 0; i < 40; ++i) {
    robot_ = base + "-" + std::to_string(i);
    turn_ = 0;
    q = Instruct("grab the mug", CupsAndLaptop());
    ASSERT_EQ(q.session_state(), SESSION_STATE_AWAITING_ANSWER) << q.DebugString();
    EXPECT_EQ(q.state(), AMBIGUITY_STATE_AA);
    if (q.question().text().find("laptop") != std::string::npos) break;
  }
  ASSERT_THAT(q.question().text(), HasSubstr("laptop"));
  ResolveResponse r = Answer("the one by the laptop");
  ASSERT_EQ(r.session_state(), SESSION_STATE_GROUNDED) << r.DebugString();
  EXPECT_THAT(GroundedCaption(r.plan()), HasSubstr("white"));
}

// Issue 14 item 5: words that name no object get a question, not a client error.
TEST_P(StackConversationTest, BringMeThatAsksWhichObject) {
  for (const char* said : {"bring me that", "bring me it", "bring me the"}) {
    turn_ = 0;
    ResolveResponse q = Instruct(said, {R("a red cup on the table", 92, 210, 58, 70, 0.93f),
                                        R("a wooden table", 20, 180, 600, 260, 0.88f)});
    ASSERT_EQ(q.session_state(), SESSION_STATE_AWAITING_ANSWER) << said << "\n" << q.DebugString();
    EXPECT_THAT(q.question().text(), HasSubstr("Which object do you mean?")) << said;
    EXPECT_EQ(q.question().expected_answer(), ANSWER_KIND_DESCRIPTION) << said;
    ResolveResponse r = Answer("the red cup");
    ASSERT_EQ(r.session_state(), SESSION_STATE_GROUNDED) << said << "\n" << r.DebugString();
    EXPECT_THAT(GroundedCaption(r.plan()), HasSubstr("red cup")) << said;
  }
}

INSTANTIATE_TEST_SUITE_P(Topologies, StackConversationTest, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "MultiProcess" : "Embedded"; });

}  // namespace
