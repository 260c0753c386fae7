// Text helpers of the dialogue library over the shared lexicon (lexicon/: the
// one tokenizer, noun morphology, attribute kinds and matching, object
// synonyms): "a"/"an", typo-tolerant word lookup and a lexicon-based reader of
// short descriptions ("a red and white mug on the table"). No model files, so
// the dialogue service stays free of language models. Pure; thread-safe.
#ifndef TTR_SERVICES_DIALOGUE_TEXT_H_
#define TTR_SERVICES_DIALOGUE_TEXT_H_

#include <memory>
#include <string>
#include <vector>

#include "absl/strings/string_view.h"
#include "common/phrase.h"

namespace dialogue {

// lexicon::Tokenize (the team convention).
std::vector<std::string> Tokenize(absl::string_view text);

// Plural of a singular English noun: "cup" -> "cups", "glass" -> "glasses",
// "knife" -> "knives", "battery" -> "batteries", "person" -> "people". A
// multi-word noun pluralises its last word.
std::string Plural(const std::string& noun);

// Singular of a plural noun ("cups" -> "cup", "boxes" -> "box"); words that are
// not recognisable plurals come back unchanged.
std::string Singular(const std::string& word);

// The word that counts a plural-only noun naming one thing ("pair" for "pants",
// "sunglasses"); "" for any other noun (the shared lexicon's plurals.tsv).
std::string CountWordOf(const std::string& noun);

// "a" or "an" for the phrase that follows: "an orange cup", "a unicorn",
// "an hour", "a one-way sign".
std::string IndefiniteArticle(const std::string& phrase);

// Kind of an attribute word or multi-word attribute ("red", "light blue",
// "red and white"); kUnspecified when not in the lexicon.
common::AttributeKind AttributeKindOf(absl::string_view attribute);

// The lexicon's canonical spelling of an attribute word: "grey" -> "gray".
std::string NormalizeColour(absl::string_view word);

// The words of an attribute that carry meaning, normalised: "red and white" ->
// {"red", "white"}, "light blue" -> {"light", "blue"}.
std::vector<std::string> AttributeWords(absl::string_view attribute);

// The lexicon's AttributeMatches: "red" matches "red and white", "grey" matches
// "gray", "dark blue" does not match "dark red".
bool AttributeMatches(absl::string_view wanted, absl::string_view seen);

// True when two object lemmas name the same kind of thing (the lexicon's
// SameObject: "mug" ~ "cup", "laptop" ~ "computer"), or a compound and its
// last word ("coffee mug" ~ "mug").
bool SameObject(const std::string& a, const std::string& b);

// Levenshtein distance with adjacent transpositions counted as one edit.
int EditDistance(absl::string_view a, absl::string_view b);

// Edits allowed when matching a misspelt word of this length: 0 below 4
// letters, 1 up to 7, 2 from 8.
int AllowedEdits(size_t length);

// Words that only glue a description together (articles, "one", pronouns).
bool IsFunctionWord(const std::string& word);

// A preposition that introduces a spatial landmark ("on", "next", "near").
bool IsSpatialPreposition(const std::string& word);

// What WordNet says a word can name: kThing when one of its noun senses is a
// physical entity ("sandals", "hardback"), kNoThing when WordNet knows the word
// and no noun sense of it is ("question", "sec", "usual", "cheers"), kUnknown
// when WordNet lacks the word or its database is missing (brand names, typos).
enum class Nameable { kUnknown, kThing, kNoThing };
Nameable WordNetNameable(const std::string& word);
// True when WordNet says the word names no physical thing: it cannot be the
// object of a new description.
// True when the first WordNet noun sense of the word is a concrete thing (an
// artifact, food, plant, natural object, substance or animal: "sandal"), not a
// generic word ("thing", "stuff") whose first sense is abstract.
bool WordNetFirstSenseIsThing(const std::string& word);
// WordNet's parts of speech of the word (lexicon::kWn* bits) and its number of
// senses over all of them; 0 when WordNet lacks it or its database is missing.
// The first WordNet noun sense is a time, quantity, act, event, phenomenon,
// process, state, feeling or cognition ("three", "weather", "meeting").
bool WordNetFirstSenseIsAbstract(const std::string& word);
int WordNetPosMask(const std::string& word);
int WordNetSenseCount(const std::string& word);
inline bool NamesNoThing(const std::string& word) {
  return WordNetNameable(word) == Nameable::kNoThing;
}

// A short description read with the built-in lexicon.
struct Description {
  std::vector<std::string> tokens;         // Tokenised text.
  std::string object_head;                 // Singular head noun; "" when none.
  std::vector<common::Attribute> attributes;  // In phrase order; "red and white" kept whole.
  std::string landmark;                    // Singular landmark noun; "" when none.
};

// Reads "a red and white plastic mug on the table": attributes are the lexicon
// words before the head (joined by "and" when they are colours), the head is
// the last other content word before the first spatial preposition, the
// landmark the last content word after it.
Description ReadDescription(absl::string_view text);

// What dialogue reads from a scene or candidate caption: its description and
// the singular of each of its tokens, in order.
struct CaptionReading {
  Description description;
  std::vector<std::string> singular_tokens;
};

// The reading of `caption`, computed once per distinct caption: a turn reads
// the same scene captions in Ask and in Interpret, and the next turn again. A
// bounded memo shared by all threads (the least recently used of 20,000
// captions is dropped first); the same answer as ReadDescription and Singular.
std::shared_ptr<const CaptionReading> ReadCaption(absl::string_view caption);

// Orders attributes the English way (size, state, shape, colour, pattern,
// material) and joins them: {"plastic", "red"} -> "red plastic"; two separate
// colours become "red and white".
std::string JoinAttributes(const std::vector<common::Attribute>& attributes);

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_TEXT_H_
