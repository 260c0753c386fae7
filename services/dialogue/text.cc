#include "services/dialogue/text.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"

namespace dialogue {
namespace {

using common::AttributeKind;

const std::map<std::string, AttributeKind>& AttributeTable() {
  static const auto* table = [] {
    auto* t = new std::map<std::string, AttributeKind>();
    for (const char* w :
         {"red", "blue", "green", "yellow", "orange", "purple", "pink", "brown", "black",
          "white", "gray", "grey", "silver", "gold", "golden", "beige", "violet", "navy",
          "maroon", "turquoise", "cyan", "magenta", "teal", "cream", "tan", "olive",
          "lime", "crimson", "ivory", "khaki", "lavender", "colorful", "colourful",
          "transparent", "clear", "dark", "light", "bright", "pale", "greyish", "grayish",
          "reddish", "bluish", "greenish", "yellowish"}) {
      (*t)[w] = AttributeKind::kColour;
    }
    for (const char* w :
         {"plastic", "metal", "metallic", "wooden", "wood", "glass", "ceramic", "paper",
          "cardboard", "leather", "steel", "stainless", "aluminum", "aluminium", "cotton",
          "wool", "woolen", "rubber", "porcelain", "stone", "marble", "fabric", "silk",
          "iron", "copper", "brass", "concrete", "velvet", "denim", "wicker", "bamboo",
          "styrofoam", "foam", "clay", "tin"}) {
      (*t)[w] = AttributeKind::kMaterial;
    }
    for (const char* w :
         {"big", "small", "large", "little", "tiny", "huge", "tall", "short", "long",
          "wide", "narrow", "thin", "thick", "giant", "mini", "medium", "bigger", "smaller",
          "larger", "biggest", "smallest", "largest", "taller", "shorter", "tallest",
          "shortest"}) {
      (*t)[w] = AttributeKind::kSize;
    }
    for (const char* w : {"striped", "stripy", "checkered", "checked", "plaid", "dotted",
                          "spotted", "floral", "patterned", "plain", "printed", "polka"}) {
      (*t)[w] = AttributeKind::kPattern;
    }
    for (const char* w : {"round", "square", "rectangular", "circular", "oval", "flat",
                          "triangular", "cylindrical", "curved", "pointed"}) {
      (*t)[w] = AttributeKind::kShape;
    }
    for (const char* w : {"open", "closed", "empty", "full", "broken", "dirty", "clean",
                          "folded", "wet", "dry", "new", "old", "used", "filled", "half",
                          "lit", "unlit", "off", "on"}) {
      (*t)[w] = AttributeKind::kState;
    }
    return t;
  }();
  return *table;
}

const std::vector<std::set<std::string>>& SynonymGroups() {
  static const auto* groups = new std::vector<std::set<std::string>>{
      {"cup", "mug"},
      {"sofa", "couch", "settee"},
      {"tv", "television"},
      {"bin", "trashcan", "wastebasket", "dustbin"},
      {"phone", "cellphone", "smartphone", "mobile"},
      {"laptop", "notebook", "computer"},
      {"bottle", "flask"},
      {"glass", "tumbler"},
      {"container", "box", "tub"},
      {"fridge", "refrigerator"},
      {"bag", "backpack", "rucksack"},
      {"jumper", "sweater", "pullover"},
      {"cap", "hat"},
      {"pillow", "cushion"},
      {"lamp", "light"},
      {"remote", "controller"},
      {"plate", "dish"},
      {"shirt", "t-shirt", "tshirt"},
  };
  return *groups;
}

const std::map<std::string, std::string>& IrregularPlurals() {
  static const auto* m = new std::map<std::string, std::string>{
      {"person", "people"}, {"man", "men"},     {"woman", "women"}, {"child", "children"},
      {"mouse", "mice"},    {"foot", "feet"},   {"tooth", "teeth"}, {"knife", "knives"},
      {"leaf", "leaves"},   {"shelf", "shelves"}, {"loaf", "loaves"}, {"wife", "wives"},
      {"half", "halves"},   {"sheep", "sheep"}, {"fish", "fish"},   {"scissors", "scissors"},
      {"glasses", "glasses"}, {"jeans", "jeans"}, {"pants", "pants"}, {"shorts", "shorts"},
      {"series", "series"}, {"species", "species"}, {"cactus", "cacti"}, {"photo", "photos"},
      {"piano", "pianos"},  {"radio", "radios"}, {"video", "videos"}, {"tomato", "tomatoes"},
      {"potato", "potatoes"}, {"mango", "mangoes"},
  };
  return *m;
}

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
    case AttributeKind::kColour: return 3;
    case AttributeKind::kPattern: return 4;
    case AttributeKind::kMaterial: return 5;
    case AttributeKind::kUnspecified: return 6;
  }
  return 6;
}

}  // namespace

std::vector<std::string> Tokenize(absl::string_view text) {
  std::vector<std::string> out;
  std::string word;
  auto flush = [&] {
    if (word.empty()) return;
    // Apostrophe contractions.
    static const char* kSuffixes[] = {"n't", "'s", "'m", "'re", "'ve", "'ll", "'d"};
    for (const char* suffix : kSuffixes) {
      std::string s(suffix);
      if (word.size() > s.size() && EndsWith(word, s)) {
        std::string stem = word.substr(0, word.size() - s.size());
        if (s == "n't" && stem == "ca") stem = "ca";
        out.push_back(stem);
        out.push_back(s);
        word.clear();
        return;
      }
    }
    // Contractions typed without the apostrophe.
    static const std::map<std::string, std::vector<std::string>>* kBare =
        new std::map<std::string, std::vector<std::string>>{
            {"dont", {"do", "n't"}},     {"doesnt", {"does", "n't"}},
            {"didnt", {"did", "n't"}},   {"cant", {"ca", "n't"}},
            {"wont", {"wo", "n't"}},     {"isnt", {"is", "n't"}},
            {"wasnt", {"was", "n't"}},   {"arent", {"are", "n't"}},
            {"thats", {"that", "'s"}},   {"im", {"i", "'m"}},
            {"ive", {"i", "'ve"}},       {"youre", {"you", "'re"}},
            {"shouldnt", {"should", "n't"}}, {"couldnt", {"could", "n't"}},
            {"whats", {"what", "'s"}},   {"wouldnt", {"would", "n't"}},
        };
    auto it = kBare->find(word);
    if (it != kBare->end()) {
      out.insert(out.end(), it->second.begin(), it->second.end());
    } else if (word.find_first_not_of("'-") != std::string::npos) {
      // Strip quote-like apostrophes at the edges ('cup').
      size_t b = word.find_first_not_of('\'');
      size_t e = word.find_last_not_of('\'');
      out.push_back(word.substr(b, e - b + 1));
    }
    word.clear();
  };
  for (size_t i = 0; i < text.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x80) {
      // Typographic apostrophe U+2019 (E2 80 99) counts as '.
      if (c == 0xE2 && i + 2 < text.size() && static_cast<unsigned char>(text[i + 1]) == 0x80 &&
          static_cast<unsigned char>(text[i + 2]) == 0x99) {
        word += '\'';
        i += 2;
      } else {
        word += static_cast<char>(c);
      }
    } else if (std::isalnum(c) || c == '-' || c == '\'') {
      word += static_cast<char>(std::tolower(c));
    } else if (c == ',' || c == '.' || c == '!' || c == '?' || c == ';' || c == ':') {
      // A decimal point inside a number stays in the token.
      if (c == '.' && !word.empty() && std::isdigit(static_cast<unsigned char>(word.back())) &&
          i + 1 < text.size() && std::isdigit(static_cast<unsigned char>(text[i + 1]))) {
        word += '.';
        continue;
      }
      flush();
      out.push_back(std::string(1, static_cast<char>(c)));
    } else {
      flush();
    }
  }
  flush();
  return out;
}

std::string Plural(const std::string& noun) {
  if (noun.empty()) return noun;
  size_t space = noun.rfind(' ');
  if (space != std::string::npos) {
    return noun.substr(0, space + 1) + Plural(noun.substr(space + 1));
  }
  auto it = IrregularPlurals().find(noun);
  if (it != IrregularPlurals().end()) return it->second;
  if (EndsWith(noun, "s") || EndsWith(noun, "x") || EndsWith(noun, "z") ||
      EndsWith(noun, "ch") || EndsWith(noun, "sh")) {
    return noun + "es";
  }
  if (noun.size() >= 2 && noun.back() == 'y' && !IsVowel(noun[noun.size() - 2])) {
    return noun.substr(0, noun.size() - 1) + "ies";
  }
  return noun + "s";
}

std::string Singular(const std::string& word) {
  for (const auto& [singular, plural] : IrregularPlurals()) {
    if (plural == word) return singular;
  }
  if (word.size() <= 3 || word.back() != 's' || EndsWith(word, "ss") || EndsWith(word, "us") ||
      EndsWith(word, "is")) {
    return word;
  }
  if (EndsWith(word, "ies")) return word.substr(0, word.size() - 3) + "y";
  if (EndsWith(word, "sses") || EndsWith(word, "xes") || EndsWith(word, "zes") ||
      EndsWith(word, "ches") || EndsWith(word, "shes")) {
    return word.substr(0, word.size() - 2);
  }
  return word.substr(0, word.size() - 1);
}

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

std::string NormalizeColour(absl::string_view word) {
  static const auto* m = new std::map<std::string, std::string>{
      {"grey", "gray"},     {"greyish", "gray"}, {"grayish", "gray"}, {"golden", "gold"},
      {"colourful", "colorful"}, {"reddish", "red"}, {"bluish", "blue"}, {"greenish", "green"},
      {"yellowish", "yellow"}, {"metallic", "metal"}, {"wood", "wooden"},
      {"aluminium", "aluminum"}, {"woolen", "wool"}, {"stripy", "striped"},
      {"checked", "checkered"}, {"circular", "round"}};
  auto it = m->find(std::string(word));
  return it == m->end() ? std::string(word) : it->second;
}

common::AttributeKind AttributeKindOf(absl::string_view attribute) {
  AttributeKind kind = AttributeKind::kUnspecified;
  for (absl::string_view part : absl::StrSplit(attribute, absl::ByAnyChar(" -"),
                                               absl::SkipEmpty())) {
    if (part == "and") continue;
    auto it = AttributeTable().find(std::string(part));
    if (it == AttributeTable().end()) continue;
    if (kind == AttributeKind::kUnspecified || it->second == AttributeKind::kColour) {
      kind = it->second;  // Colour wins in "light blue", "dark-green".
    }
  }
  return kind;
}

std::vector<std::string> AttributeWords(absl::string_view attribute) {
  std::vector<std::string> words;
  for (absl::string_view part : absl::StrSplit(attribute, absl::ByAnyChar(" -"),
                                               absl::SkipEmpty())) {
    if (part == "and" || part == "or") continue;
    words.push_back(NormalizeColour(part));
  }
  return words;
}

bool AttributeMatches(absl::string_view wanted, absl::string_view seen) {
  std::vector<std::string> w = AttributeWords(wanted), s = AttributeWords(seen);
  if (w.empty()) return false;
  for (const std::string& word : w) {
    if (std::find(s.begin(), s.end(), word) == s.end()) return false;
  }
  return true;
}

bool SameObject(const std::string& a, const std::string& b) {
  if (a.empty() || b.empty()) return false;
  if (a == b) return true;
  // A compound head matches its last word ("coffee mug" ~ "mug").
  auto last = [](const std::string& s) {
    size_t p = s.rfind(' ');
    return p == std::string::npos ? s : s.substr(p + 1);
  };
  std::string la = last(a), lb = last(b);
  if (la == lb) return true;
  for (const auto& group : SynonymGroups()) {
    if (group.count(la) && group.count(lb)) return true;
  }
  return false;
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

bool IsFunctionWord(const std::string& word) {
  static const auto* words = new std::set<std::string>{
      "a", "an", "the", "one", "ones", "this", "that", "these", "those", "it", "its", "of",
      "and", "or", "with", "some", "my", "your", "me", "i", "you", "is", "are", "'s", "there",
      "here", "please", "just", ",", ".", "!", "?", ";", ":"};
  return words->count(word) > 0;
}

bool IsSpatialPreposition(const std::string& word) {
  static const auto* words = new std::set<std::string>{
      "on", "in", "at", "near", "next", "beside", "by", "behind", "under", "below", "above",
      "beneath", "inside", "between", "against", "front", "underneath", "atop", "from",
      "over", "close", "besides", "left", "right"};
  return words->count(word) > 0;
}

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
