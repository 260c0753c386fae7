// Grammar baselines for ttr-eval built on the link-grammar parse (issue 3):
// semantic classes from the parse (head noun -> object, adjective and
// noun-modifier links -> attribute, nouns under a preposition ->
// spatial_landmark) and instructions (the first verb's lexicon -> task; the
// verb's object and its prepositional phrases -> argument spans by preposition).
// Pure functions over TokenInfo filled by a link-grammar FeatureExtractor.
#ifndef TTR_TOOLS_LANGUAGE_GRAMMAR_BASELINE_H_
#define TTR_TOOLS_LANGUAGE_GRAMMAR_BASELINE_H_

#include <string>
#include <vector>

#include "services/language/features.h"

namespace language {

// One class name per token ("object", "attribute", "spatial_landmark", "other").
std::vector<std::string> GrammarClasses(const std::vector<TokenInfo>& tokens);

struct GrammarInstruction {
  std::string task;               // "" when no verb is in the lexicon.
  std::vector<std::string> tags;  // BIO per token.
};
GrammarInstruction GrammarParse(const std::vector<TokenInfo>& tokens);

}  // namespace language

#endif  // TTR_TOOLS_LANGUAGE_GRAMMAR_BASELINE_H_
