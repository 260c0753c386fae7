// The semantic-class CRF's caption-context features (FeatureExtractor::
// ClassFeatures, see features.h): linking words, noun groups, lexicon classes,
// WordNet noun categories.
#include <algorithm>
#include <cstring>

#include "absl/container/flat_hash_set.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/synchronization/mutex.h"
#include "lexicon/lexicon.h"
#include "services/language/features.h"

namespace language {
namespace {

bool EndsWith(const std::string& w, const char* suffix) {
  const size_t n = std::strlen(suffix);
  return w.size() > n + 1 && w.compare(w.size() - n, n, suffix) == 0;
}

// A verb form that links what follows to the phrase before it: "wearing",
// "parked", or a third-person verb right after a noun ("man wears ...").
bool IsLinkingVerb(const std::vector<TokenInfo>& tokens, int i) {
  const TokenInfo& t = tokens[i];
  if (t.pos == "x" || !(t.wn_mask & kWnVerb)) return false;
  if (EndsWith(t.word, "ing") || EndsWith(t.word, "ed")) return true;
  return EndsWith(t.word, "s") && i > 0 && tokens[i - 1].pos == "n" &&
         i + 1 < static_cast<int>(tokens.size());
}

// Lexicon word classes of one word, prefixed by `tag`.
void AddLexiconClasses(const std::string& tag, const std::string& word,
                       std::vector<std::string>* f) {
  const lexicon::Lexicon& lex = lexicon::Lexicon::Get();
  if (lex.IsFunctionWord(word)) f->push_back(tag + "fw");
  if (lex.IsSpatialWord(word)) f->push_back(tag + "sw");
  if (lex.IsGroupWord(word)) f->push_back(tag + "gw");
  if (lex.IsColourModifier(word)) f->push_back(tag + "cm");
}

// Hypernyms that name a broad kind of thing in captions; a noun gets a
// feature for each one above it (any sense, up to kCategoryDepth levels).
constexpr int kCategoryDepth = 10;
constexpr size_t kMaxCategoryMemo = 200000;
const absl::flat_hash_set<std::string>& Categories() {
  static const auto* set = new absl::flat_hash_set<std::string>{
      "person", "garment", "clothing", "headdress", "footwear", "body part", "hair",
      "vehicle", "structure", "building", "plant", "animal", "food", "container",
      "furniture", "device", "covering", "geological formation", "body of water",
      "land", "location", "region", "sign", "writing", "material", "substance",
      "color", "atmospheric phenomenon", "natural object", "part", "surface",
      "way", "area", "equipment", "implement", "decoration", "light", "shape"};
  return *set;
}

}  // namespace

std::vector<std::string> FeatureExtractor::NounCategories(const std::string& lemma) const {
  {
    absl::MutexLock lock(&categories_mu_);
    auto it = categories_.find(lemma);
    if (it != categories_.end()) return it->second;
  }
  std::vector<std::string> out;
  if (Categories().contains(lemma)) out.push_back(lemma);  // "person" is a person.
  for (const std::string& h : wordnet_->Hypernyms(lemma, 'n', kCategoryDepth)) {
    if (Categories().contains(h)) out.push_back(h);
  }
  std::sort(out.begin(), out.end());
  absl::MutexLock lock(&categories_mu_);
  if (categories_.size() < kMaxCategoryMemo) categories_.emplace(lemma, out);
  return out;
}

// Where the token stands in the caption's chain of noun groups.
struct LinkState {
  std::string link = "^";       // Word linking the token's group to what precedes it.
  std::string prev_link = "^";  // The link before that one.
  int head_before = -1;         // Head noun of the last group before `link`.
  int last_head = -1;           // Head noun of the last complete group.
  int groups_before = 0;        // Complete noun groups before the token.
};

namespace {

// Last token that is not punctuation (a closed-class word that does not start
// with a letter or digit).
int LastContent(const std::vector<TokenInfo>& tokens) {
  int last = static_cast<int>(tokens.size()) - 1;
  while (last > 0 && IsClosedClass(tokens[last].word) &&
         !absl::ascii_isalnum(static_cast<unsigned char>(tokens[last].word[0]))) {
    --last;
  }
  return last;
}

void Advance(const std::vector<TokenInfo>& tokens, int i, LinkState* s) {
  const TokenInfo& t = tokens[i];
  const int n = static_cast<int>(tokens.size());
  // Articles and unknown words (typos, brands: POS "x" but not closed-class)
  // do not link: "with a whute shirt" links "shirt" by "with".
  const bool closed = t.pos == "x" && t.word != "a" && t.word != "an" && t.word != "the" &&
                      IsClosedClass(t.word);
  if (closed || IsLinkingVerb(tokens, i)) {
    s->prev_link = s->link;
    s->link = closed ? t.word : t.lemma;
    s->head_before = s->last_head;
  }
  if (t.pos == "n" && (i + 1 == n || tokens[i + 1].pos != "n")) {
    ++s->groups_before;
    s->last_head = i;
  }
}

}  // namespace

// What the link word attaches the token to: the head noun before the link, its
// lexicographer file and categories with the link ("roof of" a part, "cup of" a
// container, "pair of" a group word); for "and" / "," / "or" the link before
// the conjunction (a second landmark or a second feature).
void FeatureExtractor::AddLinkFeatures(const std::vector<TokenInfo>& tokens, int i,
                                       const LinkState& s, std::vector<std::string>* f) const {
  const TokenInfo& t = tokens[i];
  if (s.head_before >= 0 && s.link != "^") {
    const TokenInfo& h = tokens[s.head_before];
    if (!h.lexfile.empty()) f->push_back(absl::StrCat("ph=", h.lexfile, "|", s.link));
    for (const std::string& c : NounCategories(h.lemma)) {
      f->push_back(absl::StrCat("phc=", c, "|", s.link));
    }
    const bool group = lexicon::Lexicon::Get().IsGroupWord(h.word);
    f->push_back(absl::StrCat(group ? "phg=g|" : "phg=n|", s.link, "|", t.pos));
  }
  if (s.link == "and" || s.link == "," || s.link == "or") f->push_back("co=" + s.prev_link);
}

// WordNet noun and adjective evidence whatever the POS guess.
void FeatureExtractor::AddNounEvidence(const TokenInfo& t, std::vector<std::string>* f) const {
  if (t.pos == "x") return;
  if (t.wn_mask & kWnNoun) {
    std::string lemma = wordnet_->Lemma(t.word, 'n');
    if (lemma.empty()) lemma = t.word;
    const std::string lex = wordnet_->LexFile(lemma, 'n');
    if (!lex.empty()) f->push_back("nlex=" + lex);
    for (const std::string& c : NounCategories(lemma)) f->push_back("hc=" + c);
  }
  if (t.wn_mask & kWnAdj) f->push_back("adj");
}

FeatureSequence FeatureExtractor::ClassFeatures(const std::vector<TokenInfo>& tokens) const {
  FeatureSequence seq = TokenFeatures(tokens);
  const int n = static_cast<int>(tokens.size());
  // Kind of the described thing (the first noun group's head): after a
  // person, "in" / "with" introduce what they wear or hold; after a thing, a
  // container or a feature.
  std::string subject = "none";
  for (int j = 0; j < n; ++j) {
    if (tokens[j].pos != "n" || (j + 1 < n && tokens[j + 1].pos == "n")) continue;
    subject = "thing";
    for (const std::string& c : NounCategories(tokens[j].lemma)) {
      if (c == "person" || c == "animal") subject = c;
    }
    break;
  }
  const int last_content = LastContent(tokens);
  LinkState s;
  for (int i = 0; i < n; ++i) {
    const TokenInfo& t = tokens[i];
    std::vector<std::string>& f = seq[i];
    f.push_back("rw=" + s.link);
    f.push_back(absl::StrCat("rwp=", s.link, "|", t.pos));
    const std::string g = absl::StrCat(std::min(s.groups_before, 2));
    f.push_back(absl::StrCat("ng=", g));
    f.push_back(absl::StrCat("ngrw=", g, "|", s.link));
    if (s.groups_before > 0) f.push_back(absl::StrCat("subj=", subject, "|", s.link));
    AddLinkFeatures(tokens, i, s, &f);
    // The last word ("lights on", "windows rolled up", "in color").
    if (i == last_content) f.push_back("endw=" + t.word);
    AddLexiconClasses("", t.word, &f);
    if (i > 0) AddLexiconClasses("[-1]", tokens[i - 1].word, &f);
    if (i + 1 < n) AddLexiconClasses("[1]", tokens[i + 1].word, &f);
    AddNounEvidence(t, &f);
    if (t.word.size() > 4) f.push_back("s4=" + t.word.substr(t.word.size() - 4));
    if (t.word.size() > 2) f.push_back("s1=" + t.word.substr(t.word.size() - 1));
    // Unknown words (typos, brands, names): the context decides.
    if (t.pos == "x" && !IsClosedClass(t.word) &&
        lexicon::Lexicon::Get().Find(t.word) == nullptr) {
      f.push_back("oov");
      f.push_back("oov|" + (i > 0 ? tokens[i - 1].pos : std::string("^")) + "|" +
                  (i + 1 < n ? tokens[i + 1].pos : std::string("$")));
    }
    Advance(tokens, i, &s);
  }
  return seq;
}

}  // namespace language
