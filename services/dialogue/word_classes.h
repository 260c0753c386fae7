// Word classes the answer reader asks about: attribute words, nouns the
// lexicons know, and whether a reply marks a word as a noun. Thread-safe.
#ifndef TTR_SERVICES_DIALOGUE_WORD_CLASSES_H_
#define TTR_SERVICES_DIALOGUE_WORD_CLASSES_H_

#include <string>
#include <vector>

#include "services/dialogue/answer_context.h"
#include "services/dialogue/dialogue_types.h"

namespace dialogue {

// A word of a known attribute kind ("red", "wooden").
bool IsAttributeWord(const std::string& t);

// A noun the shared lexicon or the cue lists know (synonym groups, compounds,
// everyday words).
bool KnownNoun(const std::string& w);

// A noun the shared lexicon knows (synonym groups, compounds); unlike
// KnownNoun not the everyday-word list, which also holds verbs ("know", "keep").
bool LexiconNoun(const std::string& w);

// A word naming a kind of attribute ("colour doesn't matter", "the size is
// wrong"): it talks about the objects, it is none.
bool NamesAttributeKind(const std::string& w);

// A possessive determiner ("my", "your", "their"): after it a position word is
// a noun ("my back hurts"), not a side.
bool IsPossessive(const std::string& w);

// A word that can name where something is: a noun the lists know, a word
// WordNet lacks, or one with a physical sense whose first sense is no time,
// quantity, act, event, phenomenon or state ("at three", "on the weather", "at
// the meeting" name no landmark; "the label", "the garden" do).
bool CanBeLandmark(const std::string& w);

// True when the words before tokens[i] mark it as a noun: attribute words ("a
// green bottle"), or a determiner, perhaps with a compound's modifier between
// ("the allen key"), before a noun the lists know, or, when not answering
// "which one?", a noun whose first WordNet sense is concrete ("the dishwasher").
bool MarkedAsNoun(const std::vector<std::string>& tokens, size_t i, AnswerKind expected);

// True when tokens[i] opens a relation to a landmark (a noun follows after
// optional "to"/"of"/determiners/attributes), as opposed to a position ("on the
// left", "the near one", "in front").
bool IsRelation(const std::vector<std::string>& tokens, size_t i);

// A word of some candidate's caption or some scene region's caption (singular).
bool InScene(const AnswerContext& ctx, const std::string& w);

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_WORD_CLASSES_H_
