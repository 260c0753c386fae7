// Stage 2 of answer reading: marks the cue phrases of the reply (yes, no, any,
// abort, unsure; data/dialogue/cues/), longest match first, and reads their
// scope over the whole reply: "not" before a reference negates the reference
// ("not the red one"), a yes right after a negation is a no ("not good"),
// "not anything" is a stop, intensifiers and fillers between a negation and a
// cue are skipped ("not really ok", "no, definitely not"). Pure; thread-safe.
#ifndef TTR_SERVICES_DIALOGUE_CUE_TAGGER_H_
#define TTR_SERVICES_DIALOGUE_CUE_TAGGER_H_

#include <string>
#include <utility>
#include <vector>

#include "services/dialogue/answer_context.h"
#include "services/dialogue/cues.h"

namespace dialogue {

struct CueTags {
  std::vector<Cue> per_token;                 // Cue of each token (kNone outside cues).
  std::vector<std::pair<size_t, Cue>> cues;   // Each cue phrase: first token, cue.
  bool negated_reference = false;             // "not the red one", "no, not the left".
  std::vector<size_t> negations;              // Tokens that negate the reference after them.
  bool other_one = false;                     // "the other one", "the other".

  bool Has(Cue cue) const;
  // The last yes or no cue; kNone when there is neither.
  Cue LastYesNo() const;
};

CueTags TagCues(const std::vector<std::string>& tokens, const AnswerContext& ctx);

// True when the word after "not" (skipping determiners) is a reference: an
// attribute, position, ordinal, size or object word.
bool NegatesReference(const std::vector<std::string>& tokens, size_t i, const AnswerContext& ctx);

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_CUE_TAGGER_H_
