// End-to-end: the embedded stack and the multi-process stack, started as real
// processes on free loopback ports, checked through real clients (health,
// reflection, one RPC per service, bad requests, SIGTERM).
#include <signal.h>

#include <string>
#include <vector>

#include "clients/grpc_tools.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/common/subprocess.h"
#include "ttr/v1/captioning.grpc.pb.h"
#include "ttr/v1/dialogue.grpc.pb.h"
#include "ttr/v1/grounding.grpc.pb.h"
#include "ttr/v1/language.grpc.pb.h"
#include "ttr/v1/session.grpc.pb.h"

namespace {

using ::testing::HasSubstr;
using ::testing::IsSupersetOf;
using testing_util::StartedServer;
using testing_util::StartServer;

const std::vector<std::string> kServices = {
    "ttr.v1.CaptioningService", "ttr.v1.LanguageService", "ttr.v1.GroundingService",
    "ttr.v1.DialogueService", "ttr.v1.SessionService"};

// An RPC either answers or says what is missing; never an empty UNIMPLEMENTED.
void ExpectAnswerOrUnimplemented(const grpc::Status& status, const std::string& rpc) {
  if (status.ok()) return;
  EXPECT_EQ(status.error_code(), grpc::StatusCode::UNIMPLEMENTED)
      << rpc << ": " << status.error_message();
  EXPECT_FALSE(status.error_message().empty()) << rpc;
}

std::unique_ptr<grpc::ClientContext> Context() {
  auto context = std::make_unique<grpc::ClientContext>();
  context->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
  return context;
}

// One topology: the address of each service (all the same for ttr-stack).
struct Topology {
  std::vector<StartedServer> servers;
  std::string captioning, language, grounding, dialogue, session;
};

Topology StartEmbedded() {
  Topology t;
  auto stack = StartServer("ttr-stack");
  EXPECT_TRUE(stack.ok()) << stack.status();
  if (!stack.ok()) return t;
  t.captioning = t.language = t.grounding = t.dialogue = t.session = stack->address();
  t.servers.push_back(std::move(*stack));
  return t;
}

Topology StartMultiProcess() {
  Topology t;
  std::vector<std::string*> slots = {&t.captioning, &t.language, &t.grounding, &t.dialogue};
  std::vector<std::string> names = {"ttr-captioning", "ttr-language", "ttr-grounding",
                                    "ttr-dialogue"};
  for (size_t i = 0; i < names.size(); ++i) {
    auto s = StartServer(names[i]);
    EXPECT_TRUE(s.ok()) << names[i] << ": " << s.status();
    if (!s.ok()) return t;
    *slots[i] = s->address();
    t.servers.push_back(std::move(*s));
  }
  // Addresses through the environment, as the compose file and deploy/local do.
  auto session = StartServer(
      "ttr-session", {},
      {"TTR_CAPTIONING_ADDRESS=" + t.captioning, "TTR_LANGUAGE_ADDRESS=" + t.language,
       "TTR_GROUNDING_ADDRESS=" + t.grounding, "TTR_DIALOGUE_ADDRESS=" + t.dialogue});
  EXPECT_TRUE(session.ok()) << session.status();
  if (!session.ok()) return t;
  t.session = session->address();
  t.servers.push_back(std::move(*session));
  return t;
}

class StackTest : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override {
    topology_ = GetParam() ? StartMultiProcess() : StartEmbedded();
    ASSERT_FALSE(topology_.session.empty());
  }
  Topology topology_;
};

TEST_P(StackTest, EveryServiceReportsServing) {
  std::vector<std::pair<std::string, std::string>> checks = {
      {topology_.captioning, kServices[0]}, {topology_.language, kServices[1]},
      {topology_.grounding, kServices[2]},  {topology_.dialogue, kServices[3]},
      {topology_.session, kServices[4]}};
  for (const auto& [address, name] : checks) {
    auto channel = clients::InsecureChannel(address);
    EXPECT_TRUE(clients::WaitUntilServing(*channel, {name, ""}, absl::Seconds(20)).ok()) << name;
    auto status = clients::CheckHealth(*channel, name);
    ASSERT_TRUE(status.ok()) << status.status();
    EXPECT_EQ(*status, "SERVING") << name;
  }
}

TEST_P(StackTest, ReflectionListsTheServices) {
  std::vector<std::string> expected;
  if (GetParam()) {
    // Each process lists its own service.
    std::vector<std::string> addresses = {topology_.captioning, topology_.language,
                                          topology_.grounding, topology_.dialogue,
                                          topology_.session};
    for (size_t i = 0; i < addresses.size(); ++i) {
      auto names = clients::ListServicesByReflection(*clients::InsecureChannel(addresses[i]));
      ASSERT_TRUE(names.ok()) << names.status();
      EXPECT_THAT(*names, IsSupersetOf({kServices[i], std::string("grpc.health.v1.Health")}));
    }
    return;
  }
  auto channel = clients::InsecureChannel(topology_.session);
  auto names = clients::ListServicesByReflection(*channel);
  ASSERT_TRUE(names.ok()) << names.status();
  EXPECT_THAT(*names, IsSupersetOf(kServices));
  auto methods = clients::ListMethodsByReflection(*channel, "ttr.v1.SessionService");
  ASSERT_TRUE(methods.ok()) << methods.status();
  EXPECT_THAT(*methods, IsSupersetOf({std::string("Resolve"), std::string("GetSession")}));
}

TEST_P(StackTest, OneCallPerServiceAnswersOrSaysWhatIsMissing) {
  {
    auto stub = ttr::v1::CaptioningService::NewStub(clients::InsecureChannel(topology_.captioning));
    ttr::v1::CaptionRequest req;
    auto* region = req.mutable_scene()->mutable_regions()->add_regions();
    region->set_caption("a red cup on the table");
    region->mutable_box()->set_w(40);
    region->mutable_box()->set_h(50);
    ttr::v1::CaptionResponse resp;
    grpc::Status s = stub->Caption(Context().get(), req, &resp);
    ExpectAnswerOrUnimplemented(s, "Caption");
    if (s.ok()) {
      ASSERT_GE(resp.regions_size(), 1);
    }
  }
  {
    auto stub = ttr::v1::LanguageService::NewStub(clients::InsecureChannel(topology_.language));
    ttr::v1::ParseInstructionRequest req;
    req.set_text("bring me the red cup from the kitchen");
    ttr::v1::ParseInstructionResponse resp;
    ExpectAnswerOrUnimplemented(stub->ParseInstruction(Context().get(), req, &resp),
                                "ParseInstruction");
  }
  {
    auto stub = ttr::v1::GroundingService::NewStub(clients::InsecureChannel(topology_.grounding));
    // An annotated argument ("cup" as the object) on an empty scene: nothing is there.
    ttr::v1::GroundRequest req;
    ttr::v1::AnnotatedPhrase* arg = req.mutable_argument();
    arg->set_text("the cup");
    arg->set_object_head("cup");
    ttr::v1::Token* the = arg->add_tokens();
    the->set_text("the");
    the->set_lemma("the");
    the->set_semantic_class(ttr::v1::SEMANTIC_CLASS_OTHER);
    ttr::v1::Token* cup = arg->add_tokens();
    cup->set_text("cup");
    cup->set_lemma("cup");
    cup->set_pos("n");
    cup->set_semantic_class(ttr::v1::SEMANTIC_CLASS_OBJECT);
    ttr::v1::GroundResponse resp;
    grpc::Status s = stub->Ground(Context().get(), req, &resp);
    ExpectAnswerOrUnimplemented(s, "Ground");
    if (s.ok()) {
      EXPECT_EQ(resp.state(), ttr::v1::AMBIGUITY_STATE_NF);
    }
  }
  {
    auto stub = ttr::v1::DialogueService::NewStub(clients::InsecureChannel(topology_.dialogue));
    ttr::v1::AskRequest req;
    req.set_state(ttr::v1::AMBIGUITY_STATE_NF);
    req.mutable_argument()->set_text("the red cup");
    ttr::v1::AskResponse resp;
    ExpectAnswerOrUnimplemented(stub->Ask(Context().get(), req, &resp), "Ask");
  }
  {
    auto stub = ttr::v1::SessionService::NewStub(clients::InsecureChannel(topology_.session));
    ttr::v1::ResolveRequest req;
    req.set_robot_id("robot-1");
    req.mutable_instruct()->set_instruction("bring me the red cup");
    ttr::v1::ResolveResponse resp;
    grpc::Status s = stub->Resolve(Context().get(), req, &resp);
    EXPECT_TRUE(s.ok()) << "Resolve: " << s.error_message();
    EXPECT_EQ(resp.turn(), 1);
    EXPECT_FALSE(resp.say().empty());
  }
}

TEST_P(StackTest, BadRequestsGetInvalidArgumentNamingTheField) {
  auto stub = ttr::v1::SessionService::NewStub(clients::InsecureChannel(topology_.session));
  struct Case {
    std::string robot_id, instruction, field;
  };
  std::vector<Case> cases = {{"", "bring me the cup", "robot_id"},
                             {"robot-1", std::string(1 << 20, 'a'), "instruct.instruction"},
                             {"robot-1", "bring me the \xff\xfe cup", "instruct.instruction"}};
  for (const Case& c : cases) {
    ttr::v1::ResolveRequest req;
    req.set_robot_id(c.robot_id);
    req.mutable_instruct()->set_instruction(c.instruction);
    ttr::v1::ResolveResponse resp;
    grpc::Status s = stub->Resolve(Context().get(), req, &resp);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << c.field;
    EXPECT_THAT(s.error_message(), HasSubstr(c.field));
  }
  auto language = ttr::v1::LanguageService::NewStub(clients::InsecureChannel(topology_.language));
  ttr::v1::AnnotateRequest req;
  req.add_phrases("a red cup");
  req.add_phrases("");
  ttr::v1::AnnotateResponse resp;
  grpc::Status s = language->Annotate(Context().get(), req, &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("phrases[1]"));
}

TEST_P(StackTest, SigtermExitsCleanly) {
  for (StartedServer& server : topology_.servers) server.process->Signal(SIGTERM);
  for (StartedServer& server : topology_.servers) {
    auto code = server.process->WaitForExit(absl::Seconds(15));
    ASSERT_TRUE(code.ok()) << code.status();
    EXPECT_EQ(*code, 0) << server.process->Output();
    EXPECT_THAT(server.process->Output(), HasSubstr("stopped cleanly"));
  }
}

INSTANTIATE_TEST_SUITE_P(Topologies, StackTest, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "MultiProcess" : "Embedded"; });

}  // namespace
