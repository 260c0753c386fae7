#include "services/grounding/wordnet_lexicon.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"

namespace grounding {

namespace {

// WordNet spells compounds with spaces; the grounding joins them with '_'.
std::string Spaced(const std::string& w) { return absl::StrReplaceAll(w, {{"_", " "}}); }

bool Contains(const std::vector<std::string>& v, const std::string& w) {
  return std::find(v.begin(), v.end(), w) != v.end();
}

}  // namespace

WordNetLexicon::WordNetLexicon(const language::WordNet* wordnet, int hypernym_depth)
    : wordnet_(wordnet), hypernym_depth_(hypernym_depth) {}

WordNetLexicon::WordNetLexicon(std::unique_ptr<language::WordNet> wordnet, int hypernym_depth)
    : owned_(std::move(wordnet)), wordnet_(owned_.get()), hypernym_depth_(hypernym_depth) {}

std::string WordNetLexicon::Stem(const std::string& word) const {
  const std::string lemma = wordnet_->AnyLemma(Spaced(NormaliseCompound(word)));
  return lemma.empty() ? builtin_.Stem(word) : NormaliseCompound(lemma);
}

bool WordNetLexicon::KnowsCompound(const std::string& compound) const {
  if (builtin_.KnowsCompound(compound)) return true;
  return compound.find('_') != std::string::npos && !wordnet_->Lemma(Spaced(compound), 'n').empty();
}

bool WordNetLexicon::Uncached(const std::string& a, const std::string& b, bool nouns_only) const {
  const std::string la = Spaced(a), lb = Spaced(b);
  for (char pos : {'n', 'v', 'a'}) {
    if (nouns_only && pos != 'n') break;
    std::string ba = wordnet_->Lemma(la, pos), bb = wordnet_->Lemma(lb, pos);
    if (ba.empty() || bb.empty()) continue;
    if (ba == bb) return true;
    if (Contains(wordnet_->Synonyms(ba, pos), bb)) return true;
    if (pos == 'n' && nouns_only) {
      if (Contains(wordnet_->Hypernyms(ba, pos, hypernym_depth_), bb)) return true;
      if (Contains(wordnet_->Hypernyms(bb, pos, hypernym_depth_), ba)) return true;
    }
  }
  return false;
}

bool WordNetLexicon::SameObject(const std::string& a, const std::string& b) const {
  if (a.empty() || b.empty()) return false;
  if (builtin_.SameObject(a, b)) return true;
  const std::string key = absl::StrCat("o:", a < b ? a : b, "|", a < b ? b : a);
  {
    absl::MutexLock lock(&mu_);
    auto it = memo_.find(key);
    if (it != memo_.end()) return it->second;
  }
  const bool same = Uncached(a, b, /*nouns_only=*/true);
  absl::MutexLock lock(&mu_);
  if (memo_.size() > 200000) memo_.clear();
  memo_[key] = same;
  return same;
}

bool WordNetLexicon::Synonyms(const std::string& a, const std::string& b) const {
  if (a.empty() || b.empty()) return false;
  if (builtin_.Synonyms(a, b)) return true;
  const std::string key = absl::StrCat("s:", a < b ? a : b, "|", a < b ? b : a);
  {
    absl::MutexLock lock(&mu_);
    auto it = memo_.find(key);
    if (it != memo_.end()) return it->second;
  }
  const bool same = Uncached(a, b, /*nouns_only=*/false);
  absl::MutexLock lock(&mu_);
  if (memo_.size() > 200000) memo_.clear();
  memo_[key] = same;
  return same;
}

}  // namespace grounding
