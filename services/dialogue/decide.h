// Stage 5 of answer reading: the act from the cues, the references and what
// they resolved to, in order of precedence: abort, a question back (unclear),
// a new description (rephrase), any, an answer to "what should I do?", a
// reply insisting on the requested attribute (deny), a negated reference, a
// unique choice, yes, no, a bare hedge (a reluctant yes), else unclear. Pure;
// thread-safe.
#ifndef TTR_SERVICES_DIALOGUE_DECIDE_H_
#define TTR_SERVICES_DIALOGUE_DECIDE_H_

#include <string>
#include <vector>

#include "services/dialogue/answer_context.h"
#include "services/dialogue/asks_back.h"
#include "services/dialogue/cue_tagger.h"
#include "services/dialogue/references.h"
#include "services/dialogue/resolve.h"

namespace dialogue {

// Everything the earlier stages found.
struct Reading {
  std::vector<std::string> tokens;
  int corrections = 0;
  CueTags tags;
  References refs;
  Resolution resolution;
};

Interpretation Decide(const Reading& reading, const AnswerContext& ctx);

// The whole reply is a hedge leaning to yes ("i guess", "probably"), answering
// a yes/no question.
bool IsBareHedge(const std::vector<std::string>& tokens, AnswerKind expected);

// The whole reply is emphasis without a cue ("100 percent", "for sure"),
// answering a yes/no question and not asked back ("really?"): an emphatic yes.
bool IsBareIntensifier(const std::vector<std::string>& tokens, AnswerKind expected);

// The whole reply is thanks or praise ("lovely, thank you", "cheers") to a
// yes/no question or an acknowledgement: it accepts.
bool IsBareThanks(const std::vector<std::string>& tokens, AnswerKind expected);

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_DECIDE_H_
