#include "services/dialogue/yes_no.h"

#include "services/dialogue/answer_context.h"
#include "services/dialogue/cues.h"

namespace dialogue {
namespace {

// Strong negation: an intensified no ("absolutely not", "definitely not that")
// outweighs a later yes-like phrase ("absolutely not, that's my sister's"); a
// plain no still yields to a later yes ("no wait, yes", "no no, that's fine").
bool StrongNo(const std::vector<std::string>& tokens, const CueTags& tags) {
  const CueLexicon& cues = CueLexicon::Get();
  for (const auto& [pos, cue] : tags.cues) {
    if (cue != Cue::kNo) continue;
    if (pos > 0 && cues.IsIntensifier(tokens[pos - 1]) && tokens[pos - 1] != "just" &&
        tokens[pos - 1] != "actually") {
      return true;
    }
  }
  return false;
}

// "that's the ...", "that's my ...", "it's the ..." (not "that's the one"):
// a yes only by naming the offered object. After a no it says what the offered
// object is ("no, that's my dad's", "no, that's the polyester one").
bool NamingYes(const std::vector<std::string>& tokens, size_t pos) {
  auto at = [&](size_t k) -> const std::string& { return TokenAt(tokens, k); };
  const std::string& verb = at(pos + 1);
  const std::string& det = at(pos + 2);
  return (at(pos) == "that" || at(pos) == "it") && (verb == "'s" || verb == "is") &&
         (det == "the" || det == "my") && at(pos + 3) != "one" && !at(pos + 3).empty();
}

// "no, that's the one for the bins", "no that's for the air con": after a no,
// a yes phrase on "that" / "it" that the clause goes on past says what the
// offered object is; "no wait, that's the one" ends there and is a yes.
bool CommentAfterNo(const std::vector<std::string>& tokens, const CueTags& tags, size_t pos) {
  const std::string& first = tokens[pos];
  if (first != "that" && first != "it" && first != "this") return false;
  size_t k = pos;
  while (k < tokens.size() && tags.per_token[k] == Cue::kYes) ++k;
  return k < tokens.size() && !IsPunct(tokens[k]);
}

}  // namespace

Cue YesNo(const std::vector<std::string>& tokens, const CueTags& tags) {
  if (StrongNo(tokens, tags)) return Cue::kNo;
  Cue last = Cue::kNone;
  bool saw_no = false;
  for (const auto& [pos, cue] : tags.cues) {
    if (cue == Cue::kNo) saw_no = true;
    if (cue == Cue::kYes && saw_no &&
        (NamingYes(tokens, pos) || CommentAfterNo(tokens, tags, pos))) {
      continue;
    }
    if (cue == Cue::kYes || cue == Cue::kNo) last = cue;
  }
  return last;
}

// "neither, they're both wrong", "none of them, any other cup": a no that
// rejects every offered candidate outweighs a don't-care word, unless a yes follows.
bool RejectsAll(const std::vector<std::string>& tokens, const CueTags& tags) {
  if (YesNo(tokens, tags) == Cue::kYes) return false;
  for (const auto& [pos, cue] : tags.cues) {
    if (cue != Cue::kNo) continue;
    const std::string& t = tokens[pos];
    if (t == "neither" || t == "none" || t == "wrong") return true;
  }
  return false;
}

// An unsure phrase at or after the last yes ("yes, i'm not sure", "sure? no
// idea") holds the yes back; one before it ("let me think... please do",
// "hang on, yes that's it") was a pause before the answer.
bool UnsureAfterYes(const CueTags& tags) {
  size_t last_yes = 0;
  for (const auto& [pos, cue] : tags.cues) {
    if (cue == Cue::kYes) last_yes = pos;
  }
  for (const auto& [pos, cue] : tags.cues) {
    if (cue == Cue::kUnsure && pos >= last_yes) return true;
  }
  return false;
}

}  // namespace dialogue
