// Thread-safe wrapper over the WordNet 3.0 C API (wn.h), whose functions share
// global state and are not thread-safe: every call into the library holds one
// process-wide mutex, and answers are memoised per (word, pos) so the warm path
// never touches the library. One instance per process is enough (Open() is
// cheap after the first call). Thread-safe.
//
//   TTR_ASSIGN_OR_RETURN(std::unique_ptr<WordNet> wn, WordNet::Open());
//   wn->Lemma("cups", 'n');        // "cup"
//   wn->Synonyms("sofa", 'n');     // {"couch", "lounge"}
#ifndef TTR_LEXICON_WORDNET_H_
#define TTR_LEXICON_WORDNET_H_

#include <memory>
#include <string>
#include <vector>

#include "absl/container/flat_hash_map.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "absl/synchronization/mutex.h"

namespace lexicon {

// Bits of WordNet::PosMask.
inline constexpr int kWnNoun = 1;
inline constexpr int kWnVerb = 2;
inline constexpr int kWnAdj = 4;
inline constexpr int kWnAdv = 8;

class WordNet {
 public:
  // Opens the dictionary (wninit). Fails with kFailedPrecondition when the
  // WordNet database files are missing.
  static absl::StatusOr<std::unique_ptr<WordNet>> Open();

  // Base form of `word` for part of speech `pos` ('n', 'v', 'a', 'r'), via
  // morphstr (exceptions lists included); `word` itself when WordNet knows the
  // word as is, and "" when WordNet has no entry. Multi-word forms use spaces.
  std::string Lemma(absl::string_view word, char pos) const;
  // Best lemma over the parts of speech, nouns first; `word` when none.
  std::string AnyLemma(absl::string_view word) const;
  // Bitmask of kWn* parts of speech that the word (or its base form) has.
  int PosMask(absl::string_view word) const;
  // Lexicographer file of the first sense, e.g. "noun.artifact", "adj.all";
  // "" when none. `pos` as in Lemma.
  std::string LexFile(absl::string_view lemma, char pos) const;
  // Other lemmas in the synsets of `lemma` (all senses, first sense first,
  // deduplicated, spaces instead of underscores, lowercase).
  std::vector<std::string> Synonyms(absl::string_view lemma, char pos) const;
  // Lemmas of the hypernym synsets up to `depth` levels above each sense
  // (memoised: the CRF's features ask for the same nouns' again and again).
  std::vector<std::string> Hypernyms(absl::string_view lemma, char pos, int depth) const;
  // Number of senses of `lemma` as `pos` (0 when absent).
  int SenseCount(absl::string_view lemma, char pos) const;

 private:
  WordNet() = default;
  struct Entry {
    std::string lemma[4];    // n, v, a, r; "" when absent.
    std::string lexfile[4];  // First-sense lexicographer file per pos.
    int mask = 0;
  };
  // Looks up (and memoises) everything the hot path needs for one word.
  const Entry& Lookup(absl::string_view word) const;
  // Hypernyms from the library, uncached.
  std::vector<std::string> HypernymsUncached(absl::string_view lemma, int wn_pos, int depth) const;

  mutable absl::Mutex mu_;
  // Node-based so references stay valid while the map grows; bounded by kMaxMemo.
  mutable absl::flat_hash_map<std::string, std::unique_ptr<Entry>> memo_ ABSL_GUARDED_BY(mu_);
  // Hypernyms per "pos depth lemma"; bounded by kMaxMemo.
  mutable absl::flat_hash_map<std::string, std::vector<std::string>> hypernyms_ ABSL_GUARDED_BY(mu_);
};

// Serialises every direct use of the WordNet C library in the process (the
// vectors builder uses it too). Callers hold it around wn.h calls.
absl::Mutex& WordNetLibraryMutex();

}  // namespace lexicon

#endif  // TTR_LEXICON_WORDNET_H_
