// Stage 1 of answer reading: the reply's tokens, with letter runs collapsed
// ("nooo" -> "no"), words glued to "one" split ("whiteone" -> "white one") and
// typos corrected against the words in play (this scene's captions and
// argument first, then the cue lists, then everyday words). Pure; thread-safe.
#ifndef TTR_SERVICES_DIALOGUE_NORMALIZE_H_
#define TTR_SERVICES_DIALOGUE_NORMALIZE_H_

#include <string>
#include <utility>
#include <vector>

#include "services/dialogue/answer_context.h"

namespace dialogue {

struct NormalizedAnswer {
  std::vector<std::string> tokens;
  int corrections = 0;  // Words replaced by typo correction.
};

// The raw tokens of the reply: the annotation's tokens when it has any, else
// the shared tokenizer's.
std::vector<std::string> RawTokens(const AnswerContext& ctx, const std::string& answer);

// A reply that takes back what it said ("the white one, no wait, the red one",
// "red, i mean white"): only the words after the last correction marker ("no
// wait", "wait no", "i mean", "or rather") that follows something said are kept.
// "no wait, yes" and "i mean the red one" are unchanged.
std::vector<std::string> KeepSelfCorrection(std::vector<std::string> tokens);

NormalizedAnswer Normalize(const std::vector<std::string>& raw, const AnswerContext& ctx,
                           bool correct_typos);

// Collapses runs of three or more equal letters: "nooo" -> "no", "yesss" -> "yes".
std::string CollapseRuns(const std::string& token);

// A correction target and its preference (0 scene, 1 cue lists, 2 everyday words).
using Target = std::pair<std::string, int>;

// The closest target within AllowedEdits(token); a 2-3 letter word only to a
// same-initial target of at most two more letters that contains it in order
// ("ys" -> "yes", "wht" -> "white"). Ties go to the preferred rank, then a
// same first letter. "" when none.
std::string CorrectTypo(const std::string& token, const std::vector<Target>& scene);

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_NORMALIZE_H_
