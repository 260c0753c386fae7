#include "lexicon/tokenizer.h"

#include "absl/strings/match.h"
#include "absl/strings/str_replace.h"
#include "lexicon/lexicon.h"

namespace lexicon {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool IsSplitPunct(char c) {
  return c == ',' || c == '.' || c == '!' || c == '?' || c == ';' || c == ':';
}
bool IsDroppedPunct(char c) {
  return c == '"' || c == '(' || c == ')' || c == '[' || c == ']' || c == '{' || c == '}' ||
         c == '`' || c == '*';
}
bool IsDigit(char c) { return c >= '0' && c <= '9'; }

// Splits PTB contractions off `word` and appends the pieces.
void AppendWord(std::string word, std::vector<std::string>* out) {
  // Strip quotes left at the edges ('cup' -> cup) but keep 's style suffixes.
  while (!word.empty() && word.front() == '\'') word.erase(0, 1);
  while (!word.empty() && word.back() == '\'' && !absl::EndsWith(word, "s'")) word.pop_back();
  if (word.empty()) return;
  if (const std::vector<std::string>* bare = Lexicon::Get().BareContraction(word)) {
    out->insert(out->end(), bare->begin(), bare->end());
    return;
  }
  if (absl::EndsWith(word, "n't") && word.size() > 3) {
    out->push_back(word.substr(0, word.size() - 3));
    out->push_back("n't");
    return;
  }
  static const char* const kSuffixes[] = {"'s", "'m", "'re", "'ve", "'ll", "'d"};
  for (const char* suffix : kSuffixes) {
    const size_t n = std::char_traits<char>::length(suffix);
    if (word.size() > n && absl::EndsWith(word, suffix)) {
      out->push_back(word.substr(0, word.size() - n));
      out->push_back(suffix);
      return;
    }
  }
  out->push_back(std::move(word));
}

}  // namespace

std::vector<std::string> Tokenize(absl::string_view input) {
  // Typographic apostrophes and quotes become ASCII.
  std::string text = absl::StrReplaceAll(
      input, {{"\xE2\x80\x99", "'"}, {"\xE2\x80\x98", "'"}, {"\xE2\x80\x9C", "\""},
              {"\xE2\x80\x9D", "\""}});
  for (char& c : text) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  std::vector<std::string> tokens;
  std::string word;
  auto flush = [&] {
    if (!word.empty()) AppendWord(std::move(word), &tokens);
    word.clear();
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (IsSpace(c) || IsDroppedPunct(c)) {
      flush();
    } else if (IsSplitPunct(c)) {
      // Keep "3.5" and "1,000" together; otherwise the mark is its own token.
      const bool numeric = (c == '.' || c == ',') && i > 0 && i + 1 < text.size() &&
                           IsDigit(text[i - 1]) && IsDigit(text[i + 1]);
      if (numeric) {
        word.push_back(c);
      } else {
        flush();
        tokens.emplace_back(1, c);
      }
    } else {
      word.push_back(c);
    }
  }
  flush();
  return tokens;
}

std::string JoinTokens(const std::vector<std::string>& tokens) {
  std::string out;
  for (const std::string& t : tokens) {
    const bool attaches = t == "n't" || (!t.empty() && t[0] == '\'') ||
                          (t.size() == 1 && absl::string_view(",.!?;:").find(t[0]) !=
                                                absl::string_view::npos);
    if (!out.empty() && !attaches) out += ' ';
    out += t;
  }
  return out;
}

}  // namespace lexicon
