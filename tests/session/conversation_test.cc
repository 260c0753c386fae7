// Resolve conversations through a real SessionServiceImpl served on a loopback
// port, with scripted fake captioning, language, grounding and dialogue services
// (tests/session/fake_backends.h): every ambiguity state, every answer act, the
// final plan or abort, turn-number errors, idempotent retries and TTL expiry.
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "services/session/resolver.h"
#include "tests/session/fake_backends.h"

namespace {

using ::testing::HasSubstr;
using testing_util::MakeCandidate;
using testing_util::MakeRegion;
using testing_util::Meaning;
using testing_util::SessionHarness;
using namespace ttr::v1;  // NOLINT: the test reads like the protocol.

constexpr char kBring[] = "bring me the red cup from the kitchen";

Task BringTask() {
  Task t;
  t.set_type(TASK_TYPE_BRINGING);
  auto add = [&t](Role role, const std::string& text) {
    Argument* a = t.add_arguments();
    a->set_role(role);
    a->set_text(text);
  };
  add(ROLE_BENEFICIARY, "me");
  add(ROLE_OBJECT, "the red cup");
  add(ROLE_SOURCE, "from the kitchen");
  return t;
}

GroundResponse Grounding(AmbiguityState state, std::vector<Candidate> candidates, int grounded = -1) {
  GroundResponse g;
  g.set_state(state);
  for (auto& c : candidates) *g.add_candidates() = c;
  g.set_grounded_index(grounded);
  return g;
}

Scene TwoCupScene() {
  Scene scene;
  *scene.mutable_regions()->add_regions() = MakeRegion("a red cup", 10, 10, 40, 50);
  *scene.mutable_regions()->add_regions() = MakeRegion("a blue cup", 200, 10, 40, 50);
  scene.mutable_image_size()->set_width(640);
  scene.mutable_image_size()->set_height(480);
  return scene;
}

ResolveRequest InstructRequest(int64_t turn, bool with_scene, const std::string& robot = "r1") {
  ResolveRequest r;
  r.set_robot_id(robot);
  r.set_turn(turn);
  r.mutable_instruct()->set_instruction(kBring);
  if (with_scene) *r.mutable_instruct()->mutable_scene() = TwoCupScene();
  return r;
}

ResolveRequest AnswerRequest(int64_t turn, const std::string& text, const std::string& robot = "r1") {
  ResolveRequest r;
  r.set_robot_id(robot);
  r.set_turn(turn);
  r.mutable_answer()->set_text(text);
  return r;
}

ResolveRequest ObserveRequest(int64_t turn) {
  ResolveRequest r;
  r.set_robot_id("r1");
  r.set_turn(turn);
  *r.mutable_observe()->mutable_scene() = TwoCupScene();
  return r;
}

session::DeploymentMap HomeMap() {
  session::MapArea kitchen;
  kitchen.name = "kitchen";
  kitchen.x = 4.2;
  kitchen.y = 1.5;
  session::MapArea hall;
  hall.name = "hallway";
  hall.aliases = {"corridor"};
  return session::DeploymentMap({kitchen, hall});
}

class ConversationTest : public ::testing::Test {
 protected:
  ConversationTest() : h_(session::SessionServiceOptions{}, nullptr, HomeMap()) {}
  void SetUp() override {
    ASSERT_TRUE(h_.start_status.ok()) << h_.start_status;
    h_.language.tasks[kBring] = BringTask();
  }
  // Scripts grounding for the argument "the red cup".
  void GroundsAs(GroundResponse g, const std::string& description = "the red cup") {
    h_.grounding.scripts[description] = std::move(g);
  }
  void Means(const std::string& answer, InterpretResponse meaning) {
    h_.dialogue.meanings[answer] = std::move(meaning);
  }
  ResolveResponse Ok(const ResolveRequest& request) {
    ResolveResponse response;
    grpc::Status s = h_.Resolve(request, &response);
    EXPECT_TRUE(s.ok()) << s.error_code() << ": " << s.error_message();
    return response;
  }
  SessionHarness h_;
};

// The plan's action types in order.
std::vector<ActionType> Actions(const Plan& plan) {
  std::vector<ActionType> types;
  for (const auto& a : plan.actions()) types.push_back(a.type());
  return types;
}

TEST_F(ConversationTest, InstructWithoutSceneAwaitsSceneWithThePlan) {
  ResolveResponse r = Ok(InstructRequest(0, false));
  EXPECT_EQ(r.turn(), 1);
  EXPECT_EQ(r.session_state(), SESSION_STATE_AWAITING_SCENE);
  EXPECT_EQ(r.say(), "OK, I'll look for the red cup in the kitchen.");
  ASSERT_TRUE(r.has_plan());
  EXPECT_THAT(Actions(r.plan()),
              ::testing::ElementsAre(ACTION_TYPE_MOVE_TO, ACTION_TYPE_LOCALIZE, ACTION_TYPE_PICK_UP,
                                     ACTION_TYPE_MOVE_TO, ACTION_TYPE_HAND_OVER));
  const ActionArgument& kitchen = r.plan().actions(0).arguments(0);
  EXPECT_EQ(kitchen.role(), ROLE_SOURCE);
  EXPECT_TRUE(kitchen.grounded());
  EXPECT_EQ(kitchen.location().name(), "kitchen");
  EXPECT_DOUBLE_EQ(kitchen.location().x(), 4.2);
  EXPECT_FALSE(r.plan().actions(1).arguments(0).grounded());  // The cup waits for a scene.
  EXPECT_FALSE(r.plan().complete());
  EXPECT_EQ(h_.grounding.calls, 0);
}

TEST_F(ConversationTest, NqGroundsTheObjectAndReplansFromWhereItWasSeen) {
  GroundsAs(Grounding(AMBIGUITY_STATE_NQ, {MakeCandidate("red cup", 10)}, 0));
  ResolveResponse first = Ok(InstructRequest(0, false));
  ResolveResponse r = Ok(ObserveRequest(first.turn()));
  EXPECT_EQ(r.turn(), 2);
  EXPECT_EQ(r.session_state(), SESSION_STATE_GROUNDED);
  EXPECT_EQ(r.state(), AMBIGUITY_STATE_NQ);
  EXPECT_EQ(r.say(), "OK, I'll take the red cup.");
  // Re-planned from the kitchen: no MOVE_TO the kitchen any more.
  EXPECT_THAT(Actions(r.plan()), ::testing::ElementsAre(ACTION_TYPE_LOCALIZE, ACTION_TYPE_PICK_UP,
                                                        ACTION_TYPE_MOVE_TO, ACTION_TYPE_HAND_OVER));
  const ActionArgument& cup = r.plan().actions(1).arguments(0);
  EXPECT_TRUE(cup.grounded());
  EXPECT_EQ(cup.object().caption(), "red cup");
  EXPECT_FLOAT_EQ(cup.object().box().x(), 10);
  EXPECT_TRUE(r.plan().complete());
  // The description and both captions were annotated in one batch, without
  // vectors (grounding computes them), as the scene arrived; Ground got every
  // phrase annotated, and no dense vector crossed a service boundary.
  const ttr::v1::GroundRequest& ground = h_.grounding.last_request;
  ASSERT_EQ(h_.language.annotate_requests.size(), 1u);
  EXPECT_THAT(h_.language.annotate_requests[0].phrases(),
              ::testing::ElementsAre(ground.argument().text(), "a red cup", "a blue cup"));
  EXPECT_FALSE(h_.language.annotate_requests[0].with_vectors());
  ASSERT_EQ(ground.regions_size(), 2);
  EXPECT_EQ(ground.argument().class_vectors_size(), 0);
  EXPECT_GT(ground.argument().tokens_size(), 0);
  for (const auto& region : ground.regions()) {
    EXPECT_EQ(region.caption().text(), region.region().caption());
    EXPECT_EQ(region.caption().class_vectors_size(), 0);
    EXPECT_GT(region.caption().tokens_size(), 0);
  }
  EXPECT_EQ(ground.image_size().width(), 640);
}

TEST_F(ConversationTest, RepeatedCaptionsAreAnnotatedOnceAndEveryRegionGetsItsAnnotation) {
  GroundsAs(Grounding(AMBIGUITY_STATE_NQ, {MakeCandidate("red cup", 10)}, 0));
  ResolveResponse first = Ok(InstructRequest(0, false));
  ResolveRequest observe = ObserveRequest(first.turn());
  ttr::v1::RegionList* regions = observe.mutable_observe()->mutable_scene()->mutable_regions();
  *regions->add_regions() = MakeRegion("a red cup", 300, 10, 40, 50);  // Same text as region 0.
  *regions->add_regions() = MakeRegion("", 400, 10, 40, 50);           // No caption.
  Ok(observe);
  // Early batch: the description and the two distinct non-empty captions; then "".
  const ttr::v1::GroundRequest& ground = h_.grounding.last_request;
  std::vector<ttr::v1::AnnotateRequest> calls = h_.language.annotate_requests;
  ASSERT_EQ(calls.size(), 2u);
  if (calls[0].phrases_size() < calls[1].phrases_size()) std::swap(calls[0], calls[1]);
  EXPECT_THAT(calls[0].phrases(),
              ::testing::ElementsAre(ground.argument().text(), "a red cup", "a blue cup"));
  EXPECT_THAT(calls[1].phrases(), ::testing::ElementsAre(""));
  ASSERT_EQ(ground.regions_size(), 4);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(ground.regions(i).caption().text(), ground.regions(i).region().caption()) << i;
    EXPECT_GT(ground.regions(i).caption().tokens_size(), 0) << i;
  }
  EXPECT_EQ(ground.regions(3).caption().text(), "");
  EXPECT_FLOAT_EQ(ground.regions(2).region().box().x(), 300);
}

TEST_F(ConversationTest, InstructWithASceneAnnotatesTheCaptionsWhileParsing) {
  GroundsAs(Grounding(AMBIGUITY_STATE_NQ, {MakeCandidate("red cup", 10)}, 0));
  ResolveResponse r = Ok(InstructRequest(0, true));
  EXPECT_EQ(r.session_state(), SESSION_STATE_GROUNDED);
  // The captions went out with the scene; the description came back annotated
  // with the parse ("the red cup" from the object span), so one Annotate call.
  ASSERT_EQ(h_.language.annotate_requests.size(), 1u);
  EXPECT_THAT(h_.language.annotate_requests[0].phrases(),
              ::testing::ElementsAre("a red cup", "a blue cup"));
  const ttr::v1::GroundRequest& ground = h_.grounding.last_request;
  EXPECT_EQ(ground.argument().text(), "the red cup");
  EXPECT_TRUE(h_.language.last_parse.describe_arguments());
  EXPECT_TRUE(h_.language.last_parse.describe_without_vectors());
  EXPECT_EQ(ground.argument().class_vectors_size(), 0);
  EXPECT_GT(ground.argument().tokens_size(), 0);
  EXPECT_FALSE(ground.argument().text().empty());
  ASSERT_EQ(ground.regions_size(), 2);
  EXPECT_EQ(ground.regions(1).caption().text(), "a blue cup");
}

TEST_F(ConversationTest, ASceneSeenAgainIsNotAnnotatedAgainUntilTheCacheTtl) {
  GroundsAs(Grounding(AMBIGUITY_STATE_NQ, {MakeCandidate("red cup", 10)}, 0));
  Ok(InstructRequest(0, true));
  const int after_first = h_.language.annotate_calls;
  EXPECT_EQ(after_first, 1);  // The two captions (the description came with the parse).
  // Seen a second time (another robot): annotated again, and now kept.
  Ok(InstructRequest(0, true, "r2"));
  EXPECT_EQ(h_.language.annotate_calls, after_first + 1);
  // A third time: every caption comes from the cache.
  ResolveResponse again = Ok(InstructRequest(0, true, "r4"));
  EXPECT_EQ(again.session_state(), SESSION_STATE_GROUNDED);
  EXPECT_EQ(h_.language.annotate_calls, after_first + 1);
  const ttr::v1::GroundRequest& ground = h_.grounding.last_request;
  ASSERT_EQ(ground.regions_size(), 2);
  for (const auto& region : ground.regions()) {
    EXPECT_EQ(region.caption().text(), region.region().caption());
    EXPECT_GT(region.caption().tokens_size(), 0);
  }
  // Past the TTL (10 minutes by default) the captions are annotated afresh.
  h_.clock.Advance(absl::Minutes(11));
  Ok(InstructRequest(0, true, "r3"));
  EXPECT_EQ(h_.language.annotate_calls, after_first + 2);
}

TEST_F(ConversationTest, AaAsksWhichOneAndSelectGroundsTheChoice) {
  GroundsAs(Grounding(AMBIGUITY_STATE_AA, {MakeCandidate("red cup", 10), MakeCandidate("red mug", 200)}));
  Means("the second one", Meaning(ANSWER_ACT_SELECT, 1));
  ResolveResponse q = Ok(InstructRequest(0, true));
  EXPECT_EQ(q.session_state(), SESSION_STATE_AWAITING_ANSWER);
  ASSERT_TRUE(q.has_question());
  EXPECT_THAT(q.question().text(), HasSubstr("AA question, attempt 0"));
  EXPECT_EQ(q.question().expected_answer(), ANSWER_KIND_CHOICE);
  EXPECT_EQ(q.question().options_size(), 2);
  EXPECT_EQ(q.say(), q.question().text());
  EXPECT_EQ(h_.dialogue.last_ask.seed(), session::TurnSeed(q.session_id(), 1));
  ResolveResponse r = Ok(AnswerRequest(q.turn(), "the second one"));
  EXPECT_EQ(r.session_state(), SESSION_STATE_GROUNDED);
  EXPECT_EQ(r.say(), "OK, I'll take the red mug.");
  EXPECT_EQ(r.plan().actions(1).arguments(0).object().caption(), "red mug");
  EXPECT_EQ(h_.dialogue.last_interpret.candidates_size(), 2);
  // The answer went through LanguageService.Annotate first.
  EXPECT_EQ(h_.dialogue.last_interpret.annotated_answer().text(), "the second one");
  EXPECT_EQ(h_.dialogue.last_interpret.annotated_answer().object_head(), "one");
  EXPECT_EQ(h_.dialogue.last_interpret.question().text(), q.question().text());
}

TEST_F(ConversationTest, SelectOutsideTheCandidatesCountsAsUnclear) {
  GroundsAs(Grounding(AMBIGUITY_STATE_AA, {MakeCandidate("red cup", 10), MakeCandidate("red mug", 200)}));
  Means("the third", Meaning(ANSWER_ACT_SELECT, 2));
  ResolveResponse q = Ok(InstructRequest(0, true));
  ResolveResponse r = Ok(AnswerRequest(q.turn(), "the third"));
  EXPECT_EQ(r.session_state(), SESSION_STATE_AWAITING_ANSWER);
  EXPECT_THAT(r.question().text(), HasSubstr("AA question, attempt 1"));
}

TEST_F(ConversationTest, ImaYesGroundsTheSingleCandidate) {
  GroundsAs(Grounding(AMBIGUITY_STATE_IMA, {MakeCandidate("red plastic cup", 10)}));
  Means("yeah, go ahead", Meaning(ANSWER_ACT_AFFIRM));
  ResolveResponse q = Ok(InstructRequest(0, true));
  EXPECT_THAT(q.question().text(), HasSubstr("IMA question"));
  EXPECT_EQ(q.question().expected_answer(), ANSWER_KIND_YES_NO);
  ResolveResponse r = Ok(AnswerRequest(q.turn(), "yeah, go ahead"));
  EXPECT_EQ(r.session_state(), SESSION_STATE_GROUNDED);
  EXPECT_EQ(r.plan().actions(1).arguments(0).object().caption(), "red plastic cup");
}

TEST_F(ConversationTest, AmYesAcceptsTheAlternative) {
  GroundsAs(Grounding(AMBIGUITY_STATE_AM, {MakeCandidate("blue cup", 200)}));
  Means("sure", Meaning(ANSWER_ACT_AFFIRM));
  ResolveResponse q = Ok(InstructRequest(0, true));
  EXPECT_THAT(q.question().text(), HasSubstr("AM question"));
  ResolveResponse r = Ok(AnswerRequest(q.turn(), "sure"));
  EXPECT_EQ(r.session_state(), SESSION_STATE_GROUNDED);
  EXPECT_EQ(r.state(), AMBIGUITY_STATE_AM);
  EXPECT_EQ(r.plan().actions(1).arguments(0).object().caption(), "blue cup");
  EXPECT_TRUE(r.plan().complete());
}

TEST_F(ConversationTest, AmNoAsksForADescriptionAndTheRephraseIsGroundedOnTheSameScene) {
  GroundsAs(Grounding(AMBIGUITY_STATE_AM, {MakeCandidate("blue cup", 200)}));
  GroundsAs(Grounding(AMBIGUITY_STATE_NQ, {MakeCandidate("white mug", 300)}, 0),
            "the mug next to the laptop");
  Means("no", Meaning(ANSWER_ACT_DENY));
  Means("the mug next to the laptop", Meaning(ANSWER_ACT_REPHRASE, -1, "the mug next to the laptop"));
  ResolveResponse q = Ok(InstructRequest(0, true));
  ResolveResponse d = Ok(AnswerRequest(q.turn(), "no"));
  EXPECT_EQ(d.session_state(), SESSION_STATE_AWAITING_ANSWER);
  EXPECT_EQ(d.question().expected_answer(), ANSWER_KIND_DESCRIPTION);
  EXPECT_FALSE(d.question().text().empty());
  const int captions_before = h_.captioning.calls;
  ResolveResponse r = Ok(AnswerRequest(d.turn(), "the mug next to the laptop"));
  EXPECT_EQ(r.session_state(), SESSION_STATE_GROUNDED);
  EXPECT_EQ(r.plan().actions(1).arguments(0).object().caption(), "white mug");
  EXPECT_EQ(r.plan().actions(1).arguments(0).text(), "the mug next to the laptop");
  EXPECT_EQ(h_.captioning.calls, captions_before);  // Same scene, not captioned again.
  EXPECT_EQ(h_.grounding.last_request.argument().text(), "the mug next to the laptop");
  EXPECT_EQ(h_.grounding.last_request.regions_size(), 2);
}

TEST_F(ConversationTest, AnfNoThenNoAgainAbortsPolitely) {
  GroundsAs(Grounding(AMBIGUITY_STATE_ANF, {MakeCandidate("plastic cup", 10)}));
  Means("no", Meaning(ANSWER_ACT_DENY));
  Means("nope", Meaning(ANSWER_ACT_DENY));
  ResolveResponse q = Ok(InstructRequest(0, true));
  EXPECT_THAT(q.question().text(), HasSubstr("ANF question"));
  ResolveResponse d = Ok(AnswerRequest(q.turn(), "no"));
  EXPECT_EQ(d.question().expected_answer(), ANSWER_KIND_DESCRIPTION);
  ResolveResponse r = Ok(AnswerRequest(d.turn(), "nope"));
  EXPECT_EQ(r.session_state(), SESSION_STATE_ABORTED);
  EXPECT_THAT(r.abort_reason(), HasSubstr("declined"));
  EXPECT_FALSE(r.say().empty());
}

TEST_F(ConversationTest, AoaAnyPicksTheBestCandidate) {
  GroundsAs(Grounding(AMBIGUITY_STATE_AOA, {MakeCandidate("cup", 10, false), MakeCandidate("cup", 200),
                                            MakeCandidate("cup", 400)}));
  Means("doesn't matter", Meaning(ANSWER_ACT_ANY));
  ResolveResponse q = Ok(InstructRequest(0, true));
  EXPECT_THAT(q.question().text(), HasSubstr("AOA question"));
  ResolveResponse r = Ok(AnswerRequest(q.turn(), "doesn't matter"));
  EXPECT_EQ(r.session_state(), SESSION_STATE_GROUNDED);
  // The first candidate that names the object.
  EXPECT_FLOAT_EQ(r.plan().actions(1).arguments(0).object().box().x(), 200);
}

TEST_F(ConversationTest, RephraseThatPicksACandidateGroundsIt) {
  GroundsAs(Grounding(AMBIGUITY_STATE_AOA, {MakeCandidate("cup", 10), MakeCandidate("cup", 200)}));
  Means("the one by the sink", Meaning(ANSWER_ACT_REPHRASE, 0, "the cup by the sink"));
  ResolveResponse q = Ok(InstructRequest(0, true));
  const int groundings = h_.grounding.calls;
  ResolveResponse r = Ok(AnswerRequest(q.turn(), "the one by the sink"));
  EXPECT_EQ(r.session_state(), SESSION_STATE_GROUNDED);
  EXPECT_FLOAT_EQ(r.plan().actions(1).arguments(0).object().box().x(), 10);
  EXPECT_EQ(h_.grounding.calls, groundings);
}

TEST_F(ConversationTest, NfAsksWhatToDoAndStopAborts) {
  GroundsAs(Grounding(AMBIGUITY_STATE_NF, {}));
  Means("forget it", Meaning(ANSWER_ACT_ABORT));
  ResolveResponse q = Ok(InstructRequest(0, true));
  EXPECT_EQ(q.state(), AMBIGUITY_STATE_NF);
  EXPECT_THAT(q.question().text(), HasSubstr("NF question"));
  EXPECT_EQ(q.question().expected_answer(), ANSWER_KIND_DESCRIPTION);
  ResolveResponse r = Ok(AnswerRequest(q.turn(), "forget it"));
  EXPECT_EQ(r.session_state(), SESSION_STATE_ABORTED);
  EXPECT_EQ(r.abort_reason(), "the person asked to stop");
  EXPECT_FALSE(r.has_plan());
}

TEST_F(ConversationTest, NfNoAbortsAtOnce) {
  GroundsAs(Grounding(AMBIGUITY_STATE_NF, {}));
  Means("no", Meaning(ANSWER_ACT_DENY));
  ResolveResponse q = Ok(InstructRequest(0, true));
  ResolveResponse r = Ok(AnswerRequest(q.turn(), "no"));
  EXPECT_EQ(r.session_state(), SESSION_STATE_ABORTED);
}

TEST_F(ConversationTest, UnclearAsksAgainInOtherWordsOnceThenAborts) {
  GroundsAs(Grounding(AMBIGUITY_STATE_IMA, {MakeCandidate("red plastic cup", 10)}));
  ResolveResponse q = Ok(InstructRequest(0, true));
  ResolveResponse again = Ok(AnswerRequest(q.turn(), "purple monkey dishwasher"));
  EXPECT_EQ(again.session_state(), SESSION_STATE_AWAITING_ANSWER);
  EXPECT_THAT(again.question().text(), HasSubstr("IMA question, attempt 1"));
  EXPECT_EQ(h_.dialogue.last_ask.attempt(), 1);
  ResolveResponse r = Ok(AnswerRequest(again.turn(), "hmm"));
  EXPECT_EQ(r.session_state(), SESSION_STATE_ABORTED);
  EXPECT_EQ(r.abort_reason(), "the answers could not be understood");
  EXPECT_THAT(r.say(), HasSubstr("Sorry"));
}

TEST_F(ConversationTest, TooManyQuestionsAbort) {
  GroundsAs(Grounding(AMBIGUITY_STATE_AOA, {MakeCandidate("cup", 10), MakeCandidate("cup", 200)}));
  GroundsAs(Grounding(AMBIGUITY_STATE_AOA, {MakeCandidate("cup", 10), MakeCandidate("cup", 200)}),
            "the cup");
  Means("the cup", Meaning(ANSWER_ACT_REPHRASE, -1, "the cup"));
  ResolveResponse r = Ok(InstructRequest(0, true));  // Question 1.
  for (int i = 0; i < 3; ++i) {                       // Questions 2..4.
    r = Ok(AnswerRequest(r.turn(), "the cup"));
    ASSERT_EQ(r.session_state(), SESSION_STATE_AWAITING_ANSWER) << i;
  }
  r = Ok(AnswerRequest(r.turn(), "the cup"));
  EXPECT_EQ(r.session_state(), SESSION_STATE_ABORTED);
  EXPECT_THAT(r.abort_reason(), HasSubstr("after 4 questions"));
}

TEST_F(ConversationTest, CancelAbortsWithTheReason) {
  ResolveResponse first = Ok(InstructRequest(0, false));
  ResolveRequest cancel;
  cancel.set_robot_id("r1");
  cancel.set_turn(first.turn());
  cancel.mutable_cancel()->set_reason("battery low");
  ResolveResponse r = Ok(cancel);
  EXPECT_EQ(r.session_state(), SESSION_STATE_ABORTED);
  EXPECT_EQ(r.abort_reason(), "cancelled: battery low");
}

// A motion task with one goal span ("to the corridor").
Task MotionTo(const std::string& goal) {
  Task go;
  go.set_type(TASK_TYPE_MOTION);
  go.add_arguments()->set_role(ROLE_GOAL);
  go.mutable_arguments(0)->set_text(goal);
  return go;
}

TEST_F(ConversationTest, AnUnmappedMotionGoalIsGroundedWithoutItsPreposition) {
  h_.language.tasks["go to the red chair"] = MotionTo("to the red chair");
  GroundsAs(Grounding(AMBIGUITY_STATE_NQ, {MakeCandidate("red chair", 10)}, 0));
  ResolveRequest req;
  req.set_robot_id("r1");
  req.mutable_instruct()->set_instruction("go to the red chair");
  *req.mutable_instruct()->mutable_scene() = TwoCupScene();
  Ok(req);
  EXPECT_EQ(h_.grounding.last_request.argument().text(), "the red chair");
}

TEST_F(ConversationTest, MotionToANamedAreaIsGroundedFromTheMap) {
  h_.language.tasks["go to the corridor"] = MotionTo("to the corridor");
  ResolveRequest req;
  req.set_robot_id("r1");
  req.mutable_instruct()->set_instruction("go to the corridor");
  ResolveResponse r = Ok(req);
  EXPECT_EQ(r.session_state(), SESSION_STATE_GROUNDED);
  ASSERT_EQ(r.plan().actions_size(), 1);
  EXPECT_EQ(r.plan().actions(0).type(), ACTION_TYPE_MOVE_TO);
  EXPECT_EQ(r.plan().actions(0).arguments(0).location().name(), "hallway");
  EXPECT_TRUE(r.plan().complete());
  EXPECT_EQ(r.say(), "OK, I'll go to the corridor.");
}

TEST_F(ConversationTest, AnInstructionWithoutATaskAborts) {
  ResolveRequest req;
  req.set_robot_id("r1");
  req.mutable_instruct()->set_instruction("lorem ipsum");
  ResolveResponse r = Ok(req);
  EXPECT_EQ(r.session_state(), SESSION_STATE_ABORTED);
  EXPECT_THAT(r.say(), HasSubstr("didn't understand"));
}

TEST_F(ConversationTest, StaleAndFutureTurnsAreRejected) {
  ResolveResponse first = Ok(InstructRequest(0, false));
  ResolveResponse second = Ok(ObserveRequest(first.turn()));
  ASSERT_EQ(second.turn(), 2);
  ResolveResponse r;
  grpc::Status stale = h_.Resolve(AnswerRequest(1, "yes"), &r);
  EXPECT_EQ(stale.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_THAT(stale.error_message(), HasSubstr("turn 1 is stale"));
  EXPECT_THAT(stale.error_message(), HasSubstr("send turn 2"));
  grpc::Status ahead = h_.Resolve(AnswerRequest(3, "yes"), &r);
  EXPECT_EQ(ahead.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_THAT(ahead.error_message(), HasSubstr("ahead"));
}

TEST_F(ConversationTest, TurnsThatDoNotFitTheStateAreRejected) {
  ResolveResponse r;
  grpc::Status none = h_.Resolve(AnswerRequest(0, "yes"), &r);
  EXPECT_EQ(none.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_THAT(none.error_message(), HasSubstr("no live session"));
  ResolveResponse first = Ok(InstructRequest(0, false));
  grpc::Status not_asked = h_.Resolve(AnswerRequest(first.turn(), "yes"), &r);
  EXPECT_EQ(not_asked.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_THAT(not_asked.error_message(), HasSubstr("no question is pending"));
}

TEST_F(ConversationTest, ARetriedTurnReturnsTheStoredResponseWithoutApplyingItTwice) {
  GroundsAs(Grounding(AMBIGUITY_STATE_AA, {MakeCandidate("red cup", 10), MakeCandidate("red mug", 200)}));
  Means("the second one", Meaning(ANSWER_ACT_SELECT, 1));
  ResolveResponse q1 = Ok(InstructRequest(0, true));
  ResolveResponse q2 = Ok(InstructRequest(0, true));  // The robot did not see q1.
  EXPECT_EQ(q1.SerializeAsString(), q2.SerializeAsString());
  EXPECT_EQ(h_.grounding.calls, 1);
  EXPECT_EQ(h_.language.parse_calls, 1);
  ResolveResponse a1 = Ok(AnswerRequest(q1.turn(), "the second one"));
  ResolveResponse a2 = Ok(AnswerRequest(q1.turn(), "the second one"));
  EXPECT_EQ(a1.SerializeAsString(), a2.SerializeAsString());
  EXPECT_EQ(a2.turn(), 2);
  EXPECT_EQ(h_.dialogue.interpret_calls, 1);
  // A different answer at the same turn is stale, not a retry.
  ResolveResponse r;
  grpc::Status s = h_.Resolve(AnswerRequest(q1.turn(), "the first one"), &r);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
}

TEST_F(ConversationTest, ANewInstructionAfterAFinishedConversationStartsANewSession) {
  GroundsAs(Grounding(AMBIGUITY_STATE_NQ, {MakeCandidate("red cup", 10)}, 0));
  ResolveResponse done = Ok(InstructRequest(0, true));
  ASSERT_EQ(done.session_state(), SESSION_STATE_GROUNDED);
  ResolveResponse next = Ok(InstructRequest(done.turn(), false));
  EXPECT_NE(next.session_id(), done.session_id());
  EXPECT_EQ(next.turn(), 2);
  EXPECT_EQ(next.session_state(), SESSION_STATE_AWAITING_SCENE);
  // A robot that restarted and lost count may also start over at turn 0.
  ResolveRequest cancel;
  cancel.set_robot_id("r1");
  cancel.set_turn(next.turn());
  cancel.mutable_cancel();
  Ok(cancel);
  ResolveResponse fresh = Ok(InstructRequest(0, false));
  EXPECT_EQ(fresh.turn(), 4);
  EXPECT_NE(fresh.session_id(), next.session_id());
}

TEST_F(ConversationTest, AnInstructionAtTurnZeroDoesNotInterruptALiveConversation) {
  ResolveResponse first = Ok(InstructRequest(0, false));
  ResolveRequest other = InstructRequest(0, false);
  other.mutable_instruct()->set_instruction("bring me the blue cup");
  ResolveResponse r;
  grpc::Status s = h_.Resolve(other, &r);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_THAT(s.error_message(), HasSubstr("stale"));
  EXPECT_EQ(first.turn(), 1);
}

TEST_F(ConversationTest, SessionsExpireAfterTheTtl) {
  GroundsAs(Grounding(AMBIGUITY_STATE_IMA, {MakeCandidate("red plastic cup", 10)}));
  Means("yes", Meaning(ANSWER_ACT_AFFIRM));
  ResolveResponse q = Ok(InstructRequest(0, true));
  h_.clock.Advance(absl::Minutes(30) - absl::Seconds(1));
  grpc::ClientContext c1;
  GetSessionRequest get;
  get.set_robot_id("r1");
  SessionInfo info;
  ASSERT_TRUE(h_.stub->GetSession(&c1, get, &info).ok());
  EXPECT_EQ(info.session_state(), SESSION_STATE_AWAITING_ANSWER);
  EXPECT_EQ(info.expires_unix_ms() - info.updated_unix_ms(), 30 * 60 * 1000);
  h_.clock.Advance(absl::Seconds(1));
  grpc::ClientContext c2;
  EXPECT_EQ(h_.stub->GetSession(&c2, get, &info).error_code(), grpc::StatusCode::NOT_FOUND);
  ResolveResponse r;
  grpc::Status s = h_.Resolve(AnswerRequest(q.turn(), "yes"), &r);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_THAT(s.error_message(), HasSubstr("expired"));
}

TEST_F(ConversationTest, GetSessionShowsHistoryAndEndSessionForgetsIt) {
  GroundsAs(Grounding(AMBIGUITY_STATE_IMA, {MakeCandidate("red plastic cup", 10)}));
  ResolveResponse q = Ok(InstructRequest(0, true));
  GetSessionRequest get;
  get.set_robot_id("r1");
  SessionInfo info;
  grpc::ClientContext c1;
  ASSERT_TRUE(h_.stub->GetSession(&c1, get, &info).ok());
  EXPECT_EQ(info.session_id(), q.session_id());
  EXPECT_EQ(info.turn(), 1);
  EXPECT_EQ(info.pending_question().text(), q.question().text());
  ASSERT_EQ(info.history_size(), 1);
  EXPECT_EQ(info.history(0).kind(), "instruct");
  EXPECT_EQ(info.history(0).text(), kBring);
  EXPECT_EQ(info.history(0).response(), q.say());
  EndSessionRequest end;
  end.set_robot_id("r1");
  EndSessionResponse ended;
  grpc::ClientContext c2;
  ASSERT_TRUE(h_.stub->EndSession(&c2, end, &ended).ok());
  EXPECT_TRUE(ended.existed());
  grpc::ClientContext c3;
  ASSERT_TRUE(h_.stub->EndSession(&c3, end, &ended).ok());
  EXPECT_FALSE(ended.existed());
  grpc::ClientContext c4;
  EXPECT_EQ(h_.stub->GetSession(&c4, get, &info).error_code(), grpc::StatusCode::NOT_FOUND);
}

TEST_F(ConversationTest, ListSessionsPages) {
  for (const char* robot : {"a", "b", "c", "d", "e"}) Ok(InstructRequest(0, false, robot));
  std::vector<std::string> seen;
  std::string token;
  int pages = 0;
  do {
    ListSessionsRequest req;
    req.set_page_size(2);
    req.set_page_token(token);
    ListSessionsResponse resp;
    grpc::ClientContext c;
    ASSERT_TRUE(h_.stub->ListSessions(&c, req, &resp).ok());
    EXPECT_LE(resp.sessions_size(), 2);
    for (const auto& s : resp.sessions()) {
      seen.push_back(s.robot_id());
      EXPECT_EQ(s.history_size(), 0);
    }
    token = resp.next_page_token();
    ++pages;
  } while (!token.empty() && pages < 10);
  EXPECT_EQ(pages, 3);
  EXPECT_THAT(seen, ::testing::ElementsAre("a", "b", "c", "d", "e"));
  ListSessionsRequest bad;
  bad.set_page_size(1001);
  ListSessionsResponse resp;
  grpc::ClientContext c;
  grpc::Status s = h_.stub->ListSessions(&c, bad, &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("page_size"));
}

TEST_F(ConversationTest, ADownstreamFailureStoresNothingSoTheTurnCanBeRetried) {
  GroundsAs(Grounding(AMBIGUITY_STATE_NQ, {MakeCandidate("red cup", 10)}, 0));
  ResolveResponse first = Ok(InstructRequest(0, false));
  h_.grounding.failure = grpc::Status(grpc::StatusCode::UNAVAILABLE, "grounding is restarting");
  ResolveResponse r;
  grpc::Status s = h_.Resolve(ObserveRequest(first.turn()), &r);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAVAILABLE);
  EXPECT_THAT(s.error_message(), HasSubstr("grounding.Ground: grounding is restarting"));
  h_.grounding.failure = grpc::Status::OK;
  ResolveResponse ok = Ok(ObserveRequest(first.turn()));
  EXPECT_EQ(ok.turn(), 2);
  EXPECT_EQ(ok.session_state(), SESSION_STATE_GROUNDED);
}

TEST_F(ConversationTest, ARegionSceneIsNotCaptionedAgain) {
  GroundsAs(Grounding(AMBIGUITY_STATE_NQ, {MakeCandidate("red cup", 10)}, 0));
  h_.captioning.failure = grpc::Status(grpc::StatusCode::INTERNAL, "must not be called");
  ResolveResponse r = Ok(InstructRequest(0, true));
  EXPECT_EQ(r.session_state(), SESSION_STATE_GROUNDED);
  EXPECT_EQ(h_.captioning.calls, 0);
  EXPECT_EQ(h_.grounding.last_request.regions_size(), 2);  // Both, as sent.
  EXPECT_EQ(h_.grounding.last_request.image_size().width(), 640);
}

TEST_F(ConversationTest, CaptioningRunsAlongsideParsingAndItsErrorsFailTheTurn) {
  h_.captioning.failure = grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "image: not a PNG or JPEG");
  ResolveResponse r;
  ResolveRequest with_image = InstructRequest(0, false);
  with_image.mutable_instruct()->mutable_scene()->set_image("not an image");
  grpc::Status s = h_.Resolve(with_image, &r);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("captioning.Caption: image: not a PNG or JPEG"));
  // Nothing was stored: the robot has no session.
  GetSessionRequest get;
  get.set_robot_id("r1");
  SessionInfo info;
  grpc::ClientContext c;
  EXPECT_EQ(h_.stub->GetSession(&c, get, &info).error_code(), grpc::StatusCode::NOT_FOUND);
  // An unparseable instruction with a scene aborts without waiting on the caption.
  h_.captioning.failure = grpc::Status::OK;
  ResolveRequest req = with_image;
  req.mutable_instruct()->set_instruction("lorem ipsum");
  EXPECT_EQ(Ok(req).session_state(), SESSION_STATE_ABORTED);
}

TEST_F(ConversationTest, BadRequestsGetInvalidArgumentNamingTheField) {
  struct Case {
    ResolveRequest request;
    std::string field;
  };
  std::vector<Case> cases;
  ResolveRequest r = InstructRequest(0, false, "bad robot!");
  cases.push_back({r, "robot_id"});
  r = InstructRequest(-1, false);
  cases.push_back({r, "turn"});
  r = AnswerRequest(1, "");
  cases.push_back({r, "answer.text"});
  r = AnswerRequest(1, std::string("\xff\xfe", 2));
  cases.push_back({r, "answer.text"});
  r = InstructRequest(0, false);
  r.mutable_instruct()->set_instruction(std::string(2001, 'a'));
  cases.push_back({r, "instruct.instruction"});
  r = InstructRequest(0, true);
  r.mutable_instruct()->mutable_scene()->mutable_regions()->mutable_regions(0)->set_score(NAN);
  cases.push_back({r, "instruct.scene"});
  r = ObserveRequest(1);
  r.mutable_observe()->mutable_scene()->mutable_regions()->mutable_regions(0)->mutable_box()->set_w(0);
  cases.push_back({r, "observe.scene"});
  r = ResolveRequest();
  r.set_robot_id("r1");
  cases.push_back({r, "kind"});
  for (const Case& c : cases) {
    ResolveResponse resp;
    grpc::Status s = h_.Resolve(c.request, &resp);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << c.field;
    EXPECT_THAT(s.error_message(), HasSubstr(c.field));
  }
}

}  // namespace

namespace {

Task BringThatTask() {
  Task t;
  t.set_type(TASK_TYPE_BRINGING);
  Argument* me = t.add_arguments();
  me->set_role(ROLE_BENEFICIARY);
  me->set_text("me");
  Argument* that = t.add_arguments();
  that->set_role(ROLE_OBJECT);
  that->set_text("that");
  return t;
}

ResolveRequest Instruct(const std::string& text, bool with_scene) {
  ResolveRequest r;
  r.set_robot_id("r1");
  r.set_turn(0);
  r.mutable_instruct()->set_instruction(text);
  if (with_scene) *r.mutable_instruct()->mutable_scene() = TwoCupScene();
  return r;
}

TEST_F(ConversationTest, BringMeThatAsksWhichObjectInsteadOfFailing) {
  h_.language.tasks["bring me that"] = BringThatTask();
  GroundsAs(Grounding(AMBIGUITY_STATE_NQ, {MakeCandidate("red cup", 10)}, 0));
  Means("the red cup", Meaning(ANSWER_ACT_REPHRASE, -1, "the red cup"));
  ResolveResponse q = Ok(Instruct("bring me that", true));
  EXPECT_EQ(q.turn(), 1);
  ASSERT_EQ(q.session_state(), SESSION_STATE_AWAITING_ANSWER) << q.DebugString();
  EXPECT_THAT(q.question().text(), HasSubstr("Which object do you mean?"));
  EXPECT_EQ(q.question().expected_answer(), ANSWER_KIND_DESCRIPTION);
  EXPECT_EQ(q.say(), q.question().text());
  EXPECT_EQ(q.candidates_size(), 0);
  EXPECT_EQ(h_.grounding.calls, 0);  // Nothing to ground "that" against.
  EXPECT_EQ(h_.dialogue.last_say.saying(), SAYING_ASK_OBJECT);
  ResolveResponse r = Ok(AnswerRequest(q.turn(), "the red cup"));
  ASSERT_EQ(r.session_state(), SESSION_STATE_GROUNDED) << r.DebugString();
  EXPECT_EQ(r.turn(), 2);
  EXPECT_EQ(h_.grounding.last_request.argument().text(), "the red cup");
  EXPECT_EQ(r.say(), "OK, I'll take the red cup.");
}

TEST_F(ConversationTest, BringMeThatWithoutASceneAsksThenLooksForWhatWasDescribed) {
  h_.language.tasks["bring me that"] = BringThatTask();
  GroundsAs(Grounding(AMBIGUITY_STATE_NQ, {MakeCandidate("red cup", 10)}, 0));
  Means("the red cup", Meaning(ANSWER_ACT_REPHRASE, -1, "the red cup"));
  ResolveResponse q = Ok(Instruct("bring me that", false));
  ASSERT_EQ(q.session_state(), SESSION_STATE_AWAITING_ANSWER) << q.DebugString();
  EXPECT_THAT(q.question().text(), HasSubstr("Which object do you mean?"));
  ResolveResponse w = Ok(AnswerRequest(q.turn(), "the red cup"));
  ASSERT_EQ(w.session_state(), SESSION_STATE_AWAITING_SCENE) << w.DebugString();
  EXPECT_EQ(w.say(), "OK, I'll look for the red cup.");
  EXPECT_EQ(w.plan().actions(0).arguments(0).text(), "the red cup");
  EXPECT_EQ(h_.grounding.calls, 0);
  ResolveResponse r = Ok(ObserveRequest(w.turn()));
  EXPECT_EQ(r.session_state(), SESSION_STATE_GROUNDED) << r.DebugString();
}

TEST_F(ConversationTest, AskAndInterpretCarryTheSceneRegionsAsGroundingSawThem) {
  GroundsAs(Grounding(AMBIGUITY_STATE_AA, {MakeCandidate("red cup", 10), MakeCandidate("red mug", 200)}));
  Means("the second one", Meaning(ANSWER_ACT_SELECT, 1));
  ResolveResponse q = Ok(InstructRequest(0, true));
  ASSERT_EQ(h_.dialogue.last_ask.scene_regions_size(), 2);
  EXPECT_EQ(h_.dialogue.last_ask.scene_regions(0).caption(), "a red cup");
  EXPECT_EQ(h_.dialogue.last_ask.scene_regions(1).caption(), "a blue cup");
  EXPECT_FLOAT_EQ(h_.dialogue.last_ask.scene_regions(1).box().x(), 200);
  ResolveResponse r = Ok(AnswerRequest(q.turn(), "the second one"));
  ASSERT_EQ(h_.dialogue.last_interpret.scene_regions_size(), 2);
  EXPECT_EQ(h_.dialogue.last_interpret.scene_regions(1).caption(), "a blue cup");
  // The acknowledgement's AskRequest carries them too.
  EXPECT_EQ(h_.dialogue.last_ask.state(), AMBIGUITY_STATE_NQ);
  EXPECT_EQ(h_.dialogue.last_ask.scene_regions_size(), 2);
  EXPECT_EQ(r.session_state(), SESSION_STATE_GROUNDED);
}

TEST_F(ConversationTest, TheRobotsOtherSentencesAreWordedByDialogue) {
  ResolveResponse w = Ok(InstructRequest(0, false));
  EXPECT_EQ(h_.dialogue.say_calls, 1);
  EXPECT_EQ(h_.dialogue.last_say.saying(), SAYING_WILL_LOOK);
  EXPECT_EQ(h_.dialogue.last_say.object(), "the red cup");
  EXPECT_EQ(h_.dialogue.last_say.area(), "kitchen");
  ResolveRequest cancel;
  cancel.set_robot_id("r1");
  cancel.set_turn(w.turn());
  cancel.mutable_cancel()->set_reason("battery low");
  ResolveResponse c = Ok(cancel);
  EXPECT_EQ(h_.dialogue.last_say.saying(), SAYING_CANCELLED);
  EXPECT_EQ(c.say(), "OK, I've cancelled the task.");
}

}  // namespace
