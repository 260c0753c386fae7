// Specification of the act a reply gets (decide.h, through the whole reading
// pipeline): emphatic, indirect and chatty yeses and noes, don't-care replies,
// stops, replies that are off-topic or empty, and the order of precedence
// between them. Replies here are written for these tests, not taken from any
// data set.
#include "services/dialogue/decide.h"

#include "gtest/gtest.h"
#include "tests/dialogue/dialogue_test_util.h"
#include "services/dialogue/interpret.h"
#include "services/dialogue/question.h"

namespace dialogue {
namespace {

using dialogue_test::Cand;

// Replies are read with the image width known, as in a deployed turn.
Interpretation Read(State state, const std::string& argument, std::vector<Candidate> candidates,
                    const std::string& answer) {
  return dialogue_test::Read(state, argument, std::move(candidates), answer, /*image_width=*/640);
}

const std::vector<Candidate> kBlueCup = {Cand("a blue cup", 200)};
const std::vector<Candidate> kRedWhite = {Cand("a red cup", 80), Cand("a white cup", 300)};

Act YesNo(const std::string& answer) { return Read(State::kIMA, "the cup", kBlueCup, answer).act; }

// The act and choice `answer` gets (choice -1: any).
void ExpectReading(State state, const std::string& argument, const std::vector<Candidate>& candidates,
                   const std::string& answer, Act act, int choice = -1) {
  const Interpretation r = Read(state, argument, candidates, answer);
  EXPECT_EQ(r.act, act) << answer;
  if (choice >= 0) EXPECT_EQ(r.choice, choice) << answer;
}

TEST(DecideTest, EmphaticYes) {
  for (const char* a : {"yes absolutely", "YES!", "yes yes yes", "oh yes, definitely",
                        "absolutely", "totally", "yup yup", "for sure", "100 percent",
                        "hell yeah"}) {
    EXPECT_EQ(YesNo(a), Act::kAffirm) << a;
  }
}

TEST(DecideTest, ChattyAndIndirectYes) {
  for (const char* a : {"yep, go for it", "sure thing", "of course", "that's it",
                        "that's the one", "correct", "exactly", "go ahead", "please do",
                        "yeah that's the one i want", "that would be great", "perfect, thanks",
                        "works for me", "fine by me", "that's what i wanted", "you got it",
                        "yeah go on then", "sure, why not", "ok cool", "uh huh", "i guess so",
                        "looks good to me", "yes, that's my cup", "that's right", "yeah bring it over"}) {
    EXPECT_EQ(YesNo(a), Act::kAffirm) << a;
  }
}

TEST(DecideTest, EmphaticAndIndirectNo) {
  for (const char* a : {"nah", "no no no", "definitely not", "absolutely not", "no way",
                        "not really", "hmm no", "that's wrong", "nah, wrong one",
                        "that's not it", "that's not what i asked for", "no it isn't",
                        "it's not", "not quite", "not exactly", "that's not right",
                        "please don't", "i'd rather not", "nope, not that", "not the one i meant",
                        "no, that's not mine", "not that one"}) {
    EXPECT_EQ(YesNo(a), Act::kDeny) << a;
  }
}

TEST(DecideTest, InsistingOnTheRequestedColourIsANo) {
  EXPECT_EQ(Read(State::kAM, "the red cup", kBlueCup, "i said red").act, Act::kDeny);
  EXPECT_EQ(Read(State::kAM, "the red cup", kBlueCup, "but i wanted red").act, Act::kDeny);
}

TEST(DecideTest, DontCare) {
  for (const char* a : {"whatever", "either", "any of them", "doesn't matter", "you choose",
                        "either is fine", "any will do", "i don't mind", "whatever you like",
                        "both are fine", "it doesn't matter to me", "just pick one",
                        "you decide", "no preference", "don't care", "anything works"}) {
    Interpretation r = Read(State::kAOA, "the cup", kRedWhite, a);
    EXPECT_EQ(r.act, Act::kAny) << a;
    EXPECT_EQ(r.choice, -1) << a;
  }
}

TEST(DecideTest, WhicheverIsClosestSelectsByPosition) {
  // Closest = lowest bottom edge: the white cup reaches further down.
  std::vector<Candidate> c = {Cand("a cup", 80, 100), Cand("a cup", 300, 250)};
  for (const char* a : {"whichever is closest", "whichever is nearest", "any, the closest one"}) {
    Interpretation r = Read(State::kAOA, "the cup", c, a);
    EXPECT_EQ(r.act, Act::kSelect) << a;
    EXPECT_EQ(r.choice, 1) << a;
  }
}

TEST(DecideTest, Abort) {
  for (const char* a : {"forget it", "never mind", "stop", "cancel", "don't bother",
                        "forget about it", "cancel that", "actually forget it",
                        "nevermind, i'll do it myself", "no, just stop"}) {
    EXPECT_EQ(YesNo(a), Act::kAbort) << a;
    EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, a).act, Act::kAbort) << a;
  }
}

TEST(DecideTest, OffTopicOrEmptyIsUnclear) {
  for (const char* a : {"", "?", "hmm", "the weather is nice today", "how are you", "lol",
                        "asdfgh", "what?", "i'm not sure", "is it blue?", "banana"}) {
    EXPECT_EQ(YesNo(a), Act::kUnclear) << a;
  }
}

TEST(DecideTest, TheOtherOneOfTwoSelectsIt) {
  // A yes/no question about the red cup, with a white cup also in view.
  std::vector<Candidate> c = kRedWhite;
  c[1].matches_argument = false;
  for (const char* a : {"no, the other one", "the other", "nah, the other one please"}) {
    Interpretation r = Read(State::kIMA, "the cup", c, a);
    EXPECT_EQ(r.act, Act::kSelect) << a;
    EXPECT_EQ(r.choice, 1) << a;
  }
  EXPECT_EQ(Read(State::kIMA, "the cup", kBlueCup, "no, the other one").act, Act::kDeny);
}

TEST(DecideTest, NegatedReferenceSelectsTheRest) {
  Interpretation r = Read(State::kAA, "the cup", kRedWhite, "not the red one");
  EXPECT_EQ(r.act, Act::kSelect);
  EXPECT_EQ(r.choice, 1);
  r = Read(State::kAA, "the cup", kRedWhite, "no, not the one on the right");
  EXPECT_EQ(r.act, Act::kSelect);
  EXPECT_EQ(r.choice, 0);
}

TEST(DecideTest, AbortOutranksEverythingAndAQuestionBackIsUnclear) {
  EXPECT_EQ(YesNo("yes, no, stop"), Act::kAbort);
  EXPECT_EQ(YesNo("are you sure it's a cup?"), Act::kUnclear);
}

TEST(DecideTest, CounterQuestionNeedsAQuestionMarkAndAnOpener) {
  EXPECT_TRUE(IsCounterQuestion({"um", ",", "is", "it", "blue", "?"}));
  EXPECT_FALSE(IsCounterQuestion({"is", "it", "blue"}));
  EXPECT_FALSE(IsCounterQuestion({"the", "blue", "one", "?"}));
}

TEST(DecideTest, BareHedgeOnlyAnswersAYesNoQuestion) {
  EXPECT_TRUE(IsBareHedge({"i", "guess"}, AnswerKind::kYesNo));
  EXPECT_TRUE(IsBareHedge({"probably", "."}, AnswerKind::kYesNo));
  EXPECT_FALSE(IsBareHedge({"i", "guess"}, AnswerKind::kChoice));
  EXPECT_FALSE(IsBareHedge({"probably", "not"}, AnswerKind::kYesNo));
}

TEST(DecideTest, ChattyYesThatSaysWhereToTakeIt) {
  for (const char* a : {"yes, that's the cup i was talking about, thank you so much!",
                        "oh yeah that's definitely it, thanks robot", "yep! bring it to me please",
                        "sure, go ahead and bring it to the kitchen", "yes, put it on the table",
                        "yeah, take it to the living room", "ok, bring that over to my desk",
                        "yes and please hurry", "yeah that's fine, just leave it by the door"}) {
    EXPECT_EQ(YesNo(a), Act::kAffirm) << a;
  }
}

TEST(DecideTest, ChattyNo) {
  for (const char* a : {"no, that's not the one i wanted, sorry", "uh no, that's not what i meant",
                        "nah that's the wrong colour", "no, wrong colour", "nope, keep looking",
                        "no, look again please", "sorry, no"}) {
    EXPECT_EQ(Read(State::kAM, "the red cup", kBlueCup, a).act, Act::kDeny) << a;
  }
}

TEST(DecideTest, ChattyDontCare) {
  for (const char* a : {"i don't really care, just bring me one", "honestly either one is fine",
                        "any of them works, thanks", "it doesn't really matter which one",
                        "whichever you find first", "just grab one", "take any of them"}) {
    EXPECT_EQ(Read(State::kAOA, "the cup", kRedWhite, a).act, Act::kAny) << a;
  }
}

TEST(DecideTest, ConfusionAndStallingAreUnclear) {
  for (const char* a : {"what do you mean?", "huh?", "sorry, i didn't catch that", "say that again",
                        "hold on", "one sec", "let me think", "wait what", "i'm confused",
                        "what are the options?", "which ones?", "where?", "hmm let me check",
                        "i can't see it from here", "can you show me?"}) {
    EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, a).act, Act::kUnclear) << a;
    EXPECT_EQ(YesNo(a), Act::kUnclear) << a;
  }
}

TEST(DecideTest, ChatWithoutADescriptionIsNotARephrase) {
  for (const char* a : {"my mom wants it", "it's for my coffee", "i'm in the kitchen",
                        "the kids broke the last one", "we're at the table now"}) {
    EXPECT_NE(YesNo(a), Act::kRephrase) << a;
  }
}

TEST(DecideTest, ChattyChoices) {
  struct Case { const char* reply; int choice; };
  for (const Case& c : std::vector<Case>{
           {"white please", 1},              {"the red one obviously", 0},
           {"definitely the white one", 1},  {"the white one for sure", 1},
           {"i'd go with the red one", 0},   {"let's say the white one", 1},
           {"the red one, i think", 0},      {"red!", 0},
           {"uh, white?", 1},                {"hmm the white one maybe", 1},
           {"the latter", 1},                {"the former", 0},
           {"right one", 1},                 {"the one on the left please", 0},
           {"that white one", 1},            {"the white cup, thanks", 1},
           {"white one pls", 1},             {"the 2nd", 1},
           {"oh the red", 0},                {"i want the red one not the white one", 0}}) {
    Interpretation r = Read(State::kAA, "the cup", kRedWhite, c.reply);
    EXPECT_EQ(r.act, Act::kSelect) << c.reply;
    EXPECT_EQ(r.choice, c.choice) << c.reply;
  }
}

TEST(DecideTest, ChatSpellingsAndTypos) {
  for (const char* a : {"ofc", "np", "yh", "defo", "okk", "yeahh", "yep yep", "kay", "yeha",
                        "sur", "yesh", "no problem, go ahead"}) {
    EXPECT_EQ(YesNo(a), Act::kAffirm) << a;
  }
  for (const char* a : {"noo", "nop", "nopee", "nahh", "na"}) {
    EXPECT_EQ(YesNo(a), Act::kDeny) << a;
  }
}


TEST(DecideTest, QuestionsBackWithoutAQuestionMark) {
  for (const char* a : {"why do you ask", "who knows", "what are the options again",
                        "how should i know", "what do you mean"}) {
    EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, a).act, Act::kUnclear) << a;
    EXPECT_EQ(YesNo(a), Act::kUnclear) << a;
  }
  // Asking back but naming a candidate still picks it.
  EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, "what about the white one").act, Act::kSelect);
}

TEST(DecideTest, ChatThatNamesNoThingIsNoDescription) {
  for (const char* a : {"hang on a sec", "hmm good question", "give me a minute"}) {
    EXPECT_NE(Read(State::kAA, "the cup", kRedWhite, a).act, Act::kRephrase) << a;
  }
  EXPECT_EQ(YesNo("that aint it"), Act::kDeny);
  EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, "the white cup, cheers").act, Act::kSelect);
  EXPECT_EQ(Read(State::kNF, "the red cup", {}, "look for a pink cup instead").act,
            Act::kRephrase);
}


TEST(DecideTest, IntensifiedNoOutweighsALaterYesPhrase) {
  for (const char* a : {"absolutely not, that's my sister's", "definitely not, that's the wrong one",
                        "certainly not that's my old cup", "god no"}) {
    EXPECT_EQ(YesNo(a), Act::kDeny) << a;
  }
  // A plain no still yields to a later yes.
  EXPECT_EQ(YesNo("no wait, yes"), Act::kAffirm);
  EXPECT_EQ(YesNo("no no, that's fine"), Act::kAffirm);
}

TEST(DecideTest, CommentsOnTheOfferedObjectAreNoDescription) {
  for (const char* a : {"nah that one's dirty", "that one's broken, no", "no, it's cracked",
                        "no, that's the wrong colour", "wrong colour mate", "no, it's not mine"}) {
    EXPECT_EQ(YesNo(a), Act::kDeny) << a;
  }
  EXPECT_EQ(YesNo("yeah that's mine"), Act::kAffirm);
  // On a choice question a comment that tells candidates apart still selects.
  EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, "the one that's red").act, Act::kSelect);
  EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, "mine is white").choice, 1);
}

TEST(DecideTest, QuestionsAboutTheOfferedObjectAreUnclear) {
  for (const char* a : {"does it have a handle", "is that the one from the kitchen",
                        "is it the one with the lid"}) {
    EXPECT_EQ(YesNo(a), Act::kUnclear) << a;
  }
  EXPECT_EQ(YesNo("can you bring the bowl instead"), Act::kRephrase);
}

TEST(DecideTest, ASelfCorrectionKeepsTheLastChoice) {
  EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, "hmm the white one, no wait, the red one").choice,
            0);
  EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, "red, i mean white").choice, 1);
}


TEST(DecideTest, MoreChatThatIsNoReference) {
  EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, "why does it matter").act, Act::kUnclear);
  EXPECT_NE(YesNo("i'm busy right now"), Act::kAffirm);
  EXPECT_NE(YesNo("i think i left it somewhere"), Act::kSelect);
  EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, "i think i left it somewhere").act,
            Act::kUnclear);
  // A clause that only negates a reference picks what is left.
  const Interpretation r = Read(State::kAA, "the cup", kRedWhite, "the one that isn't red");
  EXPECT_EQ(r.act, Act::kSelect);
  EXPECT_EQ(r.choice, 1);
  // Answering "what should I do?", a concrete noun the lists lack is a new object.
  EXPECT_EQ(Read(State::kNF, "the red cup", {}, "check the dishwasher").act, Act::kRephrase);
}


TEST(DecideTest, StatementsAboutOtherThingsAreNoDescription) {
  EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, "white please, my hands are full").choice, 1);
  EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, "red one, the coffee's getting cold").choice, 0);
  EXPECT_EQ(YesNo("no, my hands are full"), Act::kDeny);
  EXPECT_EQ(YesNo("yeah, my hands are full so be careful"), Act::kAffirm);
  EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, "my coffee is getting cold").act, Act::kUnclear);
  // Describing one's own object is still a new description.
  EXPECT_EQ(YesNo("nah mine is green"), Act::kRephrase);
}


TEST(DecideTest, ANoThatRejectsEveryCandidateOutweighsDontCare) {
  EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, "neither, they're both wrong").act, Act::kDeny);
  EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, "both are wrong").act, Act::kDeny);
  EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, "either is fine").act, Act::kAny);
  EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, "nah, whichever").act, Act::kAny);
}

TEST(DecideTest, AStatementAboutSomethingElseIsNoDescription) {
  for (const char* a : {"sorry, i was on the phone", "someone spilled juice everywhere",
                        "i'm in the middle of something, give me a minute"}) {
    EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, a).act, Act::kUnclear) << a;
  }
  // A wish or a request is still one.
  EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, "neither, i want the green one").act,
            Act::kRephrase);
}

TEST(DecideTest, TheReasonAfterAnAnswerDecidesNothing) {
  Interpretation r = Read(State::kAA, "the cup", kRedWhite, "the white one, the red one's chipped");
  EXPECT_EQ(r.act, Act::kSelect);
  EXPECT_EQ(r.choice, 1);
  r = Read(State::kAA, "the cup", kRedWhite, "the red, obviously, it matches the teapot");
  EXPECT_EQ(r.act, Act::kSelect);
  EXPECT_EQ(r.choice, 0);
  EXPECT_EQ(YesNo("no, the handle'll snap off"), Act::kDeny);
  EXPECT_EQ(YesNo("not that one, i'm still drinking from it"), Act::kDeny);
}

TEST(DecideTest, AfterANoSayingWhatTheOfferIsIsNoYes) {
  EXPECT_EQ(YesNo("ugh no, that's the one for the bins"), Act::kDeny);
  EXPECT_EQ(YesNo("no that's for the plants"), Act::kDeny);
  EXPECT_EQ(YesNo("no wait, that's the one"), Act::kAffirm);
}

TEST(DecideTest, BareThanksAcceptAndAPauseBeforeAYesIsNoDoubt) {
  EXPECT_EQ(YesNo("lovely, thank you"), Act::kAffirm);
  EXPECT_EQ(YesNo("cheers"), Act::kAffirm);
  EXPECT_EQ(YesNo("no thanks"), Act::kDeny);
  EXPECT_EQ(YesNo("hang on... yes, that's it"), Act::kAffirm);
  EXPECT_EQ(YesNo("yes? hard to say"), Act::kUnclear);
}

TEST(DecideTest, ANegatedLandmarkSelectsTheOtherOfTwo) {
  InterpretInput in;
  in.argument.text = "the glass";
  in.candidates = {Cand("a glass", 80), Cand("a glass", 420)};
  in.scene_regions = {{{80, 200, 50, 60}, "a glass"}, {{420, 200, 50, 60}, "a glass"},
                      {{480, 190, 50, 80}, "a bottle"}};
  in.candidates[0].region_indices = {0};
  in.candidates[1].region_indices = {1};
  in.image_width = 640;
  in.question.expected_answer = AnswerKind::kChoice;
  in.question.options = {{0, ""}, {1, ""}};
  for (const char* a : {"grab the one that isn't beside the bottle", "not the one by the bottle"}) {
    in.answer = a;
    Interpretation r = Interpret(in, InterpretOptions());
    EXPECT_EQ(r.act, Act::kSelect) << a;
    EXPECT_EQ(r.choice, 0) << a;
  }
}

// A landmark word only one offered caption has picks that candidate when the
// reply points ("the one by the sink"); with a correction ("actually", "i
// meant", a no) it restates the request: a rephrase that fits that candidate.
TEST(DecideTest, ACaptionLandmarkPicksUnlessTheReplyCorrects) {
  const std::vector<Candidate> cups = {Cand("a cup on the counter", 80), Cand("a cup in the sink", 300)};
  ExpectReading(State::kAOA, "the cup", cups, "the one by the sink", Act::kSelect, 1);
  ExpectReading(State::kAOA, "the cup", cups, "the one in the sink please", Act::kSelect, 1);
  ExpectReading(State::kAOA, "the cup", cups, "actually i meant the one in the sink", Act::kRephrase, 1);
  ExpectReading(State::kAOA, "the cup", cups, "no, the one on the counter instead", Act::kRephrase, 0);
  // A landmark no caption has is still a new description.
  EXPECT_EQ(Read(State::kAOA, "the cup", cups, "the one on the windowsill").act, Act::kRephrase);
}

// A new description needs a physical thing: a position word after a
// possessive is a body part ("my back"), a landmark that is a time, event or
// phenomenon names no place ("on the weather", "at three").
TEST(DecideTest, TalkThatNamesNoObjectDescribesNothing) {
  EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, "ugh my back is killing me").act, Act::kUnclear);
  ExpectReading(State::kAA, "the cup", kRedWhite, "the one on your left", Act::kSelect, 0);
  EXPECT_EQ(Read(State::kNF, "the scissors", {}, "depends on the weather i suppose").act,
            Act::kUnclear);
  EXPECT_EQ(Read(State::kNF, "the scissors", {}, "try the drawer by the sink").act, Act::kRephrase);
}

// When the reply's words settle one offered candidate, a landmark the scene has
// but whose relation the boxes do not show says where it stands: no new
// description. One the scene lacks still is.
TEST(DecideTest, ALandmarkInViewBesideASettlingAttributeIsASelect) {
  InterpretInput in;
  in.argument.text = "the lunch box";
  in.candidates = {Cand("a lunch box with a blue lid", 80), Cand("a lunch box with a red lid", 300),
                   Cand("a fridge", 560, 20, 70, 400)};
  for (const Candidate& c : in.candidates) in.scene_regions.push_back({c.box, c.caption});
  in.image_width = 640;
  in.question.expected_answer = AnswerKind::kChoice;
  in.question.options = {{0, ""}, {1, ""}};
  const std::vector<std::pair<const char*, std::pair<Act, int>>> cases = {
      {"the one by the fridge, red lid", {Act::kSelect, 1}},
      {"the one by the oven, red lid", {Act::kRephrase, -1}}};
  for (const auto& [answer, want] : cases) {
    in.answer = answer;
    const Interpretation r = Interpret(in, InterpretOptions());
    EXPECT_EQ(r.act, want.first) << answer;
    EXPECT_EQ(r.choice, want.second) << answer;
  }
}

// A yes answers no "which one?"; a question word whose auxiliary is followed
// by a pronoun asks back even when it names a candidate's word.
TEST(DecideTest, ABareYesToWhichOneAndQuestionsAboutItAreUnclear) {
  for (const char* a : {"yeah", "ok", "sure"}) {
    EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, a).act, Act::kUnclear) << a;
  }
  EXPECT_EQ(Read(State::kAM, "the red cup", kBlueCup, "how big is it").act, Act::kUnclear);
  EXPECT_EQ(Read(State::kAA, "the cup", kRedWhite, "which red did you mean").act, Act::kUnclear);
  ExpectReading(State::kAA, "the cup", kRedWhite, "the red one", Act::kSelect, 0);
}

// A correction that restates the request with a noun beyond the argument's
// object is a rephrase fitting that candidate; an apology around a plain pick is not.
TEST(DecideTest, ACorrectionRestatingTheRequestIsARephrase) {
  const std::vector<Candidate> cans = {Cand("a paint can on the floor", 80, 380),
                                       Cand("a paint can on the top shelf", 400, 40)};
  ExpectReading(State::kAOA, "the paint can", cans,
                "sorry, i actually meant the paint can on the top shelf", Act::kRephrase, 1);
  ExpectReading(State::kAA, "the cup", kRedWhite, "oh the white cup sorry", Act::kSelect, 1);
}

// Taking one of three away picks none: the robot asks again rather than
// dropping them all; a no to every candidate is still a deny.
TEST(DecideTest, ANegatedReferenceLeavingSeveralIsUnclear) {
  const std::vector<Candidate> three = {Cand("a red cup", 80), Cand("a white cup", 250),
                                        Cand("a blue cup", 420)};
  ExpectReading(State::kAA, "the cup", three, "not the red one", Act::kUnclear);
  ExpectReading(State::kAA, "the cup", three, "not the red or the white", Act::kSelect, 2);
  ExpectReading(State::kAA, "the cup", three, "none of them", Act::kDeny);
}

// Answering "should I continue?" about one object, naming it or not caring
// accepts it (select and any answer which-one questions).
TEST(DecideTest, NamingOrNotCaringAboutTheOfferedObjectAccepts) {
  const std::vector<Candidate> red = {Cand("a red mug", 200)};
  for (const char* a : {"i can live with red", "red will have to do", "colour doesn't matter",
                        "whatever", "its the only mug in the house so yes"}) {
    ExpectReading(State::kAM, "the blue mug", red, a, Act::kAffirm);
  }
  ExpectReading(State::kAM, "the blue mug", red, "no, the green one", Act::kRephrase);
  ExpectReading(State::kAM, "the blue mug", red, "nope, has to be blue", Act::kDeny);
}

}  // namespace
}  // namespace dialogue

namespace dialogue {
namespace {

// Answering "which one?", "the ... one" points at an option. One the
// candidates do not settle, said without a correction, a new object or a
// restated request, is a pointer the robot cannot follow (unclear: ask again),
// not a new description; with any of those it is a new description.
TEST(DecideTest, ATheOnePhraseThatSettlesNoOptionIsUnclearUnlessItCorrects) {
  for (const char* a : {"the coffee one", "the one my gran gave me", "the one with the chip in it",
                        "the shiny one i think"}) {
    ExpectReading(State::kAA, "the cup", kRedWhite, a, Act::kUnclear);
  }
  for (const char* a : {"no, the one with the chip in it", "actually the one my gran gave me",
                        "bring me the green one", "i need the one with the chip in it",
                        "the green mug from the cupboard"}) {
    ExpectReading(State::kAA, "the cup", kRedWhite, a, Act::kRephrase);
  }
  ExpectReading(State::kAA, "the cup", kRedWhite, "the white one", Act::kSelect, 1);
  // Headed by the argument's object, the same: "the travel cup" among cups.
  ExpectReading(State::kAA, "the cup", kRedWhite, "the travel cup", Act::kUnclear);
  // A noun modifying the object after a no or neither is a new description.
  ExpectReading(State::kAA, "the cup", kRedWhite, "neither, i wanted my travel cup",
                Act::kRephrase);
  ExpectReading(State::kAA, "the cup", kRedWhite, "no, the travel cup", Act::kRephrase);
  EXPECT_EQ(Read(State::kIMA, "the cup", kBlueCup, "no, grab my travel cup").act, Act::kRephrase);
  // Not on a yes/no question: there it describes another object.
  EXPECT_EQ(YesNo("the one my gran gave me"), Act::kRephrase);
}

}  // namespace
}  // namespace dialogue

namespace dialogue {
namespace {

// "whichever is full" names a property the robot cannot see: unclear; one the
// references settle picks; one left to the robot is any.
TEST(DecideTest, ACriterionAfterADontCareWord) {
  ExpectReading(State::kAA, "the cup", kRedWhite, "whichever is full", Act::kUnclear);
  ExpectReading(State::kAA, "the cup", kRedWhite, "whichever one is white", Act::kSelect, 1);
  ExpectReading(State::kAA, "the cup", kRedWhite, "whichever you can reach", Act::kAny);
  ExpectReading(State::kAA, "the cup", kRedWhite, "whichever, they're both clean", Act::kAny);
}

}  // namespace
}  // namespace dialogue

namespace dialogue {
namespace {

// A noun asked for by a request or correction verb is a thing to fetch when
// any of its WordNet senses is physical, though its first is not ("yardstick":
// a standard first, a ruler second; "dustpan": a quantity first).
TEST(DecideTest, ANounAskedForWithSomePhysicalSenseIsANewObject) {
  EXPECT_EQ(Read(State::kNF, "the tape measure", {}, "then bring me the yardstick").act,
            Act::kRephrase);
  EXPECT_EQ(Read(State::kIMA, "the cup", kBlueCup, "i meant the dustpan actually").act,
            Act::kRephrase);
  // Not asked for: the first sense decides ("the yardstick" alone names a standard).
  EXPECT_EQ(Read(State::kNF, "the tape measure", {}, "what a yardstick").act, Act::kUnclear);
}

}  // namespace
}  // namespace dialogue

namespace dialogue {
namespace {

// Questions back: an auxiliary before a determiner ("is the white one clean"),
// and, answering "should I continue?", a wh-question even when it names the
// offered object ("which cup", "who used it last").
TEST(DecideTest, QuestionsBackThatNameACandidate) {
  ExpectReading(State::kAA, "the cup", kRedWhite, "is the white one clean", Act::kUnclear);
  EXPECT_EQ(YesNo("which cup"), Act::kUnclear);
  EXPECT_EQ(YesNo("who used it last"), Act::kUnclear);
  ExpectReading(State::kAA, "the cup", kRedWhite, "which? the white one", Act::kSelect, 1);
}

// "any of the three" counts the options; it picks none.
TEST(DecideTest, ANumberAfterOfTheIsACount) {
  const std::vector<Candidate> three = {Cand("a cup", 80), Cand("a cup", 300), Cand("a cup", 500)};
  ExpectReading(State::kAOA, "the cup", three, "honestly any of the three", Act::kAny);
  ExpectReading(State::kAOA, "the cup", three, "the third", Act::kSelect, 2);
}

// "i meant ..." / "... instead" says what the request should have been: a
// rephrase, with the choice when it fits one option; "no wait" corrects only the reply.
TEST(DecideTest, MeantRestatesTheRequest) {
  ExpectReading(State::kAA, "the cup", kRedWhite, "oh wait i meant a white one actually",
                Act::kRephrase, 1);
  ExpectReading(State::kAA, "the cup", kRedWhite, "red. no wait, white", Act::kSelect, 1);
}

// "flowerbed" is "flower bed" of a caption.
TEST(DecideTest, AJoinedCompoundIsTheCaptionsTwoWords) {
  const std::vector<Candidate> trowels = {Cand("a trowel in the flower bed", 80),
                                          Cand("a trowel on the bench", 300)};
  ExpectReading(State::kAOA, "the trowel", trowels, "flowerbed one", Act::kSelect, 0);
}

}  // namespace
}  // namespace dialogue

namespace dialogue {
namespace {

// "not X, the other one" picks the rest: among two that is one option, among
// more it settles none (unclear), and it is no no to all of them.
TEST(DecideTest, TheOtherOneAfterANegatedReference) {
  ExpectReading(State::kAA, "the cup", kRedWhite, "not the red one, the other one", Act::kSelect, 1);
  const std::vector<Candidate> four = {Cand("a red cup", 20), Cand("a white cup", 170),
                                       Cand("a blue cup", 330), Cand("a green cup", 470)};
  ExpectReading(State::kAA, "the cup", four, "not the red one, the other one", Act::kUnclear);
}

}  // namespace
}  // namespace dialogue

namespace dialogue {
namespace {

// "a jug would be better", "a jug'd do" name what to bring (without the
// preference they read as a statement about something else, unclear).
TEST(DecideTest, APreferenceNamesWhatToBring) {
  ExpectReading(State::kAA, "the cup", kRedWhite, "a jug would be better actually", Act::kRephrase);
  ExpectReading(State::kAA, "the cup", kRedWhite, "a jug'd do", Act::kRephrase);
}

}  // namespace
}  // namespace dialogue

namespace dialogue {
namespace {

// A stop phrase with an imperative asking for another object replaces the
// request; a statement about oneself ("i'll take the bus") leaves the abort.
TEST(DecideTest, AStopWithARequestForAnotherObjectIsARephrase) {
  std::vector<Candidate> tools = {Cand("a rusty hammer", 80), Cand("a new hammer", 300),
                                  Cand("a toolbox", 500)};
  tools[2].matches_argument = false;  // Grounding's flag: in view, not offered.
  ExpectReading(State::kAA, "the hammer", tools, "forget the hammer, bring the toolbox",
                Act::kRephrase, 2);
  ExpectReading(State::kAA, "the hammer", tools, "forget it, i'll take the bus", Act::kAbort);
  ExpectReading(State::kAA, "the hammer", tools, "forget it", Act::kAbort);
}

}  // namespace
}  // namespace dialogue

namespace dialogue {
namespace {

// "any clean one": any of them, whatever the condition; one the captions
// settle still picks ("any red one" of a red and a white cup).
TEST(DecideTest, AnyBeforeAConditionTheCaptionsDoNotSettle) {
  const std::vector<Candidate> towels = {Cand("a white towel", 80), Cand("a white towel", 300)};
  ExpectReading(State::kAOA, "the towel", towels, "any clean one", Act::kAny);
  ExpectReading(State::kAOA, "the towel", towels, "any old towel", Act::kAny);
  ExpectReading(State::kAA, "the cup", kRedWhite, "any red one", Act::kSelect, 0);
}

// A hyphenated cue phrase also matches its words typed apart.
TEST(DecideTest, AHyphenatedNoTypedApart) {
  EXPECT_EQ(YesNo("nuh uh"), Act::kDeny);
  EXPECT_EQ(YesNo("nuh-uh"), Act::kDeny);
}

}  // namespace
}  // namespace dialogue
