#include "services/language/attribute_lexicon.h"

#include <map>

#include "absl/strings/str_split.h"

namespace language {
namespace {

using common::AttributeKind;

const std::map<std::string, AttributeKind, std::less<>>& Lexicon() {
  static const auto* lexicon = [] {
    auto* m = new std::map<std::string, AttributeKind, std::less<>>();
    for (const char* w :
         {"red", "green", "blue", "yellow", "orange", "purple", "violet", "pink", "brown",
          "black", "white", "gray", "grey", "silver", "gold", "golden", "beige", "tan",
          "navy", "teal", "turquoise", "maroon", "cream", "ivory", "cyan", "magenta",
          "lilac", "lavender", "olive", "khaki", "burgundy", "crimson", "scarlet", "copper",
          "bronze", "colorful", "colourful", "multicolored", "multicoloured", "greyish",
          "grayish", "reddish", "bluish", "greenish", "yellowish", "brownish", "pinkish",
          "blond", "blonde", "aqua", "mint", "peach", "indigo", "charcoal"}) {
      (*m)[w] = AttributeKind::kColour;
    }
    for (const char* w :
         {"plastic", "wooden", "wood", "metal", "metallic", "steel", "glass", "ceramic",
          "paper", "cardboard", "leather", "cotton", "wool", "woolen", "woollen", "silk",
          "rubber", "stone", "marble", "porcelain", "iron", "aluminum", "aluminium",
          "fabric", "cloth", "denim", "velvet", "wicker", "bamboo", "concrete", "brick",
          "chrome", "tin", "clay", "granite", "linen", "nylon", "polyester", "straw",
          "stainless", "crystal", "foam", "suede", "wire", "terracotta"}) {
      (*m)[w] = AttributeKind::kMaterial;
    }
    for (const char* w :
         {"big", "small", "large", "little", "tiny", "huge", "tall", "short", "long",
          "wide", "narrow", "thin", "thick", "giant", "mini", "medium", "miniature",
          "enormous", "massive", "high", "low", "deep", "shallow", "slim", "bigger",
          "smaller", "larger", "largest", "smallest", "biggest", "taller", "tallest",
          "shorter", "longer", "petite"}) {
      (*m)[w] = AttributeKind::kSize;
    }
    for (const char* w :
         {"striped", "stripy", "dotted", "spotted", "checkered", "chequered", "checked",
          "plaid", "floral", "flowered", "patterned", "polka", "plain", "printed",
          "tartan", "paisley", "camouflage", "zebra", "leopard", "speckled", "dots",
          "stripes", "stripe", "flowery"}) {
      (*m)[w] = AttributeKind::kPattern;
    }
    for (const char* w :
         {"round", "square", "rectangular", "circular", "oval", "triangular", "flat",
          "curved", "cylindrical", "spherical", "cubic", "hexagonal", "octagonal",
          "pointed", "pointy", "rounded", "straight", "bent", "heart-shaped", "star-shaped"}) {
      (*m)[w] = AttributeKind::kShape;
    }
    for (const char* w :
         {"open", "closed", "empty", "full", "dirty", "clean", "broken", "new", "old",
          "wet", "dry", "hot", "cold", "warm", "folded", "crumpled", "lit", "unlit",
          "filled", "half-full", "opened", "shut", "used", "worn", "torn", "fresh",
          "ripe", "rotten", "empty-looking", "sliced", "cut", "stacked", "rolled",
          "wrinkled", "messy", "tidy", "damaged", "cracked", "frozen", "melted", "lidded"}) {
      (*m)[w] = AttributeKind::kState;
    }
    return m;
  }();
  return *lexicon;
}

// Words that only qualify a colour ("light blue", "dark-green").
bool IsColourModifier(absl::string_view w) {
  return w == "light" || w == "dark" || w == "bright" || w == "pale" || w == "deep" ||
         w == "navy" || w == "sky" || w == "baby" || w == "pastel" || w == "neon";
}

bool IsConnector(absl::string_view w) {
  return w == "and" || w == "or" || w == "&" || w == "," || w == "with" || w == "-";
}

std::vector<std::string> Words(absl::string_view attribute) {
  std::vector<std::string> out;
  for (absl::string_view part :
       absl::StrSplit(attribute, absl::ByAnyChar(" -/"), absl::SkipEmpty())) {
    out.emplace_back(part);
  }
  return out;
}

AttributeKind WordKind(absl::string_view w) {
  auto it = Lexicon().find(w);
  return it == Lexicon().end() ? AttributeKind::kUnspecified : it->second;
}

}  // namespace

AttributeKind AttributeKindOf(absl::string_view attribute) {
  if (AttributeKind k = WordKind(attribute); k != AttributeKind::kUnspecified) return k;
  AttributeKind kind = AttributeKind::kUnspecified;
  bool any_colour = false;
  for (const std::string& w : Words(attribute)) {
    if (IsConnector(w)) continue;
    AttributeKind k = WordKind(w);
    if (k == AttributeKind::kColour) any_colour = true;
    if (k == AttributeKind::kUnspecified) {
      if (IsColourModifier(w)) continue;
      continue;  // Unknown words do not veto the kind of the known ones.
    }
    if (kind == AttributeKind::kUnspecified) {
      kind = k;
    } else if (kind != k) {
      // Mixed kinds ("dark wooden"?): a colour word wins, else the first kind.
      if (k == AttributeKind::kColour) kind = k;
    }
  }
  if (any_colour) return AttributeKind::kColour;
  return kind;
}

std::string NormalizeColour(absl::string_view word) {
  if (word == "grey" || word == "greyish" || word == "grayish") return "gray";
  if (word == "golden") return "gold";
  if (word == "colourful" || word == "multicoloured" || word == "multicolored") {
    return "colorful";
  }
  if (word == "reddish") return "red";
  if (word == "bluish") return "blue";
  if (word == "greenish") return "green";
  if (word == "yellowish") return "yellow";
  if (word == "brownish") return "brown";
  if (word == "pinkish") return "pink";
  if (word == "blonde") return "blond";
  return std::string(word);
}

std::vector<std::string> ColoursOf(absl::string_view attribute) {
  std::vector<std::string> out;
  for (const std::string& w : Words(attribute)) {
    if (WordKind(w) == AttributeKind::kColour) out.push_back(NormalizeColour(w));
  }
  return out;
}

bool AttributeMatches(absl::string_view wanted, absl::string_view seen) {
  auto normal = [](absl::string_view a) {
    std::string out;
    for (const std::string& w : Words(a)) {
      if (!out.empty()) out.push_back(' ');
      out += NormalizeColour(w);
    }
    return out;
  };
  if (normal(wanted) == normal(seen)) return true;
  const std::vector<std::string> want = ColoursOf(wanted);
  const std::vector<std::string> have = ColoursOf(seen);
  if (want.size() != 1 || have.empty()) return false;
  // A single wanted colour matches either colour of "red and white" but not
  // when `wanted` qualifies it differently ("dark red" vs "light red" still match).
  for (const std::string& c : have) {
    if (c == want[0]) return true;
  }
  return false;
}

}  // namespace language
