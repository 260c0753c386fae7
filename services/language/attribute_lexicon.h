// Attribute words and their kinds (DESIGN.md section 3): colour, material,
// size, pattern, shape, state. Colour spellings are normalised ("grey" ->
// "gray", "colour" words like "navy" stay themselves), and two-colour
// attributes ("red and white", "black-and-white") are split into their
// colours for matching. A fixed built-in table; pure functions; thread-safe.
#ifndef TTR_SERVICES_LANGUAGE_ATTRIBUTE_LEXICON_H_
#define TTR_SERVICES_LANGUAGE_ATTRIBUTE_LEXICON_H_

#include <string>
#include <vector>

#include "absl/strings/string_view.h"
#include "common/phrase.h"

namespace language {

// Kind of one attribute word (lowercase, lemma or surface); kUnspecified when
// the word is not in the lexicon. A multi-word attribute ("red and white",
// "light blue", "dark-green") gets the kind of its words when they agree.
common::AttributeKind AttributeKindOf(absl::string_view attribute);

// Canonical spelling of a colour word: "grey" -> "gray", "greyish" -> "gray",
// "golden" -> "gold"; other words are returned unchanged.
std::string NormalizeColour(absl::string_view word);

// The colours named by an attribute, normalised: "red and white" ->
// {"red", "white"}, "dark blue" -> {"blue"}, "plastic" -> {}.
std::vector<std::string> ColoursOf(absl::string_view attribute);

// True when the argument attribute `wanted` is satisfied by the candidate
// attribute `seen`: equal after normalisation, or `wanted` names one of the
// colours of a multi-colour `seen` ("red" matches "red and white").
bool AttributeMatches(absl::string_view wanted, absl::string_view seen);

}  // namespace language

#endif  // TTR_SERVICES_LANGUAGE_ATTRIBUTE_LEXICON_H_
