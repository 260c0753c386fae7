// What every answer-reading stage reads besides the reply: the argument and
// candidates completed from their captions, the candidates the question
// offered (in option order), the words of each caption, the expected kind of
// answer and the scene. Built once per Interpret call; plain data.
#ifndef TTR_SERVICES_DIALOGUE_ANSWER_CONTEXT_H_
#define TTR_SERVICES_DIALOGUE_ANSWER_CONTEXT_H_

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/phrase.h"
#include "services/dialogue/dialogue_types.h"
#include "services/dialogue/interpret.h"

namespace dialogue {

struct AnswerContext {
  common::AnnotatedPhrase argument;                  // Head and attributes filled in.
  std::vector<Candidate> candidates;                 // Heads and attributes filled in.
  std::vector<std::set<std::string>> caption_words;  // Singular caption and attribute words.
  std::vector<int> considered;                       // Offered candidates, in option order.
  AnswerKind expected = AnswerKind::kUnspecified;
  int image_width = 0;
  std::vector<Region> scene;                         // Every region of the scene.
  std::optional<common::AnnotatedPhrase> annotated;  // The language service's analysis.
};

AnswerContext MakeContext(const InterpretInput& input);

// One-character punctuation token.
bool IsPunct(const std::string& token);
// tokens[i], or "" past the end.
const std::string& TokenAt(const std::vector<std::string>& tokens, size_t i);
// A word naming the argument's or a candidate's object (singular or plural).
bool IsObjectWord(const AnswerContext& ctx, const std::string& token);
// True when candidate c's caption or attributes contain the word (singularised).
bool CandidateHasWord(const AnswerContext& ctx, int c, const std::string& word);
// True when candidate c has the attribute (lexicon AttributeMatches) or every word of it.
bool CandidateMatchesAttribute(const AnswerContext& ctx, int c, const std::string& attribute);
// True when tokens[i] == "right" names a side rather than agreement ("the right
// one", "on the right"; answering "which one?" a bare "right" unless "that's right").
bool PositionalRight(const AnswerContext& ctx, const std::vector<std::string>& tokens, size_t i);

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_ANSWER_CONTEXT_H_
