#include "lexicon/wordnet.h"

#include <wn.h>

#include <algorithm>
#include <cstring>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"

namespace lexicon {
namespace {

constexpr size_t kMaxMemo = 200000;  // Words memoised before the memo is reset.
constexpr char kPosChars[4] = {'n', 'v', 'a', 'r'};

int WnPos(char pos) {
  switch (pos) {
    case 'n': return NOUN;
    case 'v': return VERB;
    case 'a': return ADJ;
    case 'r': return ADV;
  }
  return 0;
}

int PosSlot(char pos) {
  for (int i = 0; i < 4; ++i) {
    if (kPosChars[i] == pos) return i;
  }
  return -1;
}

// WordNet spells multi-word lemmas with underscores and may use capitals.
std::string ToWn(absl::string_view word) { return absl::StrReplaceAll(word, {{" ", "_"}}); }
std::string FromWn(const char* word) {
  std::string s = absl::StrReplaceAll(word, {{"_", " "}});
  for (char& c : s) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return s;
}

// Requires WordNetLibraryMutex(). "" when absent.
std::string LemmaLocked(const std::string& wn_word, int wn_pos) {
  if (wn_word.empty() || wn_word.size() > 200) return "";
  std::vector<char> buf(wn_word.begin(), wn_word.end());
  buf.push_back('\0');
  // Inflected forms first ("glasses" -> "glass"), then the word as is.
  if (char* base = morphstr(buf.data(), wn_pos); base != nullptr) {
    std::string b = base;
    if (b != wn_word) return b;
  }
  std::vector<char> buf2(wn_word.begin(), wn_word.end());
  buf2.push_back('\0');
  if (IndexPtr idx = index_lookup(buf2.data(), wn_pos); idx != nullptr) {
    free_index(idx);
    return wn_word;
  }
  return "";
}

// Requires the mutex. Calls `fn(SynsetPtr, sense_rank)` for every sense of lemma.
template <typename Fn>
void ForEachSense(const std::string& wn_lemma, int wn_pos, Fn fn) {
  std::vector<char> buf(wn_lemma.begin(), wn_lemma.end());
  buf.push_back('\0');
  IndexPtr idx = index_lookup(buf.data(), wn_pos);
  if (idx == nullptr) return;
  for (int i = 0; i < idx->off_cnt; ++i) {
    SynsetPtr ss = read_synset(wn_pos, static_cast<long>(idx->offset[i]), buf.data());
    if (ss == nullptr) continue;
    fn(ss, i);
    free_synset(ss);
  }
  free_index(idx);
}

void AddUnique(std::vector<std::string>* out, std::string s, absl::string_view except) {
  if (s == except) return;
  if (std::find(out->begin(), out->end(), s) == out->end()) out->push_back(std::move(s));
}

}  // namespace

absl::Mutex& WordNetLibraryMutex() {
  static absl::Mutex* mu = new absl::Mutex();
  return *mu;
}

absl::StatusOr<std::unique_ptr<WordNet>> WordNet::Open() {
  {
    absl::MutexLock lock(&WordNetLibraryMutex());
    static bool opened = false;
    if (!opened) {
      if (wninit() != 0) {
        return absl::FailedPreconditionError(
            "wordnet: cannot open the WordNet 3.0 database (install wordnet-base)");
      }
      opened = true;
    }
  }
  return std::unique_ptr<WordNet>(new WordNet());
}

const WordNet::Entry& WordNet::Lookup(absl::string_view word) const {
  {
    absl::MutexLock lock(&mu_);
    auto it = memo_.find(word);
    if (it != memo_.end()) return *it->second;
  }
  auto entry = std::make_unique<Entry>();
  {
    absl::MutexLock lock(&WordNetLibraryMutex());
    const std::string wn_word = ToWn(word);
    for (int p = 0; p < 4; ++p) {
      const int wn_pos = WnPos(kPosChars[p]);
      std::string lemma = LemmaLocked(wn_word, wn_pos);
      if (lemma.empty()) continue;
      entry->mask |= 1 << p;
      entry->lemma[p] = FromWn(lemma.c_str());
      ForEachSense(lemma, wn_pos, [&](SynsetPtr ss, int rank) {
        if (rank == 0 && ss->fnum >= 0 && ss->fnum < 45) entry->lexfile[p] = lexfiles[ss->fnum];
      });
    }
  }
  absl::MutexLock lock(&mu_);
  if (memo_.size() >= kMaxMemo) {
    // Memo full: answer from a per-thread slot (accessors copy out at once).
    thread_local Entry overflow;
    overflow = *entry;
    return overflow;
  }
  auto [it, inserted] = memo_.try_emplace(std::string(word), std::move(entry));
  return *it->second;
}

std::string WordNet::Lemma(absl::string_view word, char pos) const {
  const int slot = PosSlot(pos);
  if (slot < 0) return "";
  return Lookup(word).lemma[slot];
}

std::string WordNet::AnyLemma(absl::string_view word) const {
  const Entry& e = Lookup(word);
  for (int p : {0, 2, 1, 3}) {
    if (!e.lemma[p].empty()) return e.lemma[p];
  }
  return std::string(word);
}

int WordNet::PosMask(absl::string_view word) const { return Lookup(word).mask; }

std::string WordNet::LexFile(absl::string_view lemma, char pos) const {
  const int slot = PosSlot(pos);
  if (slot < 0) return "";
  return Lookup(lemma).lexfile[slot];
}

std::vector<std::string> WordNet::Synonyms(absl::string_view lemma, char pos) const {
  std::vector<std::string> out;
  const int wn_pos = WnPos(pos);
  if (wn_pos == 0) return out;
  absl::MutexLock lock(&WordNetLibraryMutex());
  const std::string self = std::string(lemma);
  ForEachSense(ToWn(lemma), wn_pos, [&](SynsetPtr ss, int) {
    for (int w = 0; w < ss->wcount; ++w) AddUnique(&out, FromWn(ss->words[w]), self);
  });
  return out;
}

std::vector<std::string> WordNet::Hypernyms(absl::string_view lemma, char pos, int depth) const {
  const int wn_pos = WnPos(pos);
  if (wn_pos == 0 || depth <= 0) return {};
  std::string key = absl::StrCat(std::string(1, pos), depth, " ", lemma);
  {
    absl::MutexLock lock(&mu_);
    auto it = hypernyms_.find(key);
    if (it != hypernyms_.end()) return it->second;
  }
  std::vector<std::string> out = HypernymsUncached(lemma, wn_pos, depth);
  absl::MutexLock lock(&mu_);
  if (hypernyms_.size() >= kMaxMemo) hypernyms_.clear();
  hypernyms_.try_emplace(std::move(key), out);
  return out;
}

std::vector<std::string> WordNet::HypernymsUncached(absl::string_view lemma, int wn_pos,
                                                    int depth) const {
  std::vector<std::string> out;
  absl::MutexLock lock(&WordNetLibraryMutex());
  std::vector<std::pair<int, long>> frontier;  // (pos, offset)
  ForEachSense(ToWn(lemma), wn_pos, [&](SynsetPtr ss, int) {
    for (int i = 0; i < ss->ptrcount; ++i) {
      if (ss->ptrtyp[i] == HYPERPTR || ss->ptrtyp[i] == INSTANCE) {
        frontier.emplace_back(ss->ppos[i], ss->ptroff[i]);
      }
    }
  });
  for (int level = 0; level < depth && !frontier.empty(); ++level) {
    std::vector<std::pair<int, long>> next;
    for (auto [p, off] : frontier) {
      SynsetPtr ss = read_synset(p, off, nullptr);
      if (ss == nullptr) continue;
      for (int w = 0; w < ss->wcount; ++w) AddUnique(&out, FromWn(ss->words[w]), lemma);
      for (int i = 0; i < ss->ptrcount; ++i) {
        if (ss->ptrtyp[i] == HYPERPTR || ss->ptrtyp[i] == INSTANCE) {
          next.emplace_back(ss->ppos[i], ss->ptroff[i]);
        }
      }
      free_synset(ss);
    }
    frontier = std::move(next);
  }
  return out;
}

int WordNet::SenseCount(absl::string_view lemma, char pos) const {
  const int wn_pos = WnPos(pos);
  if (wn_pos == 0) return 0;
  absl::MutexLock lock(&WordNetLibraryMutex());
  std::string w = ToWn(lemma);
  std::vector<char> buf(w.begin(), w.end());
  buf.push_back('\0');
  IndexPtr idx = index_lookup(buf.data(), wn_pos);
  if (idx == nullptr) return 0;
  const int n = idx->off_cnt;
  free_index(idx);
  return n;
}

}  // namespace lexicon
