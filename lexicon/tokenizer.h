// Tokenizer of the team convention: lowercase; whitespace-separated words;
// , . ! ? ; : are separate tokens; PTB-style contractions ("don't" -> "do"
// "n't", "i'm" -> "i" "'m"); hyphenated words and numbers stay one token.
// Pure functions; thread-safe.
#ifndef TTR_SERVICES_LANGUAGE_TOKENIZER_H_
#define TTR_SERVICES_LANGUAGE_TOKENIZER_H_

#include <string>
#include <vector>

#include "absl/strings/string_view.h"

namespace language {

// Splits `text` (UTF-8; non-ASCII bytes are kept inside words) into tokens.
// Other punctuation (quotes, brackets) is dropped. Never fails.
std::vector<std::string> Tokenize(absl::string_view text);

}  // namespace language

#endif  // TTR_SERVICES_LANGUAGE_TOKENIZER_H_
