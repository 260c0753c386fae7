// Stage 6 of answer reading: the reply as a description to ground again, with
// cue words, fillers and punctuation removed and "one" replaced by the
// argument's object: "no, the green one instead" -> "the green cup". Pure;
// thread-safe.
#ifndef TTR_SERVICES_DIALOGUE_REWRITE_H_
#define TTR_SERVICES_DIALOGUE_REWRITE_H_

#include <string>
#include <vector>

#include "services/dialogue/answer_context.h"
#include "services/dialogue/cue_tagger.h"
#include "services/dialogue/references.h"

namespace dialogue {

std::string RewriteDescription(const std::vector<std::string>& tokens, const CueTags& tags,
                               const References& refs, const AnswerContext& ctx);

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_REWRITE_H_
