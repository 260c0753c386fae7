// Word-form relations between a reply's word and a caption's word that no list
// holds: a word that is one part of a closed compound ("flat" of "flathead",
// "bench" of "workbench", "paper" of "paperback") and the base of a regular
// comparative or superlative ("newer" -> "new", "biggest" -> "big", "nicer" ->
// "nice"). Pure functions on lower-case ASCII words; thread-safe.
#ifndef TTR_LEXICON_WORD_FORMS_H_
#define TTR_LEXICON_WORD_FORMS_H_

#include <string>
#include <vector>

#include "absl/strings/string_view.h"

namespace lexicon {

// True when `compound` is `part` joined to another word of at least three
// letters, before or after it ("flathead" = "flat" + "head"). `part` must have
// at least four letters (so "cup" is no part of "cupboard") and differ from
// `compound`.
bool IsCompoundPart(absl::string_view part, absl::string_view compound);

// The bases a regular comparative or superlative may come from, most likely
// first: "newer" -> {"new"}, "bigger" -> {"bigg", "big"}, "nicer" -> {"nic",
// "nice"}, "happiest" -> {"happi", "happy"}; empty when the word does not end
// in "er" / "est" or would leave fewer than two letters. Callers keep the
// bases a list knows.
std::vector<std::string> ComparativeBases(absl::string_view word);

}  // namespace lexicon

#endif  // TTR_LEXICON_WORD_FORMS_H_
