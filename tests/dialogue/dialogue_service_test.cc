// The Ask and Interpret RPCs against an in-process server on an OS-picked port:
// answers, and INVALID_ARGUMENT naming the field for bad requests.
#include "services/dialogue/dialogue_service.h"

#include <cmath>
#include <limits>

#include <grpcpp/grpcpp.h>

#include "common/server.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace dialogue {
namespace {

using ::testing::HasSubstr;

class DialogueServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    DialogueOptions options;
    options.ask.max_candidates = 4;
    service_ = std::make_unique<DialogueServiceImpl>(options);
    common::ServerOptions server_options;
    server_options.address = "127.0.0.1:0";
    auto server =
        common::GrpcServer::Start(server_options, {service_.get()}, {"ttr.v1.DialogueService"});
    ASSERT_TRUE(server.ok()) << server.status();
    server_ = *std::move(server);
    stub_ = ttr::v1::DialogueService::NewStub(
        grpc::CreateChannel(server_->bound_address(), grpc::InsecureChannelCredentials()));
  }
  void TearDown() override {
    if (server_) server_->Shutdown();
  }

  static void AddCandidate(google::protobuf::RepeatedPtrField<ttr::v1::Candidate>* list,
                           const std::string& caption, float x) {
    ttr::v1::Candidate* c = list->Add();
    c->set_caption(caption);
    c->mutable_box()->set_x(x);
    c->mutable_box()->set_y(200);
    c->mutable_box()->set_w(50);
    c->mutable_box()->set_h(60);
  }

  static ttr::v1::AskRequest RedWhiteAsk() {
    ttr::v1::AskRequest req;
    req.set_state(ttr::v1::AMBIGUITY_STATE_AA);
    req.mutable_argument()->set_text("the cup");
    AddCandidate(req.mutable_candidates(), "a red cup", 80);
    AddCandidate(req.mutable_candidates(), "a white cup", 300);
    req.set_seed(3);
    return req;
  }

  grpc::Status Ask(const ttr::v1::AskRequest& req, ttr::v1::AskResponse* resp) {
    grpc::ClientContext ctx;
    return stub_->Ask(&ctx, req, resp);
  }
  grpc::Status Interpret(const ttr::v1::InterpretRequest& req, ttr::v1::InterpretResponse* resp) {
    grpc::ClientContext ctx;
    return stub_->Interpret(&ctx, req, resp);
  }

  // Asks RedWhiteAsk() and builds an Interpret request for `answer` over it.
  ttr::v1::InterpretRequest AnswerTo(const std::string& answer) {
    ttr::v1::AskRequest ask = RedWhiteAsk();
    ttr::v1::AskResponse asked;
    EXPECT_TRUE(Ask(ask, &asked).ok());
    ttr::v1::InterpretRequest req;
    req.set_answer(answer);
    *req.mutable_question() = asked.question();
    *req.mutable_candidates() = ask.candidates();
    *req.mutable_argument() = ask.argument();
    return req;
  }

  std::unique_ptr<DialogueServiceImpl> service_;
  std::unique_ptr<common::GrpcServer> server_;
  std::unique_ptr<ttr::v1::DialogueService::Stub> stub_;
};

TEST_F(DialogueServiceTest, AskReturnsTheQuestionWithOptions) {
  ttr::v1::AskResponse resp;
  ASSERT_TRUE(Ask(RedWhiteAsk(), &resp).ok());
  EXPECT_EQ(resp.question().text(), "I see a red cup and a white cup. Which one did you mean?");
  EXPECT_EQ(resp.question().expected_answer(), ttr::v1::ANSWER_KIND_CHOICE);
  EXPECT_EQ(resp.question().state(), ttr::v1::AMBIGUITY_STATE_AA);
  ASSERT_EQ(resp.question().options_size(), 2);
  EXPECT_EQ(resp.question().options(1).candidate_index(), 1);
  EXPECT_EQ(resp.question().options(1).label(), "white cup");
  EXPECT_FALSE(resp.has_acknowledgement());
}

TEST_F(DialogueServiceTest, AskAgainUsesOtherWords) {
  ttr::v1::AskRequest req = RedWhiteAsk();
  req.set_attempt(1);
  ttr::v1::AskResponse resp;
  ASSERT_TRUE(Ask(req, &resp).ok());
  EXPECT_EQ(resp.question().text(),
            "There's a red cup and a white cup here. Which one do you want?");
  EXPECT_EQ(resp.question().phrasing(), 1);
}

TEST_F(DialogueServiceTest, AskForNoQuestionAcknowledges) {
  ttr::v1::AskRequest req;
  req.set_state(ttr::v1::AMBIGUITY_STATE_NQ);
  req.set_task(ttr::v1::TASK_TYPE_BRINGING);
  req.mutable_argument()->set_text("the red cup");
  req.set_seed(3);
  AddCandidate(req.mutable_candidates(), "a red cup", 80);
  ttr::v1::AskResponse resp;
  ASSERT_TRUE(Ask(req, &resp).ok());
  EXPECT_EQ(resp.acknowledgement(), "OK, I'll bring the red cup.");
  EXPECT_FALSE(resp.has_question());
}

TEST_F(DialogueServiceTest, AskUsesGivenAttributesOverTheCaption) {
  ttr::v1::AskRequest req;
  req.set_state(ttr::v1::AMBIGUITY_STATE_IMA);
  req.mutable_argument()->set_object_head("cup");
  req.set_seed(3);
  AddCandidate(req.mutable_candidates(), "something", 80);
  req.mutable_candidates(0)->set_object_head("mug");
  ttr::v1::Attribute* a = req.mutable_candidates(0)->add_attributes();
  a->set_text("red and white");
  a->set_kind(ttr::v1::ATTRIBUTE_KIND_COLOUR);
  ttr::v1::AskResponse resp;
  ASSERT_TRUE(Ask(req, &resp).ok());
  EXPECT_EQ(resp.question().text(), "I see a red and white mug. Should I continue?");
}

TEST_F(DialogueServiceTest, AskRejectsUnspecifiedState) {
  ttr::v1::AskRequest req = RedWhiteAsk();
  req.clear_state();
  ttr::v1::AskResponse resp;
  grpc::Status s = Ask(req, &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("state"));
}

TEST_F(DialogueServiceTest, AskRejectsTooManyCandidates) {
  ttr::v1::AskRequest req = RedWhiteAsk();
  AddCandidate(req.mutable_candidates(), "a blue cup", 400);
  AddCandidate(req.mutable_candidates(), "a green cup", 500);
  ttr::v1::AskResponse resp;
  EXPECT_TRUE(Ask(req, &resp).ok());  // 4 = the limit
  AddCandidate(req.mutable_candidates(), "a pink cup", 600);
  grpc::Status s = Ask(req, &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(s.error_message(), "candidates: 5 exceeds the limit of 4");
}

TEST_F(DialogueServiceTest, AskRejectsInvalidUtf8Caption) {
  ttr::v1::AskRequest req = RedWhiteAsk();
  req.mutable_candidates(1)->set_caption("a \xff cup");
  ttr::v1::AskResponse resp;
  grpc::Status s = Ask(req, &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("candidates[1].caption"));
}

TEST_F(DialogueServiceTest, AskRejectsNanBox) {
  ttr::v1::AskRequest req = RedWhiteAsk();
  req.mutable_candidates(0)->mutable_box()->set_w(std::numeric_limits<float>::quiet_NaN());
  ttr::v1::AskResponse resp;
  grpc::Status s = Ask(req, &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("candidates[0].box"));
}

TEST_F(DialogueServiceTest, AskRejectsNegativeAttempt) {
  ttr::v1::AskRequest req = RedWhiteAsk();
  req.set_attempt(-1);
  ttr::v1::AskResponse resp;
  grpc::Status s = Ask(req, &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("attempt"));
}

TEST_F(DialogueServiceTest, InterpretSelectsByAttribute) {
  ttr::v1::InterpretResponse resp;
  ASSERT_TRUE(Interpret(AnswerTo("the white one"), &resp).ok());
  EXPECT_EQ(resp.act(), ttr::v1::ANSWER_ACT_SELECT);
  EXPECT_EQ(resp.choice(), 1);
  EXPECT_GT(resp.confidence(), 0.5f);
}

TEST_F(DialogueServiceTest, InterpretRephraseCarriesTheNewDescription) {
  ttr::v1::InterpretResponse resp;
  ASSERT_TRUE(Interpret(AnswerTo("no, the mug next to the laptop"), &resp).ok());
  EXPECT_EQ(resp.act(), ttr::v1::ANSWER_ACT_REPHRASE);
  EXPECT_EQ(resp.choice(), -1);
  EXPECT_EQ(resp.new_description(), "the mug next to the laptop");
}

TEST_F(DialogueServiceTest, InterpretAbortAndUnclear) {
  ttr::v1::InterpretResponse resp;
  ASSERT_TRUE(Interpret(AnswerTo("forget it"), &resp).ok());
  EXPECT_EQ(resp.act(), ttr::v1::ANSWER_ACT_ABORT);
  ASSERT_TRUE(Interpret(AnswerTo("hmm"), &resp).ok());
  EXPECT_EQ(resp.act(), ttr::v1::ANSWER_ACT_UNCLEAR);
}

TEST_F(DialogueServiceTest, InterpretRejectsEmptyAnswer) {
  ttr::v1::InterpretResponse resp;
  grpc::Status s = Interpret(AnswerTo("   "), &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("answer"));
}

TEST_F(DialogueServiceTest, InterpretRejectsAnswerOverTheLimit) {
  ttr::v1::InterpretResponse resp;
  EXPECT_TRUE(Interpret(AnswerTo(std::string(2000, 'a')), &resp).ok());
  grpc::Status s = Interpret(AnswerTo(std::string(2001, 'a')), &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("answer"));
  EXPECT_THAT(s.error_message(), HasSubstr("2000"));
}

TEST_F(DialogueServiceTest, InterpretRejectsInvalidUtf8) {
  ttr::v1::InterpretResponse resp;
  grpc::Status s = Interpret(AnswerTo("the \xc3\x28 one"), &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("answer"));
}

TEST_F(DialogueServiceTest, InterpretRejectsOptionOutsideTheCandidates) {
  ttr::v1::InterpretRequest req = AnswerTo("the white one");
  req.mutable_question()->mutable_options(1)->set_candidate_index(2);
  ttr::v1::InterpretResponse resp;
  grpc::Status s = Interpret(req, &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(s.error_message(),
            "question.options[1].candidate_index: 2 is outside the 2 candidates");
  req.mutable_question()->mutable_options(1)->set_candidate_index(-1);
  EXPECT_EQ(Interpret(req, &resp).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
}

TEST_F(DialogueServiceTest, InterpretRejectsInvalidUtf8InTheAnnotation) {
  ttr::v1::InterpretRequest req = AnswerTo("the white one");
  req.mutable_annotated_answer()->add_tokens()->set_text("\xff");
  ttr::v1::InterpretResponse resp;
  grpc::Status s = Interpret(req, &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("annotated_answer.tokens[0].text"));
}

TEST_F(DialogueServiceTest, InterpretUsesTheAnnotatedAnswer) {
  ttr::v1::InterpretRequest req = AnswerTo("mauve");
  ttr::v1::InterpretResponse without;
  ASSERT_TRUE(Interpret(req, &without).ok());
  EXPECT_EQ(without.act(), ttr::v1::ANSWER_ACT_UNCLEAR);
  req.mutable_annotated_answer()->set_text("mauve");
  ttr::v1::Attribute* a = req.mutable_annotated_answer()->add_attributes();
  a->set_text("mauve");
  a->set_kind(ttr::v1::ATTRIBUTE_KIND_COLOUR);
  ttr::v1::InterpretResponse resp;
  ASSERT_TRUE(Interpret(req, &resp).ok());
  EXPECT_EQ(resp.act(), ttr::v1::ANSWER_ACT_REPHRASE);
  EXPECT_EQ(resp.new_description(), "the mauve cup");
}


// --- scene_regions: landmarks for questions and answers, validated like every region list.

void AddRegion(google::protobuf::RepeatedPtrField<ttr::v1::Region>* list, const std::string& caption,
               float x, float y, float w, float h) {
  ttr::v1::Region* r = list->Add();
  r->set_caption(caption);
  r->mutable_box()->set_x(x);
  r->mutable_box()->set_y(y);
  r->mutable_box()->set_w(w);
  r->mutable_box()->set_h(h);
}

// The red and white cups of RedWhiteAsk() and a laptop just right of the white cup.
void AddCupsAndLaptop(google::protobuf::RepeatedPtrField<ttr::v1::Region>* list) {
  AddRegion(list, "a red cup", 80, 200, 50, 60);
  AddRegion(list, "a white cup", 300, 200, 50, 60);
  AddRegion(list, "a laptop", 370, 170, 160, 100);
}

TEST_F(DialogueServiceTest, InterpretSelectsByALandmarkInTheScene) {
  ttr::v1::InterpretRequest req = AnswerTo("the one next to the laptop");
  AddCupsAndLaptop(req.mutable_scene_regions());
  ttr::v1::InterpretResponse resp;
  ASSERT_TRUE(Interpret(req, &resp).ok());
  EXPECT_EQ(resp.act(), ttr::v1::ANSWER_ACT_SELECT);
  EXPECT_EQ(resp.choice(), 1);
}

TEST_F(DialogueServiceTest, AskRejectsTooManySceneRegions) {
  ttr::v1::AskRequest req = RedWhiteAsk();
  for (int i = 0; i < 10000; ++i) AddRegion(req.mutable_scene_regions(), "a cup", i, 0, 5, 5);
  ttr::v1::AskResponse resp;
  EXPECT_TRUE(Ask(req, &resp).ok());  // 10000 = the limit
  AddRegion(req.mutable_scene_regions(), "a cup", 1, 1, 5, 5);
  grpc::Status s = Ask(req, &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("scene_regions"));
  EXPECT_THAT(s.error_message(), HasSubstr("10001 regions exceeds the limit of 10000"));
}

TEST_F(DialogueServiceTest, InterpretRejectsTooManySceneRegions) {
  ttr::v1::InterpretRequest req = AnswerTo("the red one");
  for (int i = 0; i < 10001; ++i) AddRegion(req.mutable_scene_regions(), "a cup", i, 0, 5, 5);
  ttr::v1::InterpretResponse resp;
  grpc::Status s = Interpret(req, &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("scene_regions"));
  EXPECT_THAT(s.error_message(), HasSubstr("limit of 10000"));
}

TEST_F(DialogueServiceTest, RejectsInvalidUtf8InASceneCaption) {
  ttr::v1::AskRequest ask = RedWhiteAsk();
  AddCupsAndLaptop(ask.mutable_scene_regions());
  ask.mutable_scene_regions(2)->set_caption("a \xff laptop");
  ttr::v1::AskResponse asked;
  grpc::Status s = Ask(ask, &asked);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("scene_regions[2].caption"));
  ttr::v1::InterpretRequest req = AnswerTo("the red one");
  AddCupsAndLaptop(req.mutable_scene_regions());
  req.mutable_scene_regions(0)->set_caption(std::string(501, 'a'));
  ttr::v1::InterpretResponse resp;
  s = Interpret(req, &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("scene_regions[0].caption"));
}

TEST_F(DialogueServiceTest, RejectsASceneRegionWithoutAValidBox) {
  ttr::v1::AskRequest req = RedWhiteAsk();
  AddCupsAndLaptop(req.mutable_scene_regions());
  req.mutable_scene_regions(1)->mutable_box()->set_w(0);
  ttr::v1::AskResponse resp;
  grpc::Status s = Ask(req, &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("scene_regions[1].box"));
}

TEST_F(DialogueServiceTest, RejectsRegionIndicesOutsideTheScene) {
  ttr::v1::AskRequest req = RedWhiteAsk();
  AddCupsAndLaptop(req.mutable_scene_regions());
  req.mutable_candidates(1)->add_region_indices(3);
  ttr::v1::AskResponse resp;
  grpc::Status s = Ask(req, &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(s.error_message(),
            "candidates[1].region_indices[0]: 3 is outside the 3 scene_regions");
}

}  // namespace
}  // namespace dialogue
