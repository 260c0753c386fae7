#include "services/grounding/lexicon.h"

#include <cctype>
#include <vector>

#include "absl/strings/match.h"

namespace grounding {

namespace {

// Household nouns a captioner and a person use for the same thing. WordNet links
// many of these (couch ~ sofa) but not all (cup ~ mug are siblings there).
const std::vector<std::vector<const char*>>& Groups() {
  static const auto* groups = new std::vector<std::vector<const char*>>{
      {"cup", "mug", "teacup", "coffee_cup", "coffee_mug"},
      {"couch", "sofa", "settee"},
      {"tv", "television", "telly", "television_set", "tv_set"},
      {"bin", "trash_can", "garbage_can", "wastebasket", "dustbin", "trash_bin",
       "waste_bin", "rubbish_bin"},
      {"fridge", "refrigerator"},
      {"laptop", "notebook_computer"},
      {"phone", "telephone", "cellphone", "cell_phone", "mobile_phone", "smartphone",
       "mobile"},
      {"bike", "bicycle"},
      {"rug", "carpet"},
      {"stove", "cooker"},
      {"cupboard", "cabinet"},
      {"pillow", "cushion"},
      {"glass", "tumbler", "drinking_glass"},
      {"trousers", "pants"},
      {"picture", "painting", "photo", "photograph"},
      {"faucet", "tap"},
      {"sink", "washbasin", "basin"},
      {"plant", "houseplant", "potted_plant", "pot_plant"},
      {"remote", "remote_control"},
      {"handbag", "purse"},
      {"computer", "pc", "desktop_computer"},
      {"speaker", "loudspeaker"},
      {"kettle", "teakettle"},
      {"curtain", "drape"},
      {"monitor", "screen", "display"},
      {"armchair", "easy_chair"},
      {"bookcase", "bookshelf"},
      {"wardrobe", "closet"},
      {"nightstand", "bedside_table", "night_table"},
      {"box", "carton"},
      {"bucket", "pail"},
      {"scissors", "shears"},
      {"sneaker", "trainer", "shoe"},
      {"jacket", "coat"},
      {"toilet_paper", "toilet_roll", "loo_roll"},
  };
  return *groups;
}

// string_view, not std::string: Stem tests ~25 literal suffixes per word on the
// grounding hot path and must not build a string for each.
bool EndsWith(absl::string_view s, absl::string_view suffix) { return absl::EndsWith(s, suffix); }

}  // namespace

std::string NormaliseCompound(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == ' ' || ch == '-') {
      if (!out.empty() && out.back() != '_') out += '_';
    } else {
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    }
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

BuiltinLexicon::BuiltinLexicon() {
  const auto& groups = Groups();
  for (size_t g = 0; g < groups.size(); ++g) {
    for (const char* w : groups[g]) group_.emplace(w, static_cast<int>(g));
  }
}

std::string BuiltinLexicon::Stem(const std::string& word) const {
  std::string w = NormaliseCompound(word);
  // Stem only the last word of a compound ("coffee_cups" -> "coffee_cup").
  if (w.size() <= 3 || group_.count(w)) return w;
  static const char* kKeep[] = {"glass", "scissors", "trousers", "pants", "shears", "series",
                                "species", "bus", "lens", "dress", "press", "grass", "mattress"};
  for (const char* k : kKeep) {
    if (EndsWith(w, k)) return w;
  }
  if (EndsWith(w, "ies")) return w.substr(0, w.size() - 3) + "y";
  if (EndsWith(w, "ves") && w.size() > 4) {
    static const char* kF[] = {"shelves", "knives", "leaves", "loaves", "halves", "wolves"};
    for (const char* f : kF) {
      if (EndsWith(w, f)) return w.substr(0, w.size() - 3) + (EndsWith(w, "knives") ? "ife" : "f");
    }
  }
  if (EndsWith(w, "sses") || EndsWith(w, "ches") || EndsWith(w, "shes") || EndsWith(w, "xes") ||
      EndsWith(w, "oes")) {
    return w.substr(0, w.size() - 2);
  }
  if (EndsWith(w, "s") && !EndsWith(w, "ss") && !EndsWith(w, "us") && !EndsWith(w, "is")) {
    return w.substr(0, w.size() - 1);
  }
  return w;
}

int BuiltinLexicon::GroupOf(const std::string& word) const {
  auto it = group_.find(Stem(word));
  return it == group_.end() ? -1 : it->second;
}

bool BuiltinLexicon::SameObject(const std::string& a, const std::string& b) const {
  const std::string sa = Stem(a), sb = Stem(b);
  if (sa.empty() || sb.empty()) return false;
  if (sa == sb) return true;
  const int ga = GroupOf(sa);
  return ga >= 0 && ga == GroupOf(sb);
}

bool BuiltinLexicon::KnowsCompound(const std::string& compound) const {
  return compound.find('_') != std::string::npos && GroupOf(compound) >= 0;
}

bool BuiltinLexicon::Synonyms(const std::string& a, const std::string& b) const {
  return SameObject(a, b);
}

}  // namespace grounding
