// Specification of answer interpretation: each act in everyday forms, choices
// by attribute, ordinal, position and size, new descriptions, typos and hedges.
#include "services/dialogue/interpret.h"

#include "gtest/gtest.h"
#include "tests/dialogue/dialogue_test_util.h"
#include "services/dialogue/question.h"

namespace dialogue {
namespace {

using dialogue_test::Cand;
using dialogue_test::Read;

const std::vector<Candidate> kRedWhite = {Cand("a red cup", 80), Cand("a white cup", 300)};
const std::vector<Candidate> kBlueCup = {Cand("a blue cup", 200)};

TEST(InterpretTest, ReadsEverydayYes) {
  for (const char* answer : {"yes", "yeah, go ahead", "sure", "ok do it", "yep that's fine",
                             "Sounds good!", "go for it", "ya", "right, go ahead"}) {
    EXPECT_EQ(Read(State::kAM, "the red cup", kBlueCup, answer).act, Act::kAffirm) << answer;
  }
}

TEST(InterpretTest, ReadsEverydayNo) {
  for (const char* answer : {"no", "nope", "not that one", "no thanks", "nah", "that's not it",
                             "don't do it", "NOOO", "i don't think so"}) {
    EXPECT_EQ(Read(State::kAM, "the red cup", kBlueCup, answer).act, Act::kDeny) << answer;
  }
}

TEST(InterpretTest, LaterCueWins) {
  EXPECT_EQ(Read(State::kIMA, "the cup", kBlueCup, "no wait, yes").act, Act::kAffirm);
  EXPECT_EQ(Read(State::kIMA, "the cup", kBlueCup, "yeah... no").act, Act::kDeny);
  EXPECT_EQ(Read(State::kIMA, "the cup", kBlueCup, "that isn't fine").act, Act::kDeny);
}

TEST(InterpretTest, SelectsByAttribute) {
  Interpretation r = Read(State::kAA, "the cup", kRedWhite, "the white one");
  EXPECT_EQ(r.act, Act::kSelect);
  EXPECT_EQ(r.choice, 1);
  r = Read(State::kAA, "the cup", kRedWhite, "red");
  EXPECT_EQ(r.act, Act::kSelect);
  EXPECT_EQ(r.choice, 0);
}

TEST(InterpretTest, SelectsDespiteHedgesAndTypos) {
  Interpretation r = Read(State::kAA, "the cup", kRedWhite, "umm, i guess the red one?");
  EXPECT_EQ(r.act, Act::kSelect);
  EXPECT_EQ(r.choice, 0);
  r = Read(State::kAA, "the cup", kRedWhite, "teh whte one");
  EXPECT_EQ(r.act, Act::kSelect);
  EXPECT_EQ(r.choice, 1);
  EXPECT_LT(r.confidence, Read(State::kAA, "the cup", kRedWhite, "the white one").confidence);
}

TEST(InterpretTest, TypoCorrectionCanBeTurnedOff) {
  InterpretOptions off;
  off.correct_typos = false;
  InterpretInput in;
  in.answer = "whte";
  in.candidates = kRedWhite;
  in.question.expected_answer = AnswerKind::kChoice;
  in.question.options = {{0, "red cup"}, {1, "white cup"}};
  EXPECT_EQ(Interpret(in, InterpretOptions()).choice, 1);
  EXPECT_EQ(Interpret(in, off).act, Act::kUnclear);
}

TEST(InterpretTest, SelectsTwoColourCandidateByEitherColour) {
  std::vector<Candidate> c = {Cand("a red and white mug", 80), Cand("a black mug", 300)};
  EXPECT_EQ(Read(State::kAA, "the mug", c, "the white one").choice, 0);
  EXPECT_EQ(Read(State::kAA, "the mug", c, "black").choice, 1);
}

TEST(InterpretTest, SelectsByOrdinalInTheOrderTheQuestionNamedThem) {
  std::vector<Candidate> c = {Cand("a blue towel", 10), Cand("an orange towel", 250),
                              Cand("a white towel", 480)};
  EXPECT_EQ(Read(State::kAA, "the towel", c, "the second").choice, 1);
  EXPECT_EQ(Read(State::kAA, "the towel", c, "the last one").choice, 2);
  EXPECT_EQ(Read(State::kAA, "the towel", c, "number one").choice, 0);
  EXPECT_EQ(Read(State::kAA, "the towel", c, "3rd").choice, 2);
  // AOA names them left to right.
  std::vector<Candidate> same = {Cand("a glass", 400), Cand("a glass", 60)};
  EXPECT_EQ(Read(State::kAOA, "the glass", same, "the first one").choice, 1);
}

TEST(InterpretTest, SelectsByPosition) {
  std::vector<Candidate> c = {Cand("a blue cup", 400), Cand("a blue cup", 60),
                              Cand("a blue cup", 230)};
  EXPECT_EQ(Read(State::kAOA, "the cup", c, "the left one").choice, 1);
  EXPECT_EQ(Read(State::kAOA, "the cup", c, "the one on the right").choice, 0);
  EXPECT_EQ(Read(State::kAOA, "the cup", c, "middle").choice, 2);
  EXPECT_EQ(Read(State::kAOA, "the cup", c, "the rightmost").choice, 0);
  EXPECT_EQ(Read(State::kAOA, "the cup", c, "second from the left").choice, 2);
  EXPECT_EQ(Read(State::kAOA, "the cup", c, "the right one").act, Act::kSelect);
}

TEST(InterpretTest, SelectsClosestAndFarthestByTheBottomEdge) {
  std::vector<Candidate> c = {Cand("a shoe", 100, 300, 60, 30), Cand("a shoe", 300, 380, 60, 40)};
  EXPECT_EQ(Read(State::kAOA, "the shoe", c, "the closest").choice, 1);
  EXPECT_EQ(Read(State::kAOA, "the shoe", c, "the one at the back").choice, 0);
  EXPECT_EQ(Read(State::kAOA, "the shoe", c, "the one in front").choice, 1);
}

TEST(InterpretTest, SelectsBySizeFromTheBoxesUnlessACaptionNamesIt) {
  std::vector<Candidate> c = {Cand("a book", 50, 300, 60, 80), Cand("a book", 250, 280, 90, 110)};
  EXPECT_EQ(Read(State::kAOA, "the book", c, "the big one").choice, 1);
  EXPECT_EQ(Read(State::kAOA, "the book", c, "the smaller one").choice, 0);
  std::vector<Candidate> named = {Cand("a small red box", 50, 300, 90, 110),
                                  Cand("a large red box", 250, 280, 60, 80)};
  EXPECT_EQ(Read(State::kAA, "the box", named, "the large one").choice, 1);
}

TEST(InterpretTest, CombinesAttributeAndPosition) {
  std::vector<Candidate> c = {Cand("a red cup", 80), Cand("a red cup", 300),
                              Cand("a white cup", 500)};
  Interpretation r = Read(State::kAA, "the cup", c, "the red one on the right");
  EXPECT_EQ(r.act, Act::kSelect);
  EXPECT_EQ(r.choice, 1);
  EXPECT_EQ(Read(State::kAA, "the cup", c, "red").act, Act::kUnclear);
}

TEST(InterpretTest, NegatedReferencePicksTheOther) {
  Interpretation r = Read(State::kAA, "the cup", kRedWhite, "not the red one");
  EXPECT_EQ(r.act, Act::kSelect);
  EXPECT_EQ(r.choice, 1);
}

TEST(InterpretTest, NegatingAWordOnlyTheCaptionsUseExcludesThatCandidate) {
  const std::vector<dialogue::Candidate> notebooks = {Cand("a spiral notebook", 80),
                                                      Cand("a black leather notebook", 400)};
  for (const char* answer : {"the black one, not the spiral", "not the spiral one"}) {
    Interpretation r = Read(State::kAA, "the notebook", notebooks, answer);
    EXPECT_EQ(r.act, Act::kSelect) << answer;
    EXPECT_EQ(r.choice, 1) << answer;
  }
}

TEST(InterpretTest, ReadsAny) {
  for (const char* answer : {"any", "doesn't matter", "whichever", "either one is fine",
                             "you choose", "i dont care", "up to you"}) {
    Interpretation r = Read(State::kAOA, "the cup", kRedWhite, answer);
    EXPECT_EQ(r.act, Act::kAny) << answer;
    EXPECT_EQ(r.choice, -1) << answer;
  }
}

TEST(InterpretTest, ADontCareWithAYesToAYesNoQuestionIsAffirm) {
  const std::vector<dialogue::Candidate> one = {Cand("a black umbrella", 200)};
  for (const char* answer : {"ok whatever, thats fine", "whatever, bring it", "sure whatever"}) {
    EXPECT_EQ(Read(State::kIMA, "the umbrella", one, answer).act, Act::kAffirm) << answer;
  }
  // A bare don't-care accepts the one offered object too (any answers which-one
  // questions); to a which-one question a yes does not make it one.
  EXPECT_EQ(Read(State::kIMA, "the umbrella", one, "whatever").act, Act::kAffirm);
  EXPECT_EQ(Read(State::kAOA, "the cup", kRedWhite, "either is fine").act, Act::kAny);
}

TEST(InterpretTest, ADontCareClauseAnswersWhateverFollowsIt) {
  for (const char* answer : {"either, the dog doesnt care", "just grab one, theyre all new",
                             "whichever one, they both work"}) {
    EXPECT_EQ(Read(State::kAOA, "the cup", kRedWhite, answer).act, Act::kAny) << answer;
  }
  // Only when the don't-care is the whole first clause.
  EXPECT_NE(Read(State::kAOA, "the cup", kRedWhite, "either the red one or nothing").act, Act::kAny);
}

TEST(InterpretTest, NamingAnotherObjectOfTheSceneIsRephraseWithItsIndex) {
  const std::vector<dialogue::Candidate> scene = {Cand("a small pot", 300), Cand("a frying pan", 100)};
  dialogue::Candidate pot = scene[0], pan = scene[1];
  pan.matches_argument = false;  // Grounding's flag: the pan does not name "the large pot".
  for (const char* answer : {"then just bring the frying pan", "bring the pan instead"}) {
    Interpretation r = Read(State::kAM, "the large pot", {pot, pan}, answer);
    EXPECT_EQ(r.act, Act::kRephrase) << answer;
    EXPECT_EQ(r.choice, 1) << answer;
  }
}

TEST(InterpretTest, ACompoundWithAnUnknownModifierIsANewObject) {
  const std::vector<dialogue::Candidate> one = {Cand("a red screwdriver", 220)};
  for (const char* answer : {"actually grab the allen key instead", "bring the allen key"}) {
    EXPECT_EQ(Read(State::kANF, "the small screwdriver", one, answer).act, Act::kRephrase) << answer;
  }
}

TEST(InterpretTest, ContractionsTypedWithoutTheApostropheRead) {
  const std::vector<dialogue::Candidate> one = {Cand("a wooden tray", 150)};
  EXPECT_EQ(Read(State::kANF, "the round tray", one, "thatll work").act, Act::kAffirm);
}

TEST(InterpretTest, AQuestionWordAndAnAuxiliaryAskBack) {
  const std::vector<dialogue::Candidate> one = {Cand("a plastic bottle", 200)};
  for (const char* answer : {"eh, what colour is the cap", "what do you mean you cant find it",
                             "which one is newer"}) {
    EXPECT_EQ(Read(State::kANF, "the green bottle", one, answer).act, Act::kUnclear) << answer;
  }
}

TEST(InterpretTest, NegatingTheOneOfAClauseIsADenial) {
  const std::vector<dialogue::Candidate> one = {Cand("a black umbrella", 200)};
  EXPECT_EQ(Read(State::kIMA, "the umbrella", one, "hmm no that's not the one I was thinking of").act,
            Act::kDeny);
  EXPECT_EQ(Read(State::kIMA, "the umbrella", one, "the one i was thinking of is red").act,
            Act::kRephrase);
}

TEST(InterpretTest, AfterANoSayingWhatTheOfferedObjectIsDenies) {
  const std::vector<dialogue::Candidate> one = {Cand("a jacket", 200)};
  for (const char* answer : {"no, that's the polyester one", "nah, that's my dad's"}) {
    EXPECT_EQ(Read(State::kANF, "the wool jacket", one, answer).act, Act::kDeny) << answer;
  }
  EXPECT_EQ(Read(State::kANF, "the wool jacket", one, "no wait, that's the one").act, Act::kAffirm);
  EXPECT_EQ(Read(State::kANF, "the wool jacket", one, "that's my jacket").act, Act::kAffirm);
}

TEST(InterpretTest, ACommentOnTheOfferedObjectIsNoDescription) {
  const std::vector<dialogue::Candidate> one = {Cand("a blue bicycle", 200)};
  EXPECT_EQ(Read(State::kIMA, "the bike", one, "no, that one's got a flat tyre").act, Act::kDeny);
  // Where "it" is still says which one is wanted.
  EXPECT_EQ(Read(State::kIMA, "the bike", one, "not quite, it's beside the shed").act, Act::kRephrase);
}

TEST(InterpretTest, NewDescriptionIsRephrase) {
  Interpretation r = Read(State::kAA, "the cup", kRedWhite, "no, the mug next to the laptop");
  EXPECT_EQ(r.act, Act::kRephrase);
  EXPECT_EQ(r.choice, -1);
  EXPECT_EQ(r.new_description, "the mug next to the laptop");
}

TEST(InterpretTest, RephraseFillsTheObjectFromTheArgument) {
  Interpretation r = Read(State::kAM, "the red cup", kBlueCup, "no, the green one instead");
  EXPECT_EQ(r.act, Act::kRephrase);
  EXPECT_EQ(r.new_description, "the green cup");
  r = Read(State::kAOA, "the cup", {Cand("a cup", 10), Cand("a cup", 300)},
           "the one next to the sink");
  EXPECT_EQ(r.act, Act::kRephrase);
  EXPECT_EQ(r.new_description, "the cup next to the sink");
}

// A description that fits one offered caption: pointing at it ("the one on the
// shelf") selects it; correcting the request with it is a rephrase that fits it.
TEST(InterpretTest, RephrasePicksACandidateWhenTheDescriptionFitsOne) {
  std::vector<Candidate> c = {Cand("a cup on the table", 10), Cand("a cup on the shelf", 300)};
  Interpretation r = Read(State::kAOA, "the cup", c, "the one on the shelf");
  EXPECT_EQ(r.act, Act::kSelect);
  EXPECT_EQ(r.choice, 1);
  r = Read(State::kAOA, "the cup", c, "sorry, the one on the shelf");
  EXPECT_EQ(r.act, Act::kRephrase);
  EXPECT_EQ(r.choice, 1);
  EXPECT_EQ(r.new_description, "the cup on the shelf");
}

TEST(InterpretTest, NotFoundAnswerNamingACandidateIsRephraseWithChoice) {
  std::vector<Candidate> c = {Cand("a white mug on the table", 200)};
  Interpretation r = Read(State::kNF, "the red cup", c, "the white mug will do");
  EXPECT_EQ(r.act, Act::kRephrase);
  EXPECT_EQ(r.choice, 0);
}

TEST(InterpretTest, RepeatingTheRequestedAttributeIsNotANewDescription) {
  std::vector<Candidate> c = {Cand("a ceramic plate", 100)};
  EXPECT_EQ(Read(State::kANF, "the white plate", c, "yeah it's probably white").act,
            Act::kAffirm);
}

TEST(InterpretTest, ReadsAbort) {
  for (const char* answer : {"stop", "cancel", "forget it", "never mind", "no, stop",
                             "Forget about it, thanks", "don't bother"}) {
    EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, answer).act, Act::kAbort) << answer;
  }
}

TEST(InterpretTest, UnreadableIsUnclear) {
  for (const char* answer : {"hmm", "what?", "i'm not sure", "asdf", "???", "uh",
                             "is it clean?", "which one is the tv one?"}) {
    Interpretation r = Read(State::kIMA, "the cup", kBlueCup, answer);
    EXPECT_EQ(r.act, Act::kUnclear) << answer;
    EXPECT_EQ(r.choice, -1) << answer;
  }
}

TEST(InterpretTest, YesWithTheOfferedCandidateIsAffirm) {
  EXPECT_EQ(Read(State::kAM, "the red cup", kBlueCup, "ok, the blue one is fine").act,
            Act::kAffirm);
  // Naming the one offered object accepts it.
  EXPECT_EQ(Read(State::kIMA, "the cup", kBlueCup, "that blue cup").act, Act::kAffirm);
}

TEST(InterpretTest, MatchesWordsOfTheCandidatesAttributes) {
  // Grounding gave the first candidate the attribute; its caption lacks it.
  InterpretInput in;
  in.answer = "mauve";
  in.candidates = {Cand("a cup", 80), Cand("a white cup", 300)};
  in.candidates[0].attributes = {{"mauve", common::AttributeKind::kColour}};
  in.question.expected_answer = AnswerKind::kChoice;
  in.question.options = {{0, "mauve cup"}, {1, "white cup"}};
  Interpretation r = Interpret(in, InterpretOptions());
  EXPECT_EQ(r.act, Act::kSelect);
  EXPECT_EQ(r.choice, 0);
}

TEST(InterpretTest, UsesTheLanguageServicesAnnotation) {
  // "mauve" is not in the built-in lexicon and no candidate has it: alone it
  // is unreadable, but the annotation says it is a colour, so it is a new
  // description of the argument.
  InterpretInput in;
  in.answer = "mauve";
  in.candidates = {Cand("a red cup", 80), Cand("a white cup", 300)};
  in.question.expected_answer = AnswerKind::kChoice;
  in.question.options = {{0, "red cup"}, {1, "white cup"}};
  in.argument.text = "the cup";
  EXPECT_EQ(Interpret(in, InterpretOptions()).act, Act::kUnclear);
  common::AnnotatedPhrase annotated;
  annotated.text = in.answer;
  annotated.tokens.push_back({"mauve", "mauve", "a", common::SemanticClass::kAttribute, 0.9f});
  annotated.attributes = {{"mauve", common::AttributeKind::kColour}};
  in.annotated = annotated;
  Interpretation r = Interpret(in, InterpretOptions());
  EXPECT_EQ(r.act, Act::kRephrase);
  EXPECT_EQ(r.choice, -1);
  EXPECT_EQ(r.new_description, "the mauve cup");
}

TEST(InterpretTest, AnnotationDoesNotOverrideGeometricWords) {
  // A CRF may label "big" an attribute; no caption has it, so it is a size.
  InterpretInput in;
  in.answer = "the big one";
  in.candidates = {Cand("a book", 50, 300, 60, 80), Cand("a book", 250, 280, 90, 110)};
  in.question.expected_answer = AnswerKind::kChoice;
  in.question.options = {{0, "the one on the left"}, {1, "the one on the right"}};
  common::AnnotatedPhrase annotated;
  annotated.text = in.answer;
  for (const char* t : {"the", "big", "one"}) annotated.tokens.push_back({t, t, "x"});
  annotated.attributes = {{"big", common::AttributeKind::kSize}};
  annotated.object_head = "one";
  in.annotated = annotated;
  Interpretation r = Interpret(in, InterpretOptions());
  EXPECT_EQ(r.act, Act::kSelect);
  EXPECT_EQ(r.choice, 1);
}

TEST(InterpretTest, UnknownWordBeforeOneIsAnAttributeMatchedAgainstCaptions) {
  std::vector<Candidate> c = {Cand("a mauve cup", 80), Cand("a white cup", 300)};
  Interpretation r = Read(State::kAA, "the cup", c, "the mauve one");
  EXPECT_EQ(r.act, Act::kSelect);
  EXPECT_EQ(r.choice, 0);
}

TEST(InterpretTest, ConfidenceStaysInRange) {
  for (const char* answer : {"yes", "xqzt vbnm", "teh rde oen plz", ""}) {
    Interpretation r = Read(State::kAA, "the cup", kRedWhite, answer);
    EXPECT_GE(r.confidence, 0.0f);
    EXPECT_LE(r.confidence, 1.0f);
  }
}

}  // namespace
}  // namespace dialogue
