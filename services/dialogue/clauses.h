// Between cue tagging and references: the reply's clauses (split at punctuation
// and at "but", "because", "cos" ...; data/dialogue/cues/clause_breaks.txt) and
// which of them are statements about something else rather than an answer: a
// subject (subjects.txt) whose verb is no answer verb ("i was on the phone",
// "someone spilled juice", not "i want the green one", "i think the red"), or
// a noun followed by a verb ("the knife'll cut into plastic", "wood burns").
// A statement after a clause that already answered is the reason for the
// answer ("no, the blue one's broken", "the left one, the right one's got
// lipstick on it"): references skip it. A statement that opens the reply
// names nothing new to fetch. Pure; thread-safe.
#ifndef TTR_SERVICES_DIALOGUE_CLAUSES_H_
#define TTR_SERVICES_DIALOGUE_CLAUSES_H_

#include <string>
#include <vector>

#include "services/dialogue/answer_context.h"
#include "services/dialogue/cue_tagger.h"

namespace dialogue {

struct ClauseMarks {
  std::vector<bool> statement;  // Token inside a statement clause.
  std::vector<bool> reason;     // Token inside a statement after the answering clause.
  // Token inside a comment on the offered object ("it's beside the shed"):
  // where it is still says which one.
  std::vector<bool> on_offer;
};

ClauseMarks MarkClauses(const std::vector<std::string>& tokens, const CueTags& tags,
                        const AnswerContext& ctx);

// True when every occurrence of the word is inside a statement clause
// ("someone spilled juice everywhere": "spilled" describes nothing to fetch).
bool OnlyInStatements(const std::vector<std::string>& tokens, const ClauseMarks& marks,
                      const std::string& word);

// "my hands are full", "the coffee's getting cold", "the kids broke one": the
// noun tokens[i] is followed by a verb, so it is what a statement is about.
bool NounThenVerb(const std::vector<std::string>& tokens, size_t i, const AnswerContext& ctx);

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_CLAUSES_H_
