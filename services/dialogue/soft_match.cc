#include "services/dialogue/soft_match.h"

#include <utility>
#include <vector>

#include "lexicon/lexicon.h"
#include "services/dialogue/cues.h"
#include "services/dialogue/text.h"

namespace dialogue {
namespace {

using common::AttributeKind;

// Words the offered candidates' captions use (heads, attributes, landmarks).
std::set<std::string> OfferedWords(const AnswerContext& ctx) {
  std::set<std::string> pool;
  for (int c : ctx.considered) pool.insert(ctx.caption_words[c].begin(), ctx.caption_words[c].end());
  return pool;
}

// Every caption word and every scene region's word: what a landmark may name.
std::set<std::string> SceneWords(const AnswerContext& ctx) {
  std::set<std::string> pool;
  for (const std::set<std::string>& words : ctx.caption_words) pool.insert(words.begin(), words.end());
  for (const Region& r : ctx.scene) {
    const std::vector<std::string>& words = ReadCaption(r.caption)->singular_tokens;
    pool.insert(words.begin(), words.end());
  }
  return pool;
}

// The word of `pool` that is `word` or names the same object ("couch" ->
// "sofa" by the lexicon's synonyms); "" when none.
std::string InPool(const std::string& word, const std::set<std::string>& pool) {
  if (pool.count(word)) return word;
  for (const std::string& w : pool) {
    if (SameObject(word, w)) return w;
  }
  return "";
}

bool SomeOfferedHas(const AnswerContext& ctx, const std::string& attribute) {
  for (int c : ctx.considered) {
    if (CandidateMatchesAttribute(ctx, c, attribute)) return true;
  }
  return false;
}

bool NamesAnObject(const AnswerContext& ctx, const std::string& word) {
  for (int c : ctx.considered) {
    if (SameObject(word, ctx.candidates[c].object_head)) return true;
  }
  return false;
}

// The size a size word of the lexicon means ("massive" is big, "petite"
// small: its canonical or broader form is a size of sizes.tsv); false otherwise.
bool LexiconSize(const std::string& word, PositionalRef* out) {
  const lexicon::AttributeEntry* e = lexicon::Lexicon::Get().Find(word);
  if (e == nullptr || e->kind != AttributeKind::kSize) return false;
  for (const std::string& w : {e->canonical, e->broader}) {
    if (!w.empty() && CueLexicon::Get().SizeOf(w, &out->position)) {
      out->kind = RefKind::kSize;
      return true;
    }
  }
  return false;
}

// The size a word the lexicon lacks means by its vector ("teeny" ~ "small");
// false when it is close to none.
bool SoftSize(const std::string& word, const SoftMatchOptions& options, PositionalRef* out) {
  if (options.similarity == nullptr || AttributeKindOf(word) != AttributeKind::kUnspecified) {
    return false;
  }
  float best = options.min_similarity;
  bool found = false;
  for (const auto& [size_word, position] : CueLexicon::Get().sizes()) {
    const float s = options.similarity->Similarity(word, size_word);
    if (s >= best) {
      best = s;
      out->kind = RefKind::kSize;
      out->position = position;
      found = true;
    }
  }
  return found;
}

// Attributes no offered candidate has become the caption word they mean, or
// a size; the rest stay.
void MatchAttributes(const AnswerContext& ctx, const SoftMatchOptions& options,
                     const std::set<std::string>& pool, std::vector<std::string>* attributes,
                     std::vector<PositionalRef>* sizes) {
  std::vector<std::string> kept;
  for (std::string& a : *attributes) {
    if (a.find(' ') != std::string::npos || SomeOfferedHas(ctx, a) || !InPool(a, pool).empty()) {
      kept.push_back(std::move(a));
      continue;
    }
    const std::string closest = ClosestWord(a, pool, options);
    PositionalRef size;
    if (!closest.empty()) {
      kept.push_back(closest);
    } else if (LexiconSize(a, &size) || SoftSize(a, options, &size)) {
      sizes->push_back(size);
    } else {
      kept.push_back(std::move(a));
    }
  }
  *attributes = std::move(kept);
}

// Nouns the captions lack that mean a caption's object ("purse" ~ "handbag")
// name that object; those that mean another caption word are attributes.
void MatchObjects(const AnswerContext& ctx, const SoftMatchOptions& options,
                  const std::set<std::string>& pool, References* refs) {
  std::vector<std::string> kept;
  for (std::string& o : refs->novel_objects) {
    const std::string closest = ClosestWord(o, pool, options);
    if (closest.empty()) {
      kept.push_back(std::move(o));
    } else if (NamesAnObject(ctx, closest)) {
      refs->objects.push_back(closest);
    } else {
      refs->attributes.push_back(closest);
    }
  }
  refs->novel_objects = std::move(kept);
}

}  // namespace

std::string ClosestWord(const std::string& word, const std::set<std::string>& pool,
                        const SoftMatchOptions& options) {
  if (options.similarity == nullptr || word.size() < 3 || IsFunctionWord(word)) return "";
  const AttributeKind kind = AttributeKindOf(word);
  std::string best;
  float best_similarity = options.min_similarity;
  for (const std::string& w : pool) {
    if (w == word || w.size() < 3 || IsFunctionWord(w)) continue;
    if (kind != AttributeKind::kUnspecified && AttributeKindOf(w) == kind) continue;
    const float s = options.similarity->Similarity(word, w);
    if (s >= best_similarity) {
      best_similarity = s;
      best = w;
    }
  }
  return best;
}

void SoftMatch(const AnswerContext& ctx, const SoftMatchOptions& options, References* refs) {
  const std::set<std::string> offered = OfferedWords(ctx);
  MatchObjects(ctx, options, offered, refs);
  MatchAttributes(ctx, options, offered, &refs->attributes, &refs->positional);
  std::vector<PositionalRef> negated_sizes;
  MatchAttributes(ctx, options, offered, &refs->negated_attributes, &negated_sizes);
  for (const PositionalRef& p : negated_sizes) refs->negated_positional.push_back(p);
  if (refs->landmarks.empty()) return;  // The scene's words are for landmarks only.
  const std::set<std::string> scene = SceneWords(ctx);
  for (LandmarkRef& l : refs->landmarks) {
    for (std::string& w : l.words) {
      const std::string same = InPool(w, scene);
      if (!same.empty()) {
        w = same;
        continue;
      }
      const std::string closest = ClosestWord(w, scene, options);
      if (!closest.empty()) w = closest;
    }
  }
}

}  // namespace dialogue
