#include "services/grounding/wordnet_lexicon.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"
#include "wn.h"

namespace grounding {

namespace {

// WordNet spells compounds with spaces; the grounding joins them with '_'.
std::string Spaced(const std::string& w) { return absl::StrReplaceAll(w, {{"_", " "}}); }

bool Contains(const std::vector<std::string>& v, const std::string& w) {
  return std::find(v.begin(), v.end(), w) != v.end();
}

}  // namespace

WordNetLexicon::WordNetLexicon(const lexicon::WordNet* wordnet, int hypernym_depth, int max_senses)
    : wordnet_(wordnet), hypernym_depth_(hypernym_depth), max_senses_(max_senses) {}

WordNetLexicon::WordNetLexicon(std::unique_ptr<lexicon::WordNet> wordnet, int hypernym_depth,
                               int max_senses)
    : owned_(std::move(wordnet)),
      wordnet_(owned_.get()),
      hypernym_depth_(hypernym_depth),
      max_senses_(max_senses) {}

namespace {

// Lowercased '_'-joined words of a synset. Requires the library mutex.
void AddWords(SynsetPtr ss, std::vector<std::string>* out) {
  for (int i = 0; i < ss->wcount; ++i) {
    std::string w = ss->words[i];
    for (char& c : w) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (std::find(out->begin(), out->end(), w) == out->end()) out->push_back(w);
  }
}

}  // namespace

const WordNetLexicon::NounSenses& WordNetLexicon::SensesOf(const std::string& noun) const {
  {
    absl::MutexLock lock(&mu_);
    auto it = senses_.find(noun);
    if (it != senses_.end()) return *it->second;
  }
  auto senses = std::make_unique<NounSenses>();
  {
    absl::MutexLock lock(&lexicon::WordNetLibraryMutex());
    std::vector<char> buf(noun.begin(), noun.end());
    buf.push_back('\0');
    if (IndexPtr idx = index_lookup(buf.data(), NOUN); idx != nullptr) {
      for (int k = 0; k < idx->off_cnt && k < max_senses_ + 1; ++k) {
        senses->offsets.push_back(static_cast<long>(idx->offset[k]));
        if (k >= max_senses_) continue;  // A shared synset only (washer ~ washing machine).
        SynsetPtr ss = read_synset(NOUN, static_cast<long>(idx->offset[k]), buf.data());
        if (ss == nullptr) continue;
        if (k == 0) AddWords(ss, &senses->first);
        // Breadth-first up the hypernym pointers.
        std::vector<long> frontier;
        for (int p = 0; p < ss->ptrcount; ++p) {
          if (ss->ptrtyp[p] == HYPERPTR && ss->ppos[p] == NOUN) frontier.push_back(ss->ptroff[p]);
        }
        free_synset(ss);
        for (int depth = 0; depth < hypernym_depth_ && !frontier.empty(); ++depth) {
          std::vector<long> next;
          for (long off : frontier) {
            SynsetPtr h = read_synset(NOUN, off, const_cast<char*>(""));
            if (h == nullptr) continue;
            AddWords(h, &senses->hypernyms);
            for (int p = 0; p < h->ptrcount; ++p) {
              if (h->ptrtyp[p] == HYPERPTR && h->ppos[p] == NOUN) next.push_back(h->ptroff[p]);
            }
            free_synset(h);
          }
          frontier = std::move(next);
        }
      }
      free_index(idx);
    }
  }
  absl::MutexLock lock(&mu_);
  if (senses_.size() > 100000) senses_.clear();
  auto& slot = senses_[noun];
  if (!slot) slot = std::move(senses);
  return *slot;
}

std::string WordNetLexicon::Stem(const std::string& word) const {
  const std::string lemma = wordnet_->AnyLemma(Spaced(NormaliseCompound(word)));
  return lemma.empty() ? builtin_.Stem(word) : NormaliseCompound(lemma);
}

bool WordNetLexicon::KnowsCompound(const std::string& compound) const {
  if (builtin_.KnowsCompound(compound)) return true;
  return compound.find('_') != std::string::npos && !wordnet_->Lemma(Spaced(compound), 'n').empty();
}

bool WordNetLexicon::Uncached(const std::string& a, const std::string& b, bool nouns_only) const {
  if (nouns_only) {
    std::string la = wordnet_->Lemma(Spaced(a), 'n'), lb = wordnet_->Lemma(Spaced(b), 'n');
    if (la.empty() || lb.empty()) return false;
    la = NormaliseCompound(la);
    lb = NormaliseCompound(lb);
    if (la == lb) return true;
    const NounSenses& sa = SensesOf(la);
    const NounSenses& sb = SensesOf(lb);
    // A synset both words are commonly read in: "behind" is first a buttocks,
    // which is only the fourth sense of "can".
    for (long off : sa.offsets) {
      if (std::find(sb.offsets.begin(), sb.offsets.end(), off) != sb.offsets.end()) return true;
    }
    // Hypernymy only where the name says so: "armchair" ends with "chair".
    auto head_of = [](const std::string& hypo, const std::string& hyper) {
      return hypo.size() > hyper.size() &&
             hypo.compare(hypo.size() - hyper.size(), hyper.size(), hyper) == 0;
    };
    if (head_of(la, lb) && Contains(sa.hypernyms, lb)) return true;
    if (head_of(lb, la) && Contains(sb.hypernyms, la)) return true;
    return false;
  }
  const std::string la = Spaced(a), lb = Spaced(b);
  for (char pos : {'n', 'v', 'a'}) {
    std::string ba = wordnet_->Lemma(la, pos), bb = wordnet_->Lemma(lb, pos);
    if (ba.empty() || bb.empty()) continue;
    if (ba == bb) return true;
    if (Contains(wordnet_->Synonyms(ba, pos), bb)) return true;
  }
  return false;
}

bool WordNetLexicon::SameObject(const std::string& a, const std::string& b) const {
  if (a.empty() || b.empty()) return false;
  // The memo answers first: the built-in lexicon's stemming costs more than a lookup.
  const std::string key = absl::StrCat("o:", a < b ? a : b, "|", a < b ? b : a);
  {
    absl::MutexLock lock(&mu_);
    auto it = memo_.find(key);
    if (it != memo_.end()) return it->second;
  }
  const bool same = builtin_.SameObject(a, b) || Uncached(a, b, /*nouns_only=*/true);
  absl::MutexLock lock(&mu_);
  if (memo_.size() > 200000) memo_.clear();
  memo_[key] = same;
  return same;
}

bool WordNetLexicon::SameName(const std::string& a, const std::string& b) const {
  if (Lexicon::SameName(a, b)) return true;
  std::string la = wordnet_->Lemma(Spaced(a), 'n'), lb = wordnet_->Lemma(Spaced(b), 'n');
  if (la.empty() || lb.empty()) return false;
  la = NormaliseCompound(la);
  lb = NormaliseCompound(lb);
  return la == lb || (Contains(SensesOf(la).first, lb) && Contains(SensesOf(lb).first, la));
}

bool WordNetLexicon::Synonyms(const std::string& a, const std::string& b) const {
  if (a.empty() || b.empty()) return false;
  // The memo answers first: the built-in lexicon's stemming costs more than a lookup.
  const std::string key = absl::StrCat("s:", a < b ? a : b, "|", a < b ? b : a);
  {
    absl::MutexLock lock(&mu_);
    auto it = memo_.find(key);
    if (it != memo_.end()) return it->second;
  }
  const bool same = builtin_.Synonyms(a, b) || Uncached(a, b, /*nouns_only=*/false);
  absl::MutexLock lock(&mu_);
  if (memo_.size() > 200000) memo_.clear();
  memo_[key] = same;
  return same;
}

}  // namespace grounding
