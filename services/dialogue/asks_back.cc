#include "services/dialogue/asks_back.h"

#include "services/dialogue/answer_context.h"
#include "services/dialogue/cues.h"

namespace dialogue {

bool IsCounterQuestion(const std::vector<std::string>& tokens) {
  if (tokens.empty() || tokens.back() != "?") return false;
  const CueLexicon& cues = CueLexicon::Get();
  for (const std::string& t : tokens) {
    if (cues.IsGlue(t)) continue;
    return cues.IsQuestionOpener(t);
  }
  return false;
}

// "why do you ask", "who knows", "what are my options": a reply opening with a
// question word asks back even without a question mark ("whichever" and
// "whatever" are single words and never match).
bool OpensWithQuestionWord(const std::vector<std::string>& tokens) {
  const CueLexicon& cues = CueLexicon::Get();
  for (const std::string& t : tokens) {
    if (cues.IsGlue(t) || IsPunct(t)) continue;
    return t == "what" || t == "why" || t == "who" || t == "how" || t == "where" || t == "when" ||
           t == "which";
  }
  return false;
}

// "what colour is the cap", "what do you mean you cant find it", "which one
// is newer": a question word, perhaps a noun ("what colour"), then an
// auxiliary asks back, whatever it names; "what about the blue one" does not.
bool AsksWithAuxiliary(const std::vector<std::string>& tokens) {
  const CueLexicon& cues = CueLexicon::Get();
  auto wh = [](const std::string& w) {
    return w == "what" || w == "which" || w == "why" || w == "how" || w == "where" || w == "who";
  };
  size_t i = 0;
  // Fillers are skipped, but not the question word itself ("which", "how" are fillers too).
  while (i < tokens.size() && !wh(tokens[i]) &&
         (cues.IsGlue(tokens[i]) || cues.IsFiller(tokens[i]) || IsPunct(tokens[i]))) {
    ++i;
  }
  if (i >= tokens.size() || !wh(tokens[i])) return false;
  for (size_t k = i + 1; k < tokens.size() && k <= i + 3; ++k) {
    const std::string& t = tokens[k];
    if (t == "is" || t == "are" || t == "was" || t == "were" || t == "do" || t == "does" ||
        t == "did" || t == "'s" || t == "'re") {
      return true;
    }
    if (IsPunct(t) || t == "about" || t == "if") return false;
  }
  return false;
}

// "how long is it", "which desk did you look at", "what colour is that": the
// auxiliary of a question word is followed by a pronoun, so the reply asks
// about the object or the robot, whatever it names.
bool AsksAboutAPronoun(const std::vector<std::string>& tokens) {
  for (size_t k = 0; k + 1 < tokens.size() && k < 5; ++k) {
    const std::string& t = tokens[k];
    if (t != "is" && t != "are" && t != "was" && t != "were" && t != "do" && t != "does" &&
        t != "did" && t != "'s") {
      continue;
    }
    const std::string& next = tokens[k + 1];
    return next == "it" || next == "that" || next == "this" || next == "they" || next == "you" ||
           next == "those";
  }
  return false;
}

// "does it have a handle", "is that the one from yesterday", "is the white one
// clean": a yes/no question about the offered object (an auxiliary, then it /
// that / this / there or a determiner) asks back, whatever it names; "can you
// bring the mug" is a request.
bool AsksAboutTheObject(const std::vector<std::string>& tokens) {
  const CueLexicon& cues = CueLexicon::Get();
  for (size_t i = 0; i + 1 < tokens.size(); ++i) {
    const std::string& t = tokens[i];
    if (cues.IsGlue(t) || IsPunct(t)) continue;
    const std::string& next = tokens[i + 1];
    return (t == "is" || t == "does" || t == "was" || t == "has" || t == "did") &&
           (next == "it" || next == "that" || next == "this" || next == "there" ||
            next == "the" || next == "either" || next == "any");
  }
  return false;
}

}  // namespace dialogue
