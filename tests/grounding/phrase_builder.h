// Test helper: builds common::AnnotatedPhrase values by hand, the way the
// language library would annotate them, with deterministic toy word vectors
// (a word's vector is a fixed pseudo-random unit vector of dimension 32;
// words listed in kSameVector groups share one). Header-only; thread-compatible.
#ifndef TTR_TESTS_GROUNDING_PHRASE_BUILDER_H_
#define TTR_TESTS_GROUNDING_PHRASE_BUILDER_H_

#include <cmath>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/phrase.h"
#include "lexicon/lexicon.h"
#include "services/grounding/lexicon.h"
#include "services/grounding/matching.h"
#include "services/grounding/types.h"

namespace grounding_test {

inline constexpr int kDim = 32;

inline std::vector<float> WordVector(std::string word) {
  if (word == "mug") word = "cup";
  if (word == "couch") word = "sofa";
  std::mt19937 rng(static_cast<uint32_t>(std::hash<std::string>()(word)));
  std::normal_distribution<float> n(0, 1);
  std::vector<float> v(kDim);
  double norm = 0;
  for (float& x : v) {
    x = n(rng);
    norm += x * x;
  }
  for (float& x : v) x = static_cast<float>(x / std::sqrt(norm));
  return v;
}

// `classes` has one letter per token: o=object, a=attribute, l=spatial_landmark,
// x=other. E.g. Phrase("a red cup on the table", "xaoxxl").
inline common::AnnotatedPhrase Phrase(const std::string& text, const std::string& classes,
                                      bool with_vectors = true) {
  static const grounding::BuiltinLexicon lexicon;
  common::AnnotatedPhrase p;
  p.text = text;
  std::istringstream in(text);
  std::string w;
  size_t i = 0;
  while (in >> w) {
    common::Token t;
    t.text = w;
    t.lemma = lexicon.Stem(w);
    const char c = i < classes.size() ? classes[i] : 'x';
    t.semantic_class = c == 'o'   ? common::SemanticClass::kObject
                       : c == 'a' ? common::SemanticClass::kAttribute
                       : c == 'l' ? common::SemanticClass::kSpatialLandmark
                                  : common::SemanticClass::kOther;
    t.pos = (c == 'o' || c == 'l') ? "n" : c == 'a' ? "a" : "x";
    t.confidence = 1;
    p.tokens.push_back(t);
    ++i;
  }
  // Object head: last token of the first object run; attributes: runs of
  // attribute tokens joined over "and"; landmark: last landmark token.
  for (size_t k = 0; k < p.tokens.size(); ++k) {
    if (p.tokens[k].semantic_class != common::SemanticClass::kObject) continue;
    while (k + 1 < p.tokens.size() && p.tokens[k + 1].semantic_class == common::SemanticClass::kObject) ++k;
    p.object_head = p.tokens[k].lemma;
    break;
  }
  for (size_t k = 0; k < p.tokens.size(); ++k) {
    if (p.tokens[k].semantic_class != common::SemanticClass::kAttribute) continue;
    std::string attr = p.tokens[k].text;
    // "dark blue": a shade joins the colour after it, as the analyzer does.
    while (k + 1 < p.tokens.size() && lexicon::Lexicon::Get().IsColourModifier(p.tokens[k].text) &&
           p.tokens[k + 1].semantic_class == common::SemanticClass::kAttribute) {
      attr += " " + p.tokens[++k].text;
    }
    while (k + 2 < p.tokens.size() && p.tokens[k + 1].text == "and" &&
           p.tokens[k + 2].semantic_class == common::SemanticClass::kAttribute) {
      attr += " and " + p.tokens[k + 2].text;
      k += 2;
    }
    common::Attribute a{attr, common::AttributeKind::kUnspecified};
    a.kind = grounding::KindOf(a);
    p.attributes.push_back(a);
  }
  for (const auto& t : p.tokens) {
    if (t.semantic_class == common::SemanticClass::kSpatialLandmark) p.landmark = t.lemma;
  }
  if (with_vectors) {
    for (auto& cv : p.class_vectors) cv.assign(kDim, 0.0f);
    for (const auto& t : p.tokens) {
      const std::vector<float> v = WordVector(t.lemma);
      auto& sum = p.class_vectors[static_cast<int>(t.semantic_class)];
      for (int d = 0; d < kDim; ++d) sum[d] += v[d];
    }
  }
  return p;
}

inline grounding::Region MakeRegion(float x, float y, float w, float h, const std::string& caption,
                                    const std::string& classes, float score = 1.0f) {
  grounding::Region r;
  r.box = {x, y, w, h};
  r.score = score;
  r.caption = Phrase(caption, classes);
  return r;
}

}  // namespace grounding_test

#endif  // TTR_TESTS_GROUNDING_PHRASE_BUILDER_H_
