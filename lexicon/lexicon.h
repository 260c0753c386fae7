// The one lexicon every service reads words through: attribute words with their
// kind (colour, material, size, pattern, shape, state, type), canonical form and
// broader word; colour modifiers ("dark", "light"); object synonyms and close
// hypernyms; singular/plural; function and spatial words; apostrophe-less
// contractions for the tokenizer. The word lists are data files under
// data/lexicon/, compiled into the binary and parsed once on first use, so every
// process (servers, tools, tests) reads the same words. Immutable after
// construction; thread-safe.
//
//   const lexicon::Lexicon& lex = lexicon::Lexicon::Get();
//   lex.KindOf("dark blue");                      // kColour
//   lex.Canonical("grey");                        // "gray"
//   lex.AttributeMatches("red", "red and white");  // true
//   lex.AttributeMatches("dark blue", "dark red"); // false
//   lex.SameObject("mug", "cup");                 // true
#ifndef TTR_LEXICON_LEXICON_H_
#define TTR_LEXICON_LEXICON_H_

#include <memory>
#include <string>
#include <vector>

#include "absl/container/flat_hash_map.h"
#include "absl/container/flat_hash_set.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "absl/synchronization/mutex.h"
#include "absl/types/span.h"
#include "common/phrase.h"

namespace lexicon {

// The text of each word list, in the formats of data/lexicon/ (see the headers
// of those files). Empty lists are allowed.
struct LexiconSources {
  std::string attributes;        // attributes.tsv
  std::string colour_modifiers;  // colour_modifiers.txt
  std::string connectors;        // connectors.txt
  std::string synonyms;          // synonyms.txt
  std::string hypernyms;         // hypernyms.tsv
  std::string plurals;           // plurals.tsv
  std::string contractions;      // contractions.tsv
  std::string function_words;    // function_words.txt
  std::string spatial_words;     // spatial_words.txt
  std::string group_words;       // group_words.txt
  std::string determiners;       // determiners.txt
  std::string close_colours;     // close_colours.tsv
  std::string position_words;    // position_words.txt
};

// The lists compiled in from data/lexicon/ at build time.
const LexiconSources& BuiltinSources();

// One attribute word's entry.
struct AttributeEntry {
  common::AttributeKind kind = common::AttributeKind::kUnspecified;
  std::string canonical;  // The spelling compared and shown ("gray").
  std::string broader;    // Canonical of a more general word it also matches; "" if none.
};

class Lexicon {
 public:
  // The project lexicon (BuiltinSources()), parsed on first use. A parse error
  // in the compiled-in lists is a build defect and aborts with its line.
  static const Lexicon& Get();
  // Parses `sources`; fails with kInvalidArgument naming the list and line.
  static absl::StatusOr<std::unique_ptr<Lexicon>> Parse(const LexiconSources& sources);

  // --- Attribute words. Multi-word attributes are split on spaces, '-' and '/'
  // (a word listed with a hyphen, "off-white", is looked up whole first).

  // Entry of one attribute word (any case); nullptr when not in the lexicon.
  const AttributeEntry* Find(absl::string_view word) const;
  // Kind of an attribute, one or several words: a colour word makes it a colour
  // ("dark blue", "red and white"); otherwise the first known word's kind;
  // kUnspecified when no word is known.
  common::AttributeKind KindOf(absl::string_view attribute) const;
  // Canonical form of one word ("grey" -> "gray", "wood" -> "wooden"); the word
  // itself, lowercased, when unknown.
  std::string Canonical(absl::string_view word) const;
  // Canonical form of a whole attribute: its words canonicalised, connectors
  // dropped, colours joined by "and" ("grey/white" -> "gray and white").
  std::string CanonicalAttribute(absl::string_view attribute) const;
  // True for a word that qualifies a following colour ("dark" in "dark blue").
  bool IsColourModifier(absl::string_view word) const;
  // True for a word that joins the parts of one attribute ("and", "/").
  bool IsConnector(absl::string_view word) const;
  // The meaningful words of an attribute, canonical, connectors dropped, in
  // order, deduplicated: "Dark-Blue and white" -> {"dark", "blue", "white"}.
  std::vector<std::string> AttributeWords(absl::string_view attribute) const;
  // The hues of an attribute, canonical, modifiers dropped: "dark blue and
  // white" -> {"blue", "white"}; "plastic" -> {}.
  std::vector<std::string> ColoursOf(absl::string_view attribute) const;
  // True when a candidate's attribute `seen` satisfies the argument's `wanted`
  // (DESIGN.md 3): every word of `wanted` agrees with a word of `seen` (equal
  // canonical forms, or one is the other's broader word: "navy" ~ "blue",
  // "large" ~ "big"). Colours compare hues and shades apart: "red" matches "red
  // and white" (not the reverse), "dark blue" matches "blue" and not "dark red"
  // or "light blue"; a bare shade ("dark") needs the same shade.
  bool AttributeMatches(absl::string_view wanted, absl::string_view seen) const;
  // True when two colour values may be one object's, said by two people
  // (close_colours.tsv): every base colour of one is a colour of the other or
  // close to one ("grey" and "silver", "dark grey" and "silver", "colorful" and
  // "red"). Shades are ignored. False when either has no base colour.
  bool ColoursClose(absl::string_view a, absl::string_view b) const;
  // Order-free key of a set of attributes (canonical words joined by ','), for
  // "all the same" tests.
  std::string AttributeSetKey(absl::Span<const common::Attribute> attributes) const;
  // Every attribute word in the lexicon (sorted), for tests and tools.
  std::vector<std::string> AttributeWordList() const;

  // --- Object nouns. A compound may use ' ', '-' or '_' between its words;
  // only its last word is inflected.

  // Lowercased singular: "coffee cups" -> "coffee cup", "people" -> "person",
  // "glasses" -> "glass", "shoes" -> "shoe"; not a plural -> unchanged.
  std::string Singular(absl::string_view noun) const;
  // "cup" -> "cups", "glass" -> "glasses", "knife" -> "knives", "battery" ->
  // "batteries"; keeps the separators of a compound ("coffee cup" -> "coffee cups").
  std::string Plural(absl::string_view noun) const;
  // Synonym group of a noun (singularised, '_'-joined); -1 when in none.
  int SynonymGroup(absl::string_view noun) const;
  // True when `general` is listed as a close hypernym of `specific`.
  bool IsHypernym(absl::string_view general, absl::string_view specific) const;
  // True when two nouns name the same kind of object: equal after
  // singularising, synonyms, or one a listed hypernym of the other.
  bool SameObject(absl::string_view a, absl::string_view b) const;
  // The word that counts a plural-only noun naming one thing ("pair" for
  // "pants", "sunglasses", "scissors", or their WordNet lemmas "pant",
  // "sunglass"); "" for any other noun ("sheep" is its own plural but names
  // several). From plurals.tsv's third field.
  std::string CountWordOf(absl::string_view noun) const;
  // The name of one such thing from a lemma: "pant" -> "pants", "sunglass" ->
  // "sunglasses"; any other lemma unchanged.
  std::string OneThingForm(absl::string_view lemma) const;
  // True when a '_'- or space-joined compound is a listed noun ("coffee_mug").
  bool KnowsCompound(absl::string_view compound) const;

  // --- Closed word classes.
  bool IsFunctionWord(absl::string_view word) const;
  bool IsSpatialWord(absl::string_view word) const;
  // Where a thing is among its like ("left", "rear", "side"): before a noun, no type.
  bool IsPositionWord(absl::string_view word) const;
  // A count or collective word that makes a caption about several objects
  // ("two", "several", "row"); digits from 2 up count too.
  bool IsGroupWord(absl::string_view word) const;
  // A word that opens a noun phrase ("a", "the", "his").
  bool IsDeterminer(absl::string_view word) const;
  // PTB tokens of an apostrophe-less contraction ("dont" -> {"do", "n't"});
  // nullptr when `word` is not one.
  const std::vector<std::string>* BareContraction(absl::string_view word) const;

 private:
  Lexicon() = default;
  // Attribute split into lowercase words, connectors dropped; a hyphenated
  // piece stays whole when the lexicon lists it ("off-white").
  std::vector<std::string> SplitAttribute(absl::string_view attribute) const;
  // Group id, else -1, of an already normalised singular noun.
  int GroupOfNormal(const std::string& noun) const;
  bool SameObjectUncached(absl::string_view a, absl::string_view b) const;

  // SameObject's answers per "a\x1fb" (every turn asks the same pairs again);
  // cleared when it reaches kMaxSameObjectMemo entries.
  mutable absl::Mutex same_object_mu_;
  mutable absl::flat_hash_map<std::string, bool> same_object_memo_
      ABSL_GUARDED_BY(same_object_mu_);

  absl::flat_hash_map<std::string, AttributeEntry> attributes_;
  absl::flat_hash_set<std::string> colour_modifiers_;
  absl::flat_hash_set<std::string> connectors_;
  absl::flat_hash_map<std::string, int> synonym_group_;
  std::vector<std::vector<std::string>> groups_;
  absl::flat_hash_map<std::string, std::vector<std::string>> hypernyms_;  // specific -> general
  absl::flat_hash_map<std::string, std::string> plural_of_;
  absl::flat_hash_map<std::string, std::string> singular_of_;
  absl::flat_hash_map<std::string, std::vector<std::string>> contractions_;
  absl::flat_hash_set<std::string> function_words_;
  absl::flat_hash_set<std::string> spatial_words_;
  absl::flat_hash_set<std::string> position_words_;
  absl::flat_hash_set<std::string> group_words_;
  absl::flat_hash_set<std::string> determiners_;
  // Close colour pairs, both orders, "a\x1fb"; "a\x1f*" for a colour close to every colour.
  absl::flat_hash_set<std::string> close_colours_;
  absl::flat_hash_map<std::string, std::string> count_word_;  // "pants" -> "pair".
};

// The lines of a word list (the data/lexicon/ and data/dialogue/cues/ format):
// '#' starts a comment, blank lines are dropped, each kept line is trimmed and
// paired with its 1-based number for error messages.
std::vector<std::pair<int, std::string>> ListLines(absl::string_view text);

// Lowercases and joins the words of a compound with '_': "Coffee Table" ->
// "coffee_table"; leading, trailing and repeated separators are dropped.
std::string NormaliseCompound(absl::string_view text);

}  // namespace lexicon

#endif  // TTR_LEXICON_LEXICON_H_
