#include "lexicon/lexicon.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"

namespace lexicon {
namespace {

using common::AttributeKind;


absl::Status LineError(absl::string_view list, int line, absl::string_view why) {
  return absl::InvalidArgumentError(absl::StrCat("lexicon ", list, ":", line, ": ", why));
}

bool ParseKind(absl::string_view name, AttributeKind* kind) {
  static const std::pair<const char*, AttributeKind> kKinds[] = {
      {"colour", AttributeKind::kColour},   {"material", AttributeKind::kMaterial},
      {"size", AttributeKind::kSize},       {"pattern", AttributeKind::kPattern},
      {"shape", AttributeKind::kShape},     {"state", AttributeKind::kState},
      {"type", AttributeKind::kType}};
  for (const auto& [n, k] : kKinds) {
    if (name == n) {
      *kind = k;
      return true;
    }
  }
  return false;
}

bool IsVowel(char c) { return c == 'a' || c == 'e' || c == 'i' || c == 'o' || c == 'u'; }

// Splits "coffee cups" into ("coffee ", "cups"): everything up to and including
// the last separator, and the last word.
std::pair<std::string, std::string> SplitLastWord(absl::string_view noun) {
  const size_t p = noun.find_last_of(" _-");
  if (p == absl::string_view::npos) return {"", std::string(noun)};
  return {std::string(noun.substr(0, p + 1)), std::string(noun.substr(p + 1))};
}

}  // namespace

std::vector<std::pair<int, std::string>> ListLines(absl::string_view text) {
  std::vector<std::pair<int, std::string>> out;
  int n = 0;
  for (absl::string_view line : absl::StrSplit(text, '\n')) {
    ++n;
    const size_t hash = line.find('#');
    if (hash != absl::string_view::npos) line = line.substr(0, hash);
    line = absl::StripAsciiWhitespace(line);
    if (!line.empty()) out.emplace_back(n, std::string(line));
  }
  return out;
}

std::string NormaliseCompound(absl::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    if (ch == ' ' || ch == '-' || ch == '_') {
      if (!out.empty() && out.back() != '_') out += '_';
    } else {
      out += absl::ascii_tolower(static_cast<unsigned char>(ch));
    }
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

const Lexicon& Lexicon::Get() {
  static const Lexicon* lexicon = [] {
    absl::StatusOr<std::unique_ptr<Lexicon>> parsed = Parse(BuiltinSources());
    if (!parsed.ok()) {
      std::fprintf(stderr, "built-in lexicon: %s\n", parsed.status().ToString().c_str());
      std::abort();
    }
    return parsed->release();
  }();
  return *lexicon;
}

absl::StatusOr<std::unique_ptr<Lexicon>> Lexicon::Parse(const LexiconSources& s) {
  std::unique_ptr<Lexicon> lex(new Lexicon());
  for (const auto& [n, line] : ListLines(s.attributes)) {
    std::vector<std::string> f = absl::StrSplit(line, '\t', absl::SkipWhitespace());
    if (f.size() < 2 || f.size() > 4) {
      return LineError("attributes.tsv", n, "want word<TAB>kind[<TAB>canonical[<TAB>broader]]");
    }
    AttributeEntry e;
    if (!ParseKind(f[1], &e.kind)) return LineError("attributes.tsv", n, "unknown kind " + f[1]);
    const std::string word = absl::AsciiStrToLower(f[0]);
    e.canonical = f.size() > 2 ? absl::AsciiStrToLower(f[2]) : word;
    if (f.size() > 3) e.broader = absl::AsciiStrToLower(f[3]);
    if (!lex->attributes_.emplace(word, std::move(e)).second) {
      return LineError("attributes.tsv", n, "duplicate word " + word);
    }
  }
  for (const auto& [n, line] : ListLines(s.colour_modifiers)) lex->colour_modifiers_.insert(line);
  for (const auto& [n, line] : ListLines(s.connectors)) lex->connectors_.insert(line);
  for (const auto& [n, line] : ListLines(s.function_words)) lex->function_words_.insert(line);
  for (const auto& [n, line] : ListLines(s.spatial_words)) lex->spatial_words_.insert(line);
  for (const auto& [n, line] : ListLines(s.position_words)) lex->position_words_.insert(line);
  for (const auto& [n, line] : ListLines(s.group_words)) lex->group_words_.insert(line);
  for (const auto& [n, line] : ListLines(s.determiners)) lex->determiners_.insert(line);
  for (const auto& [n, line] : ListLines(s.synonyms)) {
    std::vector<std::string> group;
    for (absl::string_view w : absl::StrSplit(line, ' ', absl::SkipWhitespace())) {
      std::string noun = NormaliseCompound(w);
      if (!lex->synonym_group_.emplace(noun, static_cast<int>(lex->groups_.size())).second) {
        return LineError("synonyms.txt", n, "word in two groups: " + noun);
      }
      group.push_back(std::move(noun));
    }
    lex->groups_.push_back(std::move(group));
  }
  for (const auto& [n, line] : ListLines(s.hypernyms)) {
    std::vector<std::string> f = absl::StrSplit(line, '\t', absl::SkipWhitespace());
    if (f.size() != 2) return LineError("hypernyms.tsv", n, "want word<TAB>hypernym");
    lex->hypernyms_[NormaliseCompound(f[0])].push_back(NormaliseCompound(f[1]));
  }
  for (const auto& [n, line] : ListLines(s.plurals)) {
    std::vector<std::string> f = absl::StrSplit(line, '\t', absl::SkipWhitespace());
    if (f.size() != 2 && f.size() != 3) {
      return LineError("plurals.tsv", n, "want singular<TAB>plural[<TAB>count word]");
    }
    if (f.size() == 3) lex->count_word_.emplace(f[1], f[2]);
    lex->plural_of_.emplace(f[0], f[1]);
    lex->singular_of_.emplace(f[1], f[0]);
  }
  for (const auto& [n, line] : ListLines(s.close_colours)) {
    std::vector<std::string> f = absl::StrSplit(line, '\t', absl::SkipWhitespace());
    if (f.size() != 2) return LineError("close_colours.tsv", n, "want colour<TAB>colour");
    for (const std::string& w : f) {
      if (w != "*" && lex->KindOf(w) != AttributeKind::kColour) {
        return LineError("close_colours.tsv", n, "not a colour: " + w);
      }
    }
    lex->close_colours_.insert(absl::StrCat(f[0], "\x1f", f[1]));
    lex->close_colours_.insert(absl::StrCat(f[1], "\x1f", f[0]));
  }
  for (const auto& [n, line] : ListLines(s.contractions)) {
    std::vector<std::string> f = absl::StrSplit(line, '\t', absl::SkipWhitespace());
    if (f.size() != 2) return LineError("contractions.tsv", n, "want word<TAB>tokens");
    lex->contractions_[f[0]] = absl::StrSplit(f[1], ' ', absl::SkipWhitespace());
  }
  return lex;
}

// --- Attributes ---------------------------------------------------------------

const AttributeEntry* Lexicon::Find(absl::string_view word) const {
  auto it = attributes_.find(absl::AsciiStrToLower(word));
  return it == attributes_.end() ? nullptr : &it->second;
}

std::vector<std::string> Lexicon::SplitAttribute(absl::string_view attribute) const {
  std::vector<std::string> out;
  for (absl::string_view piece : absl::StrSplit(attribute, absl::ByAnyChar(" /,\t"),
                                                absl::SkipEmpty())) {
    std::string p = absl::AsciiStrToLower(piece);
    if (IsConnector(p)) continue;
    if (attributes_.contains(p) || p.find('-') == std::string::npos) {
      out.push_back(std::move(p));
      continue;
    }
    for (absl::string_view part : absl::StrSplit(p, '-', absl::SkipEmpty())) {
      if (!IsConnector(part)) out.emplace_back(part);
    }
  }
  return out;
}

AttributeKind Lexicon::KindOf(absl::string_view attribute) const {
  if (const AttributeEntry* e = Find(attribute)) return e->kind;
  AttributeKind kind = AttributeKind::kUnspecified;
  for (const std::string& w : SplitAttribute(attribute)) {
    auto it = attributes_.find(w);
    if (it == attributes_.end()) continue;  // Unknown words do not veto the known ones.
    if (it->second.kind == AttributeKind::kColour && !IsColourModifier(w)) {
      return AttributeKind::kColour;  // A hue makes it a colour ("dark wooden"? no: "dark blue").
    }
    if (kind == AttributeKind::kUnspecified) kind = it->second.kind;
  }
  return kind;
}

std::string Lexicon::Canonical(absl::string_view word) const {
  std::string w = absl::AsciiStrToLower(word);
  auto it = attributes_.find(w);
  return it == attributes_.end() ? w : it->second.canonical;
}

bool Lexicon::IsColourModifier(absl::string_view word) const {
  return colour_modifiers_.contains(word);
}

bool Lexicon::IsConnector(absl::string_view word) const { return connectors_.contains(word); }

std::vector<std::string> Lexicon::AttributeWords(absl::string_view attribute) const {
  std::vector<std::string> out;
  for (const std::string& w : SplitAttribute(attribute)) {
    std::string c = Canonical(w);
    if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(std::move(c));
  }
  return out;
}

std::string Lexicon::CanonicalAttribute(absl::string_view attribute) const {
  std::string out;
  bool previous_hue = false;
  for (const std::string& w : AttributeWords(attribute)) {
    const AttributeEntry* e = Find(w);
    const bool hue = e != nullptr && e->kind == AttributeKind::kColour && !IsColourModifier(w);
    if (!out.empty()) out += previous_hue && hue ? " and " : " ";
    out += w;
    previous_hue = hue;
  }
  return out;
}

std::vector<std::string> Lexicon::ColoursOf(absl::string_view attribute) const {
  std::vector<std::string> out;
  for (const std::string& w : SplitAttribute(attribute)) {
    auto it = attributes_.find(w);
    if (it == attributes_.end() || it->second.kind != AttributeKind::kColour) continue;
    if (IsColourModifier(w)) continue;
    if (std::find(out.begin(), out.end(), it->second.canonical) == out.end()) {
      out.push_back(it->second.canonical);
    }
  }
  return out;
}

namespace {

// Two canonical words agree: equal, or one is the other's broader word.
bool WordsAgree(const Lexicon& lex, const std::string& a, const std::string& b) {
  if (a == b) return true;
  const AttributeEntry* ea = lex.Find(a);
  const AttributeEntry* eb = lex.Find(b);
  return (ea != nullptr && ea->broader == b) || (eb != nullptr && eb->broader == a);
}

bool AnyAgree(const Lexicon& lex, const std::vector<std::string>& a,
              const std::vector<std::string>& b) {
  for (const std::string& x : a) {
    for (const std::string& y : b) {
      if (WordsAgree(lex, x, y)) return true;
    }
  }
  return false;
}

// Every word of `a` agrees with some word of `b`.
bool AllAgree(const Lexicon& lex, const std::vector<std::string>& a,
              const std::vector<std::string>& b) {
  for (const std::string& x : a) {
    bool found = false;
    for (const std::string& y : b) found = found || WordsAgree(lex, x, y);
    if (!found) return false;
  }
  return true;
}

}  // namespace

bool Lexicon::AttributeMatches(absl::string_view wanted, absl::string_view seen) const {
  const std::vector<std::string> w = AttributeWords(wanted);
  const std::vector<std::string> s = AttributeWords(seen);
  if (w.empty() || s.empty()) return false;
  if (KindOf(wanted) == AttributeKind::kColour && KindOf(seen) == AttributeKind::kColour) {
    std::vector<std::string> hw, hs, mw, ms;
    for (const std::string& x : w) (IsColourModifier(x) ? mw : hw).push_back(x);
    for (const std::string& x : s) (IsColourModifier(x) ? ms : hs).push_back(x);
    // Shades conflict when both name one and they differ ("dark" vs "light").
    const bool shades_conflict = !mw.empty() && !ms.empty() && !AnyAgree(*this, mw, ms);
    if (shades_conflict || hs.empty() != hw.empty()) return false;
    // A bare shade ("the dark one") needs the same shade on the other side.
    if (hw.empty()) return AnyAgree(*this, mw, ms);
    return AllAgree(*this, hw, hs);
  }
  return AllAgree(*this, w, s);
}

bool Lexicon::ColoursClose(absl::string_view a, absl::string_view b) const {
  if (KindOf(a) != AttributeKind::kColour || KindOf(b) != AttributeKind::kColour) return false;
  auto bases = [&](absl::string_view text) {
    std::vector<std::string> out;
    for (std::string& w : AttributeWords(text)) {
      if (!IsColourModifier(w)) out.push_back(std::move(w));
    }
    return out;
  };
  const std::vector<std::string> x = bases(a), y = bases(b);
  if (x.empty() || y.empty()) return false;
  auto close = [&](const std::string& p, const std::string& q) {
    return WordsAgree(*this, p, q) || WordsAgree(*this, q, p) ||
           close_colours_.contains(absl::StrCat(p, "\x1f", q)) ||
           close_colours_.contains(absl::StrCat(p, "\x1f*")) ||
           close_colours_.contains(absl::StrCat(q, "\x1f*"));
  };
  auto covered = [&](const std::vector<std::string>& from, const std::vector<std::string>& to) {
    for (const std::string& p : from) {
      bool found = false;
      for (const std::string& q : to) found = found || close(p, q);
      if (!found) return false;
    }
    return true;
  };
  return covered(x, y) || covered(y, x);
}

std::string Lexicon::AttributeSetKey(absl::Span<const common::Attribute> attributes) const {
  std::vector<std::string> words;
  for (const common::Attribute& a : attributes) {
    for (std::string& w : AttributeWords(a.text)) words.push_back(std::move(w));
  }
  std::sort(words.begin(), words.end());
  words.erase(std::unique(words.begin(), words.end()), words.end());
  return absl::StrJoin(words, ",");
}

std::vector<std::string> Lexicon::AttributeWordList() const {
  std::vector<std::string> out;
  out.reserve(attributes_.size());
  for (const auto& [w, e] : attributes_) out.push_back(w);
  std::sort(out.begin(), out.end());
  return out;
}

// --- Nouns --------------------------------------------------------------------

std::string Lexicon::Singular(absl::string_view noun) const {
  // Not a structured binding: C++17 lambdas cannot capture those (clang rejects it).
  const std::pair<std::string, std::string> split = SplitLastWord(absl::AsciiStrToLower(noun));
  const std::string& prefix = split.first;
  const std::string& w = split.second;
  auto single = [&](std::string s) { return prefix + s; };
  if (auto it = singular_of_.find(w); it != singular_of_.end()) return single(it->second);
  if (w.size() <= 3 || plural_of_.contains(w) || synonym_group_.contains(w) ||
      attributes_.contains(w) || w.back() != 's') {
    return single(w);
  }
  auto ends = [&](absl::string_view suffix) { return absl::EndsWith(w, suffix); };
  if (ends("ss") || ends("us") || ends("is")) return single(w);
  if (ends("ies") && w.size() > 4) return single(w.substr(0, w.size() - 3) + "y");
  if (ends("sses") || ends("ches") || ends("shes") || ends("xes") || ends("zzes")) {
    return single(w.substr(0, w.size() - 2));
  }
  return single(w.substr(0, w.size() - 1));
}

std::string Lexicon::Plural(absl::string_view noun) const {
  const std::pair<std::string, std::string> split = SplitLastWord(absl::AsciiStrToLower(noun));
  const std::string& prefix = split.first;
  const std::string& w = split.second;
  if (w.empty()) return prefix;
  if (auto it = plural_of_.find(w); it != plural_of_.end()) return prefix + it->second;
  auto ends = [&](absl::string_view suffix) { return absl::EndsWith(w, suffix); };
  if (ends("s") || ends("x") || ends("z") || ends("ch") || ends("sh")) return prefix + w + "es";
  if (w.size() >= 2 && w.back() == 'y' && !IsVowel(w[w.size() - 2])) {
    return prefix + w.substr(0, w.size() - 1) + "ies";
  }
  return prefix + w + "s";
}

int Lexicon::GroupOfNormal(const std::string& noun) const {
  auto it = synonym_group_.find(noun);
  return it == synonym_group_.end() ? -1 : it->second;
}

int Lexicon::SynonymGroup(absl::string_view noun) const {
  const std::string n = NormaliseCompound(noun);
  if (int g = GroupOfNormal(n); g >= 0) return g;
  return GroupOfNormal(Singular(n));
}

bool Lexicon::IsHypernym(absl::string_view general, absl::string_view specific) const {
  const std::string g = Singular(NormaliseCompound(general));
  const std::string s = Singular(NormaliseCompound(specific));
  const int gg = GroupOfNormal(g);
  auto names_general = [&](const std::string& h) {
    return h == g || (gg >= 0 && GroupOfNormal(h) == gg);
  };
  // The hypernyms listed for `specific` or for any synonym of it.
  std::vector<const std::string*> forms = {&s};
  if (int sg = GroupOfNormal(s); sg >= 0) {
    for (const std::string& m : groups_[sg]) forms.push_back(&m);
  }
  for (const std::string* f : forms) {
    auto it = hypernyms_.find(*f);
    if (it == hypernyms_.end()) continue;
    for (const std::string& h : it->second) {
      if (names_general(h)) return true;
    }
  }
  return false;
}

bool Lexicon::SameObject(absl::string_view a, absl::string_view b) const {
  constexpr size_t kMaxSameObjectMemo = 100000;
  std::string key = absl::StrCat(a, "\x1f", b);
  {
    absl::MutexLock lock(&same_object_mu_);
    if (auto it = same_object_memo_.find(key); it != same_object_memo_.end()) return it->second;
  }
  const bool same = SameObjectUncached(a, b);
  absl::MutexLock lock(&same_object_mu_);
  if (same_object_memo_.size() >= kMaxSameObjectMemo) same_object_memo_.clear();
  same_object_memo_.emplace(std::move(key), same);
  return same;
}

bool Lexicon::SameObjectUncached(absl::string_view a, absl::string_view b) const {
  const std::string sa = Singular(NormaliseCompound(a));
  const std::string sb = Singular(NormaliseCompound(b));
  if (sa.empty() || sb.empty()) return false;
  if (sa == sb) return true;
  const int ga = GroupOfNormal(sa);
  if (ga >= 0 && ga == GroupOfNormal(sb)) return true;
  return IsHypernym(sa, sb) || IsHypernym(sb, sa);
}

bool Lexicon::KnowsCompound(absl::string_view compound) const {
  const std::string c = Singular(NormaliseCompound(compound));
  if (c.find('_') == std::string::npos) return false;
  if (GroupOfNormal(c) >= 0 || hypernyms_.contains(c)) return true;
  for (const auto& [specific, generals] : hypernyms_) {
    if (std::find(generals.begin(), generals.end(), c) != generals.end()) return true;
  }
  return false;
}

// --- Closed classes -----------------------------------------------------------

bool Lexicon::IsFunctionWord(absl::string_view word) const { return function_words_.contains(word); }

bool Lexicon::IsSpatialWord(absl::string_view word) const { return spatial_words_.contains(word); }
bool Lexicon::IsPositionWord(absl::string_view word) const { return position_words_.contains(word); }

bool Lexicon::IsDeterminer(absl::string_view word) const { return determiners_.contains(word); }

std::string Lexicon::CountWordOf(absl::string_view noun) const {
  std::string w = SplitLastWord(absl::AsciiStrToLower(noun)).second;
  auto it = count_word_.find(w);
  if (it == count_word_.end()) it = count_word_.find(Plural(w));  // A lemma: "pant".
  return it == count_word_.end() ? "" : it->second;
}

std::string Lexicon::OneThingForm(absl::string_view lemma) const {
  const std::pair<std::string, std::string> split = SplitLastWord(absl::AsciiStrToLower(lemma));
  if (count_word_.contains(split.second)) return split.first + split.second;
  const std::string plural = Plural(split.second);
  return count_word_.contains(plural) ? split.first + plural : std::string(lemma);
}

bool Lexicon::IsGroupWord(absl::string_view word) const {
  if (group_words_.contains(word)) return true;
  if (word.empty() || word.size() > 6) return false;
  int n = 0;
  for (char c : word) {
    if (c < '0' || c > '9') return false;
    n = n * 10 + (c - '0');
  }
  return n >= 2;
}

const std::vector<std::string>* Lexicon::BareContraction(absl::string_view word) const {
  auto it = contractions_.find(word);
  return it == contractions_.end() ? nullptr : &it->second;
}

}  // namespace lexicon
