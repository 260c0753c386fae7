#include "services/dialogue/criteria.h"

#include "services/dialogue/answer_context.h"
#include "services/dialogue/cues.h"
#include "services/dialogue/word_classes.h"

namespace dialogue {
namespace {

// Verbs that state a property of the object after "whichever (one)".
bool PropertyVerb(const std::string& t) {
  return t == "is" || t == "'s" || t == "are" || t == "'re" || t == "has" || t == "have" ||
         t == "looks" || t == "look" || t == "seems" || t == "feels" || t == "was" || t == "were" ||
         t == "does" || t == "did" || t == "holds" || t == "got" || t == "n't";
}

}  // namespace

Criterion DontCareCriterion(const std::vector<std::string>& tokens, const CueTags& tags) {
  const CueLexicon& cues = CueLexicon::Get();
  size_t i = 0;
  while (i < tokens.size() && tokens[i] != "whichever" && tokens[i] != "whatever") ++i;
  if (i == tokens.size() || tags.per_token[i] != Cue::kAny) return Criterion::kNone;
  ++i;
  while (i < tokens.size() && cues.IsOneWord(tokens[i])) ++i;
  const std::string& first = TokenAt(tokens, i);
  const std::string& second = TokenAt(tokens, i + 1);
  // A subject and its verb: "whichever my wife used", "whichever you can reach".
  const bool subject = (cues.IsSubject(first) || first == "you" || IsPossessive(first)) &&
                       !second.empty() &&
                       !IsPunct(second);
  if (!PropertyVerb(first) && !subject) return Criterion::kNone;
  for (size_t k = i; k < tokens.size() && !IsPunct(tokens[k]); ++k) {
    const std::string& t = tokens[k];
    if (t == "you" || t == "your" || cues.IsEasyCriterion(t) || tags.per_token[k] == Cue::kAny ||
        tags.per_token[k] == Cue::kYes) {
      return Criterion::kConvenience;  // "whichever is easier", "whichever's closer is fine".
    }
  }
  // "whichever is clean, they're all clean": every one meets it.
  for (size_t k = i; k < tokens.size(); ++k) {
    if (tokens[k] == "all" || tokens[k] == "both") return Criterion::kConvenience;
  }
  return Criterion::kProperty;
}

}  // namespace dialogue
