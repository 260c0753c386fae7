#include "lexicon/tokenizer.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace lexicon {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

TEST(TokenizerTest, LowercasesAndSplitsPunctuation) {
  EXPECT_THAT(Tokenize("Bring me the RED cup, please!"),
              ElementsAre("bring", "me", "the", "red", "cup", ",", "please", "!"));
}

TEST(TokenizerTest, SplitsContractionsPtbStyle) {
  EXPECT_THAT(Tokenize("don't"), ElementsAre("do", "n't"));
  EXPECT_THAT(Tokenize("I'm sure it's here"), ElementsAre("i", "'m", "sure", "it", "'s", "here"));
  EXPECT_THAT(Tokenize("it\xE2\x80\x99s"), ElementsAre("it", "'s"));
  EXPECT_THAT(Tokenize("we'll"), ElementsAre("we", "'ll"));
}

TEST(TokenizerTest, SplitsContractionsTypedWithoutTheApostrophe) {
  EXPECT_THAT(Tokenize("dont thats im"), ElementsAre("do", "n't", "that", "'s", "i", "'m"));
  EXPECT_THAT(Tokenize("Dont!"), ElementsAre("do", "n't", "!"));
}

TEST(TokenizerTest, KeepsHyphenatedWordsAndNumbers) {
  EXPECT_THAT(Tokenize("a black-and-white t-shirt"), ElementsAre("a", "black-and-white", "t-shirt"));
  EXPECT_THAT(Tokenize("2 cups of 3.5 litres"), ElementsAre("2", "cups", "of", "3.5", "litres"));
}

TEST(TokenizerTest, DropsQuotesAndBrackets) {
  EXPECT_THAT(Tokenize("the \"blue\" (plastic) mug"), ElementsAre("the", "blue", "plastic", "mug"));
}

TEST(TokenizerTest, EmptyAndSpaceOnlyTextHaveNoTokens) {
  EXPECT_THAT(Tokenize(""), IsEmpty());
  EXPECT_THAT(Tokenize("  \t "), IsEmpty());
}

TEST(TokenizerTest, KeepsNonAsciiBytesInsideWords) {
  EXPECT_THAT(Tokenize("caf\xC3\xA9 table"), ElementsAre("caf\xC3\xA9", "table"));
}

}  // namespace
}  // namespace lexicon

TEST(TokenizerTest, JoinTokensPutsCliticsAndPunctuationBackOnTheirWord) {
  EXPECT_EQ(lexicon::JoinTokens(lexicon::Tokenize("grandma's watch")), "grandma's watch");
  EXPECT_EQ(lexicon::JoinTokens(lexicon::Tokenize("I don't know, maybe")), "i don't know, maybe");
  EXPECT_EQ(lexicon::JoinTokens({}), "");
  for (const char* text : {"the kids' toys", "it's the one i'm after!", "red cup"}) {
    const std::vector<std::string> tokens = lexicon::Tokenize(text);
    EXPECT_EQ(lexicon::Tokenize(lexicon::JoinTokens(tokens)), tokens) << text;
  }
}
