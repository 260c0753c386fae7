// Tokenizer of the team convention: lowercase; whitespace-separated words;
// , . ! ? ; : are separate tokens; PTB-style contractions ("don't" -> "do"
// "n't", "i'm" -> "i" "'m"; also typed without the apostrophe, "dont" -> "do"
// "n't", from the lexicon's contractions list); hyphenated words and numbers
// stay one token. The one tokenizer of every service. Pure; thread-safe.
#ifndef TTR_LEXICON_TOKENIZER_H_
#define TTR_LEXICON_TOKENIZER_H_

#include <string>
#include <vector>

#include "absl/strings/string_view.h"

namespace lexicon {

// Splits `text` (UTF-8; non-ASCII bytes are kept inside words) into tokens.
// Other punctuation (quotes, brackets) is dropped. Never fails.
std::vector<std::string> Tokenize(absl::string_view text);

// Tokens back into text for a sentence: spaces between words, clitics ("'s", "n't",
// "'m", ...) and , . ! ? ; : joined to the word before ("grandma" "'s" -> "grandma's").
std::string JoinTokens(const std::vector<std::string>& tokens);

}  // namespace lexicon

#endif  // TTR_LEXICON_TOKENIZER_H_
