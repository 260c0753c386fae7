// Language, grounding and dialogue read every lexicon word the same way: one
// kind, one canonical form, one meaning of "matches" (issue 13).
#include <string>

#include "gtest/gtest.h"
#include "lexicon/lexicon.h"
#include "lexicon/tokenizer.h"
#include "services/dialogue/text.h"
#include "services/grounding/lexicon.h"
#include "services/grounding/matching.h"

namespace {

using common::AttributeKind;
using common::Attribute;

const lexicon::Lexicon& Lex() { return lexicon::Lexicon::Get(); }

TEST(LexiconConsistencyTest, EveryWordHasOneKindAndOneCanonicalFormEverywhere) {
  const std::vector<std::string> words = Lex().AttributeWordList();
  ASSERT_GT(words.size(), 200u);
  for (const std::string& w : words) {
    const AttributeKind kind = Lex().KindOf(w);
    EXPECT_NE(kind, AttributeKind::kUnspecified) << w;
    // Grounding reads kinds and canonical words through matching.h.
    EXPECT_EQ(grounding::KindOf({w, AttributeKind::kUnspecified}), kind) << w;
    ASSERT_EQ(grounding::AttributeWords(w).size(), 1u) << w;
    EXPECT_EQ(grounding::AttributeWords(w)[0], Lex().Canonical(w)) << w;
    // Dialogue through text.h.
    EXPECT_EQ(dialogue::AttributeKindOf(w), kind) << w;
    EXPECT_EQ(dialogue::NormalizeColour(w), Lex().Canonical(w)) << w;
    // Language's analyzer and features call Lexicon::KindOf directly (no table
    // of their own to disagree with); its tokenizer keeps the word whole.
    EXPECT_EQ(lexicon::Tokenize(w), std::vector<std::string>{w}) << w;
  }
}

TEST(LexiconConsistencyTest, MatchingMeansTheSameInGroundingAndDialogue) {
  const std::vector<std::string> words = Lex().AttributeWordList();
  const char* wanted[] = {"red", "dark blue", "red and white", "grey", "navy", "big", "wooden"};
  for (const char* a : wanted) {
    for (const std::string& b : words) {
      const bool m = Lex().AttributeMatches(a, b);
      EXPECT_EQ(grounding::AttributeMatches({a, Lex().KindOf(a)}, {b, Lex().KindOf(b)}), m)
          << a << " / " << b;
      EXPECT_EQ(dialogue::AttributeMatches(a, b), m) << a << " / " << b;
    }
  }
}

TEST(LexiconConsistencyTest, ObjectsAndPluralsAgree) {
  grounding::BuiltinLexicon builtin;
  for (const auto& [a, b] : std::vector<std::pair<std::string, std::string>>{
           {"mug", "cup"}, {"laptop", "computer"}, {"bottle", "flask"}, {"sofa", "couch"},
           {"cup", "plate"}, {"tv", "television"}, {"knives", "knife"}, {"shoes", "sneaker"}}) {
    EXPECT_EQ(builtin.SameObject(a, b), Lex().SameObject(a, b)) << a << " / " << b;
    EXPECT_EQ(dialogue::SameObject(a, b), Lex().SameObject(a, b)) << a << " / " << b;
  }
  for (const char* w : {"cups", "glasses", "shoes", "knives", "people", "batteries"}) {
    EXPECT_EQ(builtin.Stem(w), Lex().Singular(w)) << w;
    EXPECT_EQ(dialogue::Singular(w), Lex().Singular(w)) << w;
  }
}

}  // namespace
