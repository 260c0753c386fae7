// A bounded, thread-safe memo of what is computed from an annotated phrase's
// words: keyed by the phrase's text and checked, on a hit, against the words
// the computation reads (tokens' text, lemma and class; head; landmark;
// attributes), so the same text annotated another way is computed again, and
// no key is built of all the words per lookup. Cleared when full.
//
//   PhraseMemo<ObjectDescription> memo(16384);
//   if (std::optional<ObjectDescription> d = memo.Find(phrase)) return *d;
//   memo.Put(phrase, DescribeObject(phrase, lexicon));
#ifndef TTR_SERVICES_GROUNDING_PHRASE_MEMO_H_
#define TTR_SERVICES_GROUNDING_PHRASE_MEMO_H_

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <utility>

#include "absl/container/flat_hash_map.h"
#include "absl/strings/string_view.h"
#include "absl/synchronization/mutex.h"
#include "common/phrase.h"

namespace grounding {

namespace phrase_memo_internal {

// Calls `piece` with each word a PhraseMemo compares, in one fixed order: the
// head, the landmark, each token's text, lemma and class, each attribute's
// text and kind.
template <typename Piece>
void ForEachWord(const common::AnnotatedPhrase& p, Piece piece) {
  piece(p.object_head);
  piece(p.landmark);
  for (const common::Token& t : p.tokens) {
    piece(t.text);
    piece(t.lemma);
    const char c = static_cast<char>(t.semantic_class);
    piece(absl::string_view(&c, 1));
  }
  for (const common::Attribute& a : p.attributes) {
    piece(a.text);
    const char k = static_cast<char>(a.kind);
    piece(absl::string_view(&k, 1));
  }
}

// The words of `p`, each after its length (4 bytes), in one string.
inline std::string Words(const common::AnnotatedPhrase& p) {
  std::string out;
  ForEachWord(p, [&out](absl::string_view w) {
    const uint32_t n = static_cast<uint32_t>(w.size());
    out.append(reinterpret_cast<const char*>(&n), sizeof n);
    out.append(w.data(), w.size());
  });
  return out;
}

// Whether `words` (from Words) are the words of `p`; reads without allocating.
inline bool SameWords(absl::string_view words, const common::AnnotatedPhrase& p) {
  bool same = true;
  ForEachWord(p, [&](absl::string_view w) {
    if (!same) return;
    const uint32_t n = static_cast<uint32_t>(w.size());
    if (words.size() < sizeof n + w.size() ||
        std::memcmp(words.data(), &n, sizeof n) != 0 ||
        words.substr(sizeof n, w.size()) != w) {
      same = false;
      return;
    }
    words.remove_prefix(sizeof n + w.size());
  });
  return same && words.empty();
}

}  // namespace phrase_memo_internal

template <typename Value>
class PhraseMemo {
 public:
  explicit PhraseMemo(size_t max_entries) : max_entries_(max_entries) {}
  PhraseMemo(const PhraseMemo&) = delete;
  PhraseMemo& operator=(const PhraseMemo&) = delete;

  // A copy of the value remembered for `phrase`, or nullopt.
  std::optional<Value> Find(const common::AnnotatedPhrase& phrase) const {
    absl::MutexLock lock(&mu_);
    auto it = entries_.find(phrase.text);
    if (it == entries_.end() || !phrase_memo_internal::SameWords(it->second.words, phrase)) {
      return std::nullopt;
    }
    return it->second.value;
  }

  // Remembers `value` for `phrase` (replacing what its text had).
  void Put(const common::AnnotatedPhrase& phrase, Value value) {
    Entry entry{phrase_memo_internal::Words(phrase), std::move(value)};
    absl::MutexLock lock(&mu_);
    if (entries_.size() >= max_entries_) entries_.clear();
    entries_.insert_or_assign(phrase.text, std::move(entry));
  }

 private:
  struct Entry {
    std::string words;  // phrase_memo_internal::Words of the phrase.
    Value value;
  };
  const size_t max_entries_;
  mutable absl::Mutex mu_;
  absl::flat_hash_map<std::string, Entry> entries_ ABSL_GUARDED_BY(mu_);
};

}  // namespace grounding

#endif  // TTR_SERVICES_GROUNDING_PHRASE_MEMO_H_
