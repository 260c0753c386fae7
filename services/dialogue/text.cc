#include "services/dialogue/text.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <mutex>
#include <set>

#include "absl/strings/str_join.h"
#include "common/lru_cache.h"
#include "absl/strings/str_split.h"
#include "lexicon/lexicon.h"
#include "lexicon/tokenizer.h"
#include "lexicon/wordnet.h"

namespace dialogue {
namespace {

const lexicon::Lexicon& Words() { return lexicon::Lexicon::Get(); }

using common::AttributeKind;

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(),
                                                suffix) == 0;
}

bool IsVowel(char c) { return c == 'a' || c == 'e' || c == 'i' || c == 'o' || c == 'u'; }

int KindRank(AttributeKind k) {
  switch (k) {
    case AttributeKind::kSize: return 0;
    case AttributeKind::kState: return 1;
    case AttributeKind::kShape: return 2;
    case AttributeKind::kType: return 6;
    case AttributeKind::kColour: return 3;
    case AttributeKind::kPattern: return 4;
    case AttributeKind::kMaterial: return 5;
    case AttributeKind::kUnspecified: return 6;
  }
  return 6;
}

}  // namespace

namespace {
const lexicon::WordNet* OpenWordNet() {
  static const lexicon::WordNet* wn = [] {
    auto opened = lexicon::WordNet::Open();
    return opened.ok() ? opened->release() : nullptr;
  }();
  return wn;
}
}  // namespace

int WordNetPosMask(const std::string& word) {
  const lexicon::WordNet* wn = OpenWordNet();
  return wn == nullptr || word.empty() ? 0 : wn->PosMask(word);
}

int WordNetSenseCount(const std::string& word) {
  const lexicon::WordNet* wn = OpenWordNet();
  if (wn == nullptr || word.empty()) return 0;
  int n = 0;
  for (char pos : {'n', 'v', 'a', 'r'}) {
    const std::string lemma = wn->Lemma(word, pos);
    if (!lemma.empty()) n += wn->SenseCount(lemma, pos);
  }
  return n;
}

bool WordNetFirstSenseIsThing(const std::string& word) {
  const lexicon::WordNet* wn = OpenWordNet();
  if (wn == nullptr || word.empty()) return false;
  std::string lemma = wn->Lemma(word, 'n');
  if (lemma.empty()) return false;
  static const std::set<std::string>* physical = new std::set<std::string>{
      "noun.artifact", "noun.food", "noun.plant", "noun.object", "noun.substance", "noun.animal"};
  return physical->count(wn->LexFile(lemma, 'n')) > 0;
}

bool WordNetFirstSenseIsAbstract(const std::string& word) {
  const lexicon::WordNet* wn = OpenWordNet();
  if (wn == nullptr || word.empty()) return false;
  const std::string lemma = wn->Lemma(word, 'n');
  if (lemma.empty()) return false;
  static const std::set<std::string>* abstract = new std::set<std::string>{
      "noun.time",    "noun.quantity", "noun.act",   "noun.event",   "noun.phenomenon",
      "noun.process", "noun.state",    "noun.feeling", "noun.cognition"};
  return abstract->count(wn->LexFile(lemma, 'n')) > 0;
}

Nameable WordNetNameable(const std::string& word) {
  const lexicon::WordNet* wn = OpenWordNet();
  if (wn == nullptr || word.empty() || !std::isalpha(static_cast<unsigned char>(word[0]))) {
    return Nameable::kUnknown;
  }
  static std::mutex* mu = new std::mutex();
  static auto* memo = new std::map<std::string, Nameable>();
  {
    std::lock_guard<std::mutex> lock(*mu);
    auto it = memo->find(word);
    if (it != memo->end()) return it->second;
  }
  const Nameable found = [&] {
  const int mask = wn->PosMask(word);
  if (mask == 0) return Nameable::kUnknown;
  if ((mask & lexicon::kWnNoun) == 0) return Nameable::kNoThing;
  std::string lemma = wn->Lemma(word, 'n');
  if (lemma.empty()) lemma = word;
  for (const std::string& h : wn->Hypernyms(lemma, 'n', 24)) {
    if (h == "physical entity") return Nameable::kThing;
  }
  return Nameable::kNoThing;
  }();
  std::lock_guard<std::mutex> lock(*mu);
  if (memo->size() < 100000) (*memo)[word] = found;
  return found;
}

std::vector<std::string> Tokenize(absl::string_view text) { return lexicon::Tokenize(text); }

std::string Plural(const std::string& noun) { return Words().Plural(noun); }

std::string Singular(const std::string& word) { return Words().Singular(word); }

std::string CountWordOf(const std::string& noun) { return Words().CountWordOf(noun); }

std::string IndefiniteArticle(const std::string& phrase) {
  if (phrase.empty()) return "a";
  std::string w = phrase.substr(0, phrase.find(' '));
  static const char* kVowelSoundConsonant[] = {"hour", "honest", "honour", "honor", "heir"};
  for (const char* p : kVowelSoundConsonant) {
    if (w.rfind(p, 0) == 0) return "an";
  }
  static const char* kConsonantSoundVowel[] = {"uni", "use", "usu", "uten", "eu", "one",
                                               "once", "ewe", "ur"};
  for (const char* p : kConsonantSoundVowel) {
    if (w.rfind(p, 0) == 0) return "a";
  }
  if (std::isdigit(static_cast<unsigned char>(w[0]))) return w[0] == '8' ? "an" : "a";
  return IsVowel(w[0]) ? "an" : "a";
}

std::string NormalizeColour(absl::string_view word) { return Words().Canonical(word); }

common::AttributeKind AttributeKindOf(absl::string_view attribute) {
  return Words().KindOf(attribute);
}

std::vector<std::string> AttributeWords(absl::string_view attribute) {
  return Words().AttributeWords(attribute);
}

bool AttributeMatches(absl::string_view wanted, absl::string_view seen) {
  return Words().AttributeMatches(wanted, seen);
}

bool SameObject(const std::string& a, const std::string& b) {
  if (a.empty() || b.empty()) return false;
  if (Words().SameObject(a, b)) return true;
  // A compound head matches its last word ("coffee mug" ~ "mug").
  auto last = [](const std::string& s) {
    size_t p = s.find_last_of(" _");
    return p == std::string::npos ? s : s.substr(p + 1);
  };
  return Words().SameObject(last(a), last(b));
}

int EditDistance(absl::string_view a, absl::string_view b) {
  // Three rolling rows (the transposition looks two rows back), no allocation
  // for words up to 63 letters.
  const size_t n = a.size(), m = b.size();
  constexpr size_t kMax = 64;
  int stack_rows[3][kMax];
  std::vector<int> heap;
  int* rows[3];
  if (m + 1 <= kMax) {
    for (int r = 0; r < 3; ++r) rows[r] = stack_rows[r];
  } else {
    heap.resize(3 * (m + 1));
    for (int r = 0; r < 3; ++r) rows[r] = heap.data() + r * (m + 1);
  }
  // Row i lives in rows[i % 3].
  for (size_t j = 0; j <= m; ++j) rows[0][j] = static_cast<int>(j);
  for (size_t i = 1; i <= n; ++i) {
    int* cur = rows[i % 3];
    const int* prev = rows[(i + 2) % 3];
    const int* prev2 = rows[(i + 1) % 3];
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= m; ++j) {
      int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        cur[j] = std::min(cur[j], prev2[j - 2] + 1);
      }
    }
  }
  return rows[n % 3][m];
}

int AllowedEdits(size_t length) {
  if (length < 4) return 0;
  if (length < 8) return 1;
  return 2;
}

bool IsFunctionWord(const std::string& word) { return Words().IsFunctionWord(word); }

bool IsSpatialPreposition(const std::string& word) { return Words().IsSpatialWord(word); }

Description ReadDescription(absl::string_view text) {
  Description d;
  d.tokens = Tokenize(text);
  size_t prep = d.tokens.size();
  for (size_t i = 1; i < d.tokens.size(); ++i) {
    const std::string& t = d.tokens[i];
    // "on", "in", "next to", "in front of" ... after the head; "left"/"right" only
    // in "to the left of" (so "the left one" keeps its head).
    if (t == "left" || t == "right") continue;
    if (IsSpatialPreposition(t) && t != "off") {
      // A state word right after a noun ("the lamp on") is not a preposition at the end.
      if ((t == "on" || t == "off") && i + 1 == d.tokens.size()) continue;
      prep = i;
      break;
    }
  }
  std::vector<std::string> colours;
  for (size_t i = 0; i < prep; ++i) {
    const std::string& t = d.tokens[i];
    AttributeKind kind = AttributeKindOf(t);
    if (kind != AttributeKind::kUnspecified && (t != "on" && t != "off" && t != "light")) {
      // "red and white": join colours linked by "and".
      if (kind == AttributeKind::kColour && !d.attributes.empty() && i >= 2 &&
          d.tokens[i - 1] == "and" && d.attributes.back().kind == AttributeKind::kColour) {
        d.attributes.back().text += " and " + NormalizeColour(t);
      } else if (kind == AttributeKind::kColour && !d.attributes.empty() && i >= 1 &&
                 (d.tokens[i - 1] == "dark" || d.tokens[i - 1] == "bright" ||
                  d.tokens[i - 1] == "pale" || d.tokens[i - 1] == "light")) {
        d.attributes.back().text += " " + NormalizeColour(t);
      } else {
        d.attributes.push_back({NormalizeColour(t), kind});
      }
      continue;
    }
    if (t == "light" && i + 1 < prep && AttributeKindOf(d.tokens[i + 1]) == AttributeKind::kColour) {
      d.attributes.push_back({"light", AttributeKind::kColour});
      continue;
    }
    if (IsFunctionWord(t) || t == "and" || t == "left" || t == "right") continue;
    if (std::isdigit(static_cast<unsigned char>(t[0]))) continue;
    d.object_head = Singular(t);
  }
  // "a glass", "some paper": a material word with no noun after it is the head.
  if (d.object_head.empty() && !d.attributes.empty() &&
      d.attributes.back().kind == AttributeKind::kMaterial &&
      d.attributes.back().text.find(' ') == std::string::npos) {
    d.object_head = d.attributes.back().text;
    d.attributes.pop_back();
  }
  for (size_t i = prep + 1; i < d.tokens.size(); ++i) {
    const std::string& t = d.tokens[i];
    if (IsFunctionWord(t) || IsSpatialPreposition(t) || t == "to" ||
        AttributeKindOf(t) != AttributeKind::kUnspecified) {
      continue;
    }
    d.landmark = Singular(t);
  }
  return d;
}

std::shared_ptr<const CaptionReading> ReadCaption(absl::string_view caption) {
  static auto* memo = new common::LruCache<std::shared_ptr<const CaptionReading>>(20000);
  if (std::optional<std::shared_ptr<const CaptionReading>> hit = memo->Get(caption)) {
    return *std::move(hit);
  }
  auto reading = std::make_shared<CaptionReading>();
  reading->description = ReadDescription(caption);
  reading->singular_tokens.reserve(reading->description.tokens.size());
  for (const std::string& t : reading->description.tokens) {
    reading->singular_tokens.push_back(Singular(t));
  }
  memo->Put(caption, reading);
  return reading;
}

std::string JoinAttributes(const std::vector<common::Attribute>& attributes) {
  std::vector<common::Attribute> sorted = attributes;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const common::Attribute& a, const common::Attribute& b) {
                     return KindRank(a.kind) < KindRank(b.kind);
                   });
  std::vector<std::string> parts;
  for (size_t i = 0; i < sorted.size(); ++i) {
    const common::Attribute& a = sorted[i];
    // Two single-word colours in a row read as "red and white".
    if (!parts.empty() && a.kind == common::AttributeKind::kColour &&
        sorted[i - 1].kind == common::AttributeKind::kColour &&
        a.text.find(' ') == std::string::npos &&
        parts.back().find(" and ") == std::string::npos) {
      parts.back() += " and " + a.text;
      continue;
    }
    if (std::find(parts.begin(), parts.end(), a.text) != parts.end()) continue;
    parts.push_back(a.text);
  }
  return absl::StrJoin(parts, " ");
}

}  // namespace dialogue
