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
#include <optional>
#include <string>
#include <utility>

#include "absl/container/flat_hash_map.h"
#include "absl/synchronization/mutex.h"
#include "common/phrase.h"

namespace grounding {

// Whether `a` and `b` have the same words (all a PhraseMemo compares but the text).
inline bool SameWords(const common::AnnotatedPhrase& a, const common::AnnotatedPhrase& b) {
  if (a.object_head != b.object_head || a.landmark != b.landmark ||
      a.attributes != b.attributes || a.tokens.size() != b.tokens.size()) {
    return false;
  }
  for (size_t i = 0; i < a.tokens.size(); ++i) {
    const common::Token& x = a.tokens[i];
    const common::Token& y = b.tokens[i];
    if (x.text != y.text || x.lemma != y.lemma || x.semantic_class != y.semantic_class) return false;
  }
  return true;
}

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
    if (it == entries_.end() || !SameWords(it->second.words, phrase)) return std::nullopt;
    return it->second.value;
  }

  // Remembers `value` for `phrase` (replacing what its text had).
  void Put(const common::AnnotatedPhrase& phrase, Value value) {
    Entry entry;
    entry.words.text = phrase.text;  // The words without the class vectors.
    entry.words.tokens = phrase.tokens;
    entry.words.object_head = phrase.object_head;
    entry.words.attributes = phrase.attributes;
    entry.words.landmark = phrase.landmark;
    entry.value = std::move(value);
    absl::MutexLock lock(&mu_);
    if (entries_.size() >= max_entries_) entries_.clear();
    entries_.insert_or_assign(phrase.text, std::move(entry));
  }

 private:
  struct Entry {
    common::AnnotatedPhrase words;
    Value value;
  };
  const size_t max_entries_;
  mutable absl::Mutex mu_;
  absl::flat_hash_map<std::string, Entry> entries_ ABSL_GUARDED_BY(mu_);
};

}  // namespace grounding

#endif  // TTR_SERVICES_GROUNDING_PHRASE_MEMO_H_
