// Replies that ask back instead of answering: a question to the robot ("are
// you sure it's brown?", "why do you ask", "what colour is the cap", "does it
// have a handle", "how long is it"). Read by decide.h before any reference
// counts: a question names nothing to fetch. Pure; thread-safe.
#ifndef TTR_SERVICES_DIALOGUE_ASKS_BACK_H_
#define TTR_SERVICES_DIALOGUE_ASKS_BACK_H_

#include <string>
#include <vector>

namespace dialogue {

// A question back ("are you sure it's brown?"): ends with "?" and opens, after
// glue words, with an auxiliary or a wh-word.
bool IsCounterQuestion(const std::vector<std::string>& tokens);

// "why do you ask", "who knows", "what are my options": a reply opening with a
// question word asks back even without a question mark ("whichever" and
// "whatever" are single words and never match).
bool OpensWithQuestionWord(const std::vector<std::string>& tokens);

// "what colour is the cap", "what do you mean you cant find it", "which one
// is newer": a question word, perhaps a noun ("what colour"), then an
// auxiliary asks back, whatever it names; "what about the blue one" does not.
bool AsksWithAuxiliary(const std::vector<std::string>& tokens);

// "how long is it", "which desk did you look at", "what colour is that": the
// auxiliary of a question word is followed by a pronoun, so the reply asks
// about the object or the robot, whatever it names.
bool AsksAboutAPronoun(const std::vector<std::string>& tokens);

// "does it have a handle", "is that the one from yesterday": a yes/no question
// about the offered object (an auxiliary, then it / that / this / there) asks
// back, whatever it names; "can you bring the mug" is a request.
bool AsksAboutTheObject(const std::vector<std::string>& tokens);

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_ASKS_BACK_H_
