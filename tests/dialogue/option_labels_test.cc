// Specification of how questions name their options: the fewest words that
// tell them apart, attributes shown once, a landmark when the scene has one,
// the argument's number and possessive, no repeated word.
#include "services/dialogue/option_labels.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "absl/strings/str_split.h"
#include "lexicon/lexicon.h"
#include "services/dialogue/question.h"

namespace dialogue {
namespace {

using ::testing::ElementsAre;
using common::Attribute;
using common::AttributeKind;

Candidate Cand(const std::string& caption, float x, float y = 200, float w = 50, float h = 60) {
  Candidate c;
  c.caption = caption;
  c.box = {x, y, w, h};
  return CompleteCandidate(c);
}

common::AnnotatedPhrase Arg(const std::string& text) {
  common::AnnotatedPhrase a;
  a.text = text;
  return CompleteArgument(a);
}

std::vector<std::string> Texts(const std::vector<Attribute>& attributes) {
  std::vector<std::string> out;
  for (const Attribute& a : attributes) out.push_back(a.text);
  return out;
}

TEST(OptionLabelsTest, MergedColoursAreShownOnce) {
  const std::vector<Attribute> merged = {{"white", AttributeKind::kColour},
                                         {"red and white", AttributeKind::kColour},
                                         {"empty", AttributeKind::kState}};
  EXPECT_THAT(Texts(ShownAttributes(merged)), ElementsAre("red and white", "empty"));
}

TEST(OptionLabelsTest, ConflictingColoursKeepOnlyTheFirst) {
  const std::vector<Attribute> merged = {{"brown", AttributeKind::kColour},
                                         {"white", AttributeKind::kColour},
                                         {"metal", AttributeKind::kMaterial},
                                         {"metal", AttributeKind::kMaterial}};
  EXPECT_THAT(Texts(ShownAttributes(merged)), ElementsAre("brown", "metal"));
}

TEST(OptionLabelsTest, OneAttributeIsEnoughWhenItTellsTheOptionsApart) {
  std::vector<Candidate> c = {Cand("a red plastic cup", 10), Cand("a white ceramic cup", 200)};
  OptionNames names = NameOptions(c, {0, 1}, {}, "cup", RelationOptions());
  EXPECT_THAT(names.labels, ElementsAre("red cup", "white cup"));
}

TEST(OptionLabelsTest, TypeModifiersTellOptionsApartWhenNothingElseDoes) {
  Candidate steak = Cand("a knife", 10), carving = Cand("a knife", 200);
  steak.attributes = {{"steak", AttributeKind::kType}};
  carving.attributes = {{"carving", AttributeKind::kType}};
  OptionNames names = NameOptions({steak, carving}, {0, 1}, {}, "knife", RelationOptions());
  EXPECT_THAT(names.labels, ElementsAre("steak knife", "carving knife"));
}

TEST(OptionLabelsTest, LookAlikesAreNamedByPositionAmongThemselves) {
  std::vector<Candidate> c = {Cand("a red cup", 300), Cand("a red cup", 80),
                              Cand("a white cup", 500)};
  OptionNames names = NameOptions(c, {0, 1, 2}, {}, "cup", RelationOptions());
  EXPECT_THAT(names.labels, ElementsAre("red cup on the right", "red cup on the left", "white cup"));
}

TEST(OptionLabelsTest, ALandmarkOnlyOneOptionHasNamesIt) {
  std::vector<Candidate> c = {Cand("a red cup", 80, 220, 50, 60), Cand("a white cup", 300, 215, 50, 62)};
  const std::vector<Region> scene = {{{80, 220, 50, 60}, "a red cup"},
                                     {{300, 215, 50, 62}, "a white cup"},
                                     {{370, 180, 160, 100}, "a laptop"}};
  OptionNames names = NameOptions(c, {0, 1}, scene, "cup", RelationOptions());
  // Both are left of the laptop, so only "next to" tells the white cup apart.
  EXPECT_THAT(names.landmark_labels, ElementsAre("", "cup next to the laptop"));
}

TEST(OptionLabelsTest, KeepsTheArgumentsNumberAndTurnsThePossessiveRound) {
  common::AnnotatedPhrase gloves = Arg("my gloves");
  ArgumentNoun noun = NounOfArgument(gloves);
  EXPECT_EQ(noun.noun, "gloves");
  EXPECT_TRUE(noun.plural);
  EXPECT_TRUE(noun.possessive);
  noun = NounOfArgument(Arg("the red cup"));
  EXPECT_EQ(noun.noun, "red cup");
  EXPECT_FALSE(noun.plural);
  EXPECT_FALSE(noun.possessive);
}

TEST(OptionLabelsTest, DropsAWordRepeatedRightAfterItself) {
  EXPECT_EQ(DropRepeatedWords("the white white chair"), "the white chair");
  EXPECT_EQ(DropRepeatedWords("a cup and a cup"), "a cup and a cup");
}

// --- Whole questions (question.h) with these names.

std::string AskText(State state, const std::string& argument, std::vector<Candidate> candidates,
                    int attempt = 0, std::vector<Region> scene = {}) {
  AskInput in;
  in.state = state;
  in.argument.text = argument;
  in.candidates = std::move(candidates);
  in.seed = 3;  // Phrasing == attempt.
  in.attempt = attempt;
  in.scene_regions = std::move(scene);
  absl::StatusOr<AskResult> r = Ask(in, AskOptions());
  EXPECT_TRUE(r.ok()) << r.status();
  return r.ok() && r->question.has_value() ? r->question->text : "";
}

TEST(OptionLabelsTest, NamesAtMostThreeOptionsThenOneOther) {
  std::vector<Candidate> c = {Cand("a red cup", 10), Cand("a blue cup", 100),
                              Cand("a green cup", 200), Cand("a white cup", 300)};
  EXPECT_EQ(AskText(State::kAA, "the cup", c, 0),
            "I see a red cup, a blue cup, a green cup and one other. Which one did you mean?");
  EXPECT_EQ(AskText(State::kAA, "the cup", c, 2),
            "Do you mean the red cup, the blue cup, the green cup or one other?");
}

TEST(OptionLabelsTest, MergedChairIsNotWhiteRedAndWhite) {
  Candidate a = Cand("a chair", 10), b = Cand("a chair", 300);
  a.attributes = {{"white", AttributeKind::kColour}, {"red and white", AttributeKind::kColour}};
  b.attributes = {{"brown", AttributeKind::kColour}, {"white", AttributeKind::kColour}};
  EXPECT_EQ(AskText(State::kAA, "the chair", {a, b}, 2),
            "Do you mean the red and white chair or the brown chair?");
}

TEST(OptionLabelsTest, NotFoundKeepsPluralAndPossessive) {
  std::vector<Candidate> none = {Cand("a lamp", 10)};
  EXPECT_EQ(AskText(State::kNF, "my gloves", none, 0), "I can't find your gloves. What should I do?");
  EXPECT_EQ(AskText(State::kNF, "the keys", none, 2),
            "There are no keys that I can see. What should I do instead?");
  EXPECT_EQ(AskText(State::kNF, "the red cup", none, 0),
            "I can't find any red cup. What should I do?");
}

// Every AA and AOA question over sets of 2-6 chairs with merged, conflicting
// attributes: no word twice in a row, no "1 others", one colour set per
// option, at most three options named, and a plural after a count.
TEST(OptionLabelsTest, QuestionsOverCrowdedScenesKeepTheirGrammar) {
  const std::vector<std::vector<Attribute>> looks = {
      {{"white", AttributeKind::kColour}, {"red and white", AttributeKind::kColour}},
      {{"brown", AttributeKind::kColour}, {"white", AttributeKind::kColour}},
      {{"white", AttributeKind::kColour}, {"metal", AttributeKind::kMaterial}},
      {{"white", AttributeKind::kColour}},
      {},
      {{"empty", AttributeKind::kState}, {"white", AttributeKind::kColour}}};
  const lexicon::Lexicon& lex = lexicon::Lexicon::Get();
  for (size_t n = 2; n <= looks.size(); ++n) {
    std::vector<Candidate> chairs;
    for (size_t i = 0; i < n; ++i) {
      Candidate c = Cand("a chair", 40.0f + 90 * i);
      c.attributes = looks[i];
      chairs.push_back(c);
    }
    for (State state : {State::kAA, State::kAOA}) {
      for (int phrasing = 0; phrasing < 3; ++phrasing) {
        AskInput in;
        in.state = state;
        in.argument.text = "the chair";
        in.candidates = chairs;
        in.seed = 3;
        in.attempt = phrasing;
        absl::StatusOr<AskResult> r = Ask(in, AskOptions());
        ASSERT_TRUE(r.ok());
        const std::string& text = r->question->text;
        EXPECT_EQ(DropRepeatedWords(text), text);
        EXPECT_EQ(text.find(" 1 others"), std::string::npos) << text;
        EXPECT_EQ(text.find(" 1 chair"), std::string::npos) << text;
        if (state == State::kAOA) EXPECT_NE(text.find(std::to_string(n) + " "), std::string::npos);
        for (const Option& o : r->question->options) {
          // Colour words form one run ("red and white"), never two ("white red and white").
          int runs = 0;
          bool in_run = false;
          for (absl::string_view w : absl::StrSplit(o.label, ' ')) {
            const bool colour = lex.KindOf(w) == AttributeKind::kColour;
            if (colour && !in_run) ++runs;
            in_run = colour || (in_run && w == "and");
          }
          EXPECT_LE(runs, 1) << o.label;
        }
        if (state == State::kAA && n > 3) {
          // "a, b, c and 2 others": three named items, then the summary.
          size_t commas = 0;
          for (size_t at = text.find(", "); at != std::string::npos; at = text.find(", ", at + 1)) {
            ++commas;
          }
          EXPECT_EQ(commas, 2u) << text;
          EXPECT_NE(text.find("other"), std::string::npos) << text;
        }
      }
    }
  }
}

}  // namespace
}  // namespace dialogue
