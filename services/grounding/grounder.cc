#include "services/grounding/grounder.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <set>

#include "absl/functional/function_ref.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "services/grounding/matching.h"
#include "services/grounding/similarity.h"

namespace grounding {

using common::AnnotatedPhrase;
using common::Attribute;
using common::SemanticClass;

namespace {

bool Finite(float v) { return std::isfinite(v); }

// "f=0.123 <= alpha=0.420" (snprintf: one note per pruned region, so most of a
// scene, and absl::StrFormat costs several times more).
std::string PrunedNote(float f, float alpha) {
  char buf[64];
  const int n = std::snprintf(buf, sizeof buf, "f=%.3f <= alpha=%.3f", f, alpha);
  return std::string(buf, n > 0 ? std::min<size_t>(n, sizeof buf - 1) : 0);
}

// SWI vector of a caption. A caption that names the argument's object under another
// word of the same object (a "mug" for the argument's "cup", "couch" for "sofa")
// is encoded with the argument's object vector, so the captioner's vocabulary
// neither prunes it by alpha nor keeps its proposals from merging with each other.
std::vector<float> CaptionVector(const AnnotatedPhrase& caption, const AnnotatedPhrase& argument,
                                 const ObjectTerm& arg_object,
                                 const std::array<float, common::kNumSemanticClasses>& weights,
                                 const Lexicon& lexicon) {
  constexpr int kObject = static_cast<int>(common::SemanticClass::kObject);
  const std::vector<float>& arg_vector = argument.class_vectors[kObject];
  const ObjectTerm cap_object = ObjectOf(caption);
  if (cap_object.empty() || cap_object.head == arg_object.head || arg_vector.empty() ||
      caption.class_vectors[kObject].size() != arg_vector.size() ||
      !NamesObject(arg_object, cap_object, lexicon)) {
    return SwiVector(caption, weights);
  }
  AnnotatedPhrase same_word;
  same_word.class_vectors = caption.class_vectors;
  same_word.class_vectors[kObject] = arg_vector;
  return SwiVector(same_word, weights);
}

absl::Status ValidateRegion(size_t i, const Region& r) {
  const Box& b = r.box;
  if (!Finite(b.x) || !Finite(b.y) || !Finite(b.w) || !Finite(b.h)) {
    return absl::InvalidArgumentError(
        absl::StrCat("regions[", i, "].region.box: coordinates must be finite"));
  }
  if (!(b.w > 0) || !(b.h > 0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "regions[%d].region.box: w and h must be > 0 (got w=%g h=%g)", i, b.w, b.h));
  }
  if (!Finite(r.score)) {
    return absl::InvalidArgumentError(
        absl::StrCat("regions[", i, "].region.score: must be finite (got ", r.score, ")"));
  }
  return absl::OkStatus();
}

// Any NaN or infinity in `v`? Branch-free over the exponent bits, so the
// compiler vectorises it (a scene carries 4 x 100 floats per caption).
bool AnyNonFinite(const std::vector<float>& v) {
  uint32_t bad = 0;
  for (float x : v) {
    uint32_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    bad |= static_cast<uint32_t>((bits & 0x7f800000u) == 0x7f800000u);
  }
  return bad != 0;
}

// `field` names the phrase in an error; it is only built when there is one.
absl::Status ValidateVectors(absl::FunctionRef<std::string()> field, const AnnotatedPhrase& p,
                             size_t* dim) {
  for (int c = 0; c < common::kNumSemanticClasses; ++c) {
    const auto& v = p.class_vectors[c];
    if (v.empty()) continue;
    if (*dim == 0) *dim = v.size();
    if (v.size() != *dim) {
      return absl::InvalidArgumentError(absl::StrCat(field(), ".class_vectors: dimension ", v.size(),
                                                     " differs from ", *dim));
    }
    if (AnyNonFinite(v)) {
      return absl::InvalidArgumentError(absl::StrCat(field(), ".class_vectors: non-finite value"));
    }
  }
  return absl::OkStatus();
}

// The argument's object, falling back to its last noun when the labeller marked none.
ObjectTerm ArgumentObject(const AnnotatedPhrase& argument) {
  ObjectTerm term = ObjectOf(argument);
  if (!term.empty()) return term;
  for (auto it = argument.tokens.rbegin(); it != argument.tokens.rend(); ++it) {
    if (it->pos == "n" && it->semantic_class != SemanticClass::kSpatialLandmark) {
      term.head = NormaliseCompound(it->lemma.empty() ? it->text : it->lemma);
      return term;
    }
  }
  return term;
}

// Whether the candidates in `subset` can be told apart by their attributes,
// ignoring the canonical words in `ignore`.
bool ToldApart(const std::vector<Candidate>& candidates, const std::vector<int>& subset,
               const std::set<std::string>& ignore) {
  std::set<std::string> keys;
  bool any_nonempty = false;
  for (int i : subset) {
    std::set<std::string> words;
    for (const Attribute& a : candidates[i].attributes) {
      for (auto& w : AttributeWords(a.text)) {
        if (!ignore.count(w)) words.insert(w);
      }
    }
    any_nonempty |= !words.empty();
    keys.insert(absl::StrJoin(words, ","));
  }
  return any_nonempty && keys.size() > 1;
}

struct AttributeCheck {
  bool matched = false;   // Some argument attribute matches.
  bool conflict = false;  // Some argument attribute meets a different one of its kind.
};

AttributeCheck CheckAttributes(const std::vector<Attribute>& argument, const Candidate& c) {
  AttributeCheck check;
  for (const Attribute& a : argument) {
    const common::AttributeKind kind = KindOf(a);
    bool matched = false, same_kind = false;
    for (const Attribute& b : c.attributes) {
      if (AttributeMatches(a, b)) matched = true;
      if (kind != common::AttributeKind::kUnspecified && KindOf(b) == kind) same_kind = true;
    }
    check.matched |= matched;
    check.conflict |= !matched && same_kind;
  }
  return check;
}

std::string CandidateCaption(const Candidate& c, const ObjectTerm& object) {
  std::vector<std::string> parts;
  for (const Attribute& a : c.attributes) parts.push_back(a.text);
  std::string name = object.modifier.empty() ? object.head : object.modifier + "_" + object.head;
  std::replace(name.begin(), name.end(), '_', ' ');
  parts.push_back(name);
  return absl::StrJoin(parts, " ");
}

void AddAttributes(const std::vector<Attribute>& from, std::vector<Attribute>* into) {
  for (const Attribute& a : from) {
    const std::string key = AttributeSetKey({a});
    bool seen = false;
    for (const Attribute& b : *into) seen |= AttributeSetKey({b}) == key;
    if (!seen) into->push_back(a);
  }
}

}  // namespace

std::vector<Attribute> ObjectAttributes(const AnnotatedPhrase& phrase) {
  // Position of the object head and of the landmark tokens.
  int head = -1;
  const ObjectTerm term = ObjectOf(phrase);
  for (size_t i = 0; i < phrase.tokens.size(); ++i) {
    const auto& t = phrase.tokens[i];
    if (t.semantic_class == SemanticClass::kObject &&
        NormaliseCompound(t.lemma.empty() ? t.text : t.lemma) == term.head) {
      head = static_cast<int>(i);
      break;
    }
  }
  std::vector<Attribute> out;
  std::vector<bool> used(phrase.tokens.size(), false);
  for (const Attribute& a : phrase.attributes) {
    // Find the attribute's first word among the unused attribute-class tokens.
    const std::vector<std::string> words = AttributeWords(a.text);
    int pos = -1;
    for (size_t i = 0; i < phrase.tokens.size() && pos < 0; ++i) {
      if (used[i]) continue;
      const std::vector<std::string> tw = AttributeWords(phrase.tokens[i].text);
      if (!tw.empty() && !words.empty() && tw[0] == words[0]) pos = static_cast<int>(i);
    }
    bool landmark_attribute = false;
    if (pos >= 0) {
      used[pos] = true;
      if (head >= 0 && pos > head) {
        for (size_t j = pos + 1; j < phrase.tokens.size(); ++j) {
          if (phrase.tokens[j].semantic_class == SemanticClass::kSpatialLandmark) {
            landmark_attribute = true;
            break;
          }
        }
      }
    }
    if (!landmark_attribute) out.push_back(a);
  }
  return out;
}

ObjectDescription DescribeObject(const AnnotatedPhrase& phrase, const Lexicon& lexicon) {
  ObjectDescription d;
  d.object = ObjectOf(phrase);
  std::string folded;
  int head = -1;
  for (size_t i = 0; i < phrase.tokens.size() && !d.object.empty(); ++i) {
    const auto& t = phrase.tokens[i];
    if (t.semantic_class == SemanticClass::kObject &&
        NormaliseCompound(t.lemma.empty() ? t.text : t.lemma) == d.object.head) {
      head = static_cast<int>(i);
      break;
    }
  }
  if (head > 0) {
    {
      const auto& m = phrase.tokens[head - 1];
      const std::string mod = NormaliseCompound(m.lemma.empty() ? m.text : m.lemma);
      // A modifier of a known attribute kind stays an attribute ("plastic bag",
      // "straw hat" are WordNet compounds, but plastic and straw are materials).
      if (m.semantic_class == SemanticClass::kAttribute && d.object.modifier.empty() &&
          KindOf({m.text, common::AttributeKind::kUnspecified}) == common::AttributeKind::kUnspecified &&
          lexicon.KnowsCompound(mod + "_" + d.object.head)) {
        d.object.modifier = mod;
        folded = m.text;
      }
    }
  }
  std::vector<Attribute> attributes = ObjectAttributes(phrase);
  // Attribute words the labeller took for part of the object's name ("wicker basket").
  for (int i = 0; i < head; ++i) {
    const auto& t = phrase.tokens[i];
    if (t.semantic_class != SemanticClass::kObject) continue;
    Attribute a{t.text, common::AttributeKind::kUnspecified};
    if (KindOf(a) != common::AttributeKind::kUnspecified) attributes.push_back(a);
  }
  std::vector<std::string> keys;  // AttributeSetKey of each of d.attributes.
  for (Attribute& a : attributes) {
    if (!folded.empty() && a.text == folded) continue;
    a.kind = KindOf(a);
    if (a.kind == common::AttributeKind::kUnspecified) continue;
    std::string key = AttributeSetKey({a});
    if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
    keys.push_back(std::move(key));
    d.attributes.push_back(std::move(a));
  }
  return d;
}

AnnotatedPhrase ArgumentForGrounding(const AnnotatedPhrase& argument) {
  bool has_object = false, has_landmark = false;
  for (const auto& t : argument.tokens) {
    has_object |= t.semantic_class == SemanticClass::kObject;
    has_landmark |= t.semantic_class == SemanticClass::kSpatialLandmark;
  }
  if (has_object || !has_landmark) return argument;
  AnnotatedPhrase p = argument;
  // The first landmark run is the object; its known attribute words are attributes.
  p.object_head.clear();
  bool in_run = false, run_done = false;
  for (auto& t : p.tokens) {
    if (t.semantic_class != SemanticClass::kSpatialLandmark) {
      run_done |= in_run;
      continue;
    }
    if (run_done) continue;
    in_run = true;
    Attribute a{t.text, common::AttributeKind::kUnspecified};
    if (KindOf(a) != common::AttributeKind::kUnspecified) {
      t.semantic_class = SemanticClass::kAttribute;
      bool seen = false;
      for (const Attribute& b : p.attributes) seen |= AttributeSetKey({b}) == AttributeSetKey({a});
      if (!seen) p.attributes.push_back({t.text, KindOf(a)});
    } else {
      t.semantic_class = SemanticClass::kObject;
      p.object_head = t.lemma.empty() ? t.text : t.lemma;
    }
  }
  p.landmark.clear();
  auto& obj = p.class_vectors[static_cast<int>(SemanticClass::kObject)];
  auto& lm = p.class_vectors[static_cast<int>(SemanticClass::kSpatialLandmark)];
  if (obj.empty()) obj.assign(lm.size(), 0.0f);
  if (obj.size() == lm.size()) {
    for (size_t i = 0; i < lm.size(); ++i) obj[i] += lm[i];
    lm.clear();
  }
  return p;
}

AmbiguityState DecideState(const std::vector<Attribute>& argument_attributes,
                           const std::vector<Candidate>& candidates,
                           const std::vector<int>& matching, int* grounded_index,
                           std::string* reason) {
  *grounded_index = -1;
  if (matching.empty()) {
    *reason = "no candidate names the argument's object";
    return AmbiguityState::kNF;
  }
  std::set<std::string> arg_words;
  for (const Attribute& a : argument_attributes) {
    for (auto& w : AttributeWords(a.text)) arg_words.insert(w);
  }
  if (matching.size() == 1) {
    const Candidate& c = candidates[matching[0]];
    if (argument_attributes.empty()) {
      if (c.attributes.empty()) {
        *grounded_index = matching[0];
        *reason = "one candidate, no attributes asked or seen";
        return AmbiguityState::kNQ;
      }
      *reason = absl::StrCat("one candidate with unasked attributes {", AttributeSetKey(c.attributes), "}");
      return AmbiguityState::kIMA;
    }
    const AttributeCheck check = CheckAttributes(argument_attributes, c);
    if (check.conflict) {
      *reason = absl::StrCat("one candidate; its attributes {", AttributeSetKey(c.attributes),
                             "} differ in kind from the argument's {", absl::StrJoin(arg_words, ","), "}");
      return AmbiguityState::kAM;
    }
    if (check.matched) {
      *grounded_index = matching[0];
      *reason = "one candidate with a matching attribute";
      return AmbiguityState::kNQ;
    }
    *reason = absl::StrCat("one candidate; no attribute of the asked kind (has {",
                           AttributeSetKey(c.attributes), "})");
    return AmbiguityState::kANF;
  }
  if (argument_attributes.empty()) {
    const bool apart = ToldApart(candidates, matching, {});
    *reason = absl::StrCat(matching.size(), " candidates, ",
                           apart ? "attributes tell them apart" : "attributes cannot tell them apart");
    return apart ? AmbiguityState::kAA : AmbiguityState::kAOA;
  }
  std::vector<int> agreeing;
  for (int i : matching) {
    const AttributeCheck check = CheckAttributes(argument_attributes, candidates[i]);
    if (check.matched && !check.conflict) agreeing.push_back(i);
  }
  if (agreeing.size() == 1) {
    *grounded_index = agreeing[0];
    *reason = absl::StrCat(matching.size(), " candidates, exactly one has the asked attribute");
    return AmbiguityState::kNQ;
  }
  const std::vector<int>& pool = agreeing.empty() ? matching : agreeing;
  const bool apart = ToldApart(candidates, pool, agreeing.empty() ? std::set<std::string>{} : arg_words);
  *reason = absl::StrCat(matching.size(), " candidates, ", agreeing.size(),
                         " with the asked attribute; ",
                         apart ? "other attributes tell them apart" : "attributes cannot tell them apart");
  return apart ? AmbiguityState::kAA : AmbiguityState::kAOA;
}

Grounder::Grounder(const Lexicon* lexicon, const ParamsByVariant& params, GrounderOptions options)
    : lexicon_(lexicon), params_(params), options_(options) {}

ObjectDescription Grounder::Describe(const AnnotatedPhrase& phrase, bool* memoized) const {
  constexpr size_t kMaxEntries = 16384;  // ~ a few MB; cleared when full.
  std::string key = absl::StrCat(phrase.text, "\x1f", phrase.object_head, "\x1f", phrase.landmark);
  for (const auto& t : phrase.tokens) {
    absl::StrAppend(&key, "\x1e", t.text, "\x1f", t.lemma, "\x1f",
                    static_cast<int>(t.semantic_class));
  }
  for (const auto& a : phrase.attributes) {
    absl::StrAppend(&key, "\x1d", a.text, "\x1f", static_cast<int>(a.kind));
  }
  {
    absl::MutexLock lock(&memo_->mu);
    auto it = memo_->entries.find(key);
    *memoized = it != memo_->entries.end();
    if (*memoized) return it->second;
  }
  ObjectDescription d = DescribeObject(phrase, *lexicon_);
  absl::MutexLock lock(&memo_->mu);
  if (memo_->entries.size() >= kMaxEntries) memo_->entries.clear();
  memo_->entries.emplace(std::move(key), d);
  return d;
}

absl::StatusOr<GroundResult> Grounder::Ground(const AnnotatedPhrase& given_argument,
                                              absl::Span<const Region> regions, Variant variant,
                                              const GroundingParams* override_params) const {
  const AnnotatedPhrase argument = ArgumentForGrounding(given_argument);
  const GroundingParams& p = override_params ? *override_params : params(variant);
  if (regions.size() > options_.max_regions) {
    return absl::InvalidArgumentError(absl::StrCat("regions: ", regions.size(),
                                                   " regions exceeds the limit of ",
                                                   options_.max_regions));
  }
  ObjectDescription arg_description = DescribeObject(argument, *lexicon_);
  if (arg_description.object.empty()) arg_description.object = ArgumentObject(argument);
  const ObjectTerm& arg_object = arg_description.object;
  if (arg_object.empty()) {
    return absl::InvalidArgumentError(absl::StrCat("argument: '", argument.text,
                                                   "' names no object (no object or noun token)"));
  }
  size_t dim = 0;
  if (absl::Status s = ValidateVectors([] { return std::string("argument"); }, argument, &dim);
      !s.ok()) {
    return s;
  }
  for (size_t i = 0; i < regions.size(); ++i) {
    if (absl::Status s = ValidateRegion(i, regions[i]); !s.ok()) return s;
    if (absl::Status s = ValidateVectors([i] { return absl::StrCat("regions[", i, "].caption"); },
                                         regions[i].caption, &dim);
        !s.ok()) {
      return s;
    }
  }
  const bool vector_variant = variant != Variant::kMeteor;
  if (vector_variant && !regions.empty() && dim == 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        "argument.class_vectors: variant ", VariantName(variant), " needs class vectors"));
  }

  GroundResult result;
  result.variant = variant;
  const size_t n = regions.size();
  // f(A, c_i), and unit caption vectors for f(c_i, c_1).
  std::array<float, common::kNumSemanticClasses> weights = p.weights;
  if (variant == Variant::kAvg) weights.fill(1.0f);
  std::vector<float> arg_vec;
  if (vector_variant) {
    arg_vec = SwiVector(argument, weights);
    Normalise(&arg_vec);
  }
  std::vector<std::vector<float>> vecs(n);
  std::vector<float> sim(n, 0.0f);
  std::vector<bool> usable(n, true);
  for (size_t i = 0; i < n; ++i) {
    const AnnotatedPhrase& cap = regions[i].caption;
    if (cap.text.empty() && cap.tokens.empty()) {
      usable[i] = false;
      continue;
    }
    if (vector_variant) {
      vecs[i] = CaptionVector(cap, argument, arg_object, weights, *lexicon_);
      Normalise(&vecs[i]);
      sim[i] = Dot(arg_vec, vecs[i]);
    } else {
      sim[i] = MeteorScore(argument, cap, *lexicon_);
    }
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return sim[a] > sim[b]; });

  std::vector<int> relevant;
  for (int i : order) {
    if (!usable[i]) {
      result.trace.push_back({i, "pruned", -1, 0, 0, 0, "empty caption"});
    } else if (sim[i] > p.alpha) {
      relevant.push_back(i);
    } else {
      result.trace.push_back(
          {i, "pruned", -1, sim[i], 0, 0, PrunedNote(sim[i], p.alpha)});
    }
  }

  std::vector<ObjectDescription> described(n);
  for (int i : relevant) {
    bool memoized = false;
    described[i] = Describe(regions[i].caption, &memoized);
    ++(memoized ? result.descriptions_memoized : result.descriptions_computed);
  }
  std::vector<bool> removed(n, false);
  const bool suppress = variant == Variant::kTtr;
  for (size_t r = 0; r < relevant.size(); ++r) {
    const int c1 = relevant[r];
    if (removed[c1]) continue;
    Candidate cand;
    cand.box = regions[c1].box;
    cand.object_head = described[c1].object.head;
    cand.attributes = described[c1].attributes;
    cand.score = sim[c1];
    cand.region_indices.push_back(c1);
    const int index = static_cast<int>(result.candidates.size());
    result.trace.push_back({c1, "kept", index, sim[c1], 0, 0,
                            absl::StrCat("'", regions[c1].caption.text, "'")});
    bool merged_any = false;
    if (suppress) {
      for (size_t k = r + 1; k < relevant.size(); ++k) {
        const int ci = relevant[k];
        if (removed[ci]) continue;
        const float iou = IoU(regions[ci].box, regions[c1].box);
        if (!(iou > p.beta)) continue;
        const float pair = Dot(vecs[ci], vecs[c1]);
        if (!(pair > p.alpha)) continue;
        removed[ci] = true;
        if (NamesObject(described[c1].object, described[ci].object, *lexicon_)) {
          AddAttributes(described[ci].attributes, &cand.attributes);
          cand.box = UnionBox(cand.box, regions[ci].box);
          cand.region_indices.push_back(ci);
          merged_any = true;
          result.trace.push_back({ci, "merged", index, sim[ci], iou, pair,
                                  absl::StrCat("'", regions[ci].caption.text, "' into '",
                                               regions[c1].caption.text, "'")});
        } else {
          result.trace.push_back({ci, "suppressed", index, sim[ci], iou, pair,
                                  absl::StrCat("'", regions[ci].caption.text,
                                               "' overlaps but names another object")});
        }
      }
    }
    cand.caption =
        merged_any ? CandidateCaption(cand, described[c1].object) : regions[c1].caption.text;
    cand.matches_argument = NamesObject(arg_object, described[c1].object, *lexicon_);
    result.candidates.push_back(std::move(cand));
  }

  std::vector<int> matching;
  for (size_t i = 0; i < result.candidates.size(); ++i) {
    if (result.candidates[i].matches_argument) matching.push_back(static_cast<int>(i));
  }
  std::string reason;
  result.state = DecideState(arg_description.attributes, result.candidates, matching,
                             &result.grounded_index, &reason);
  result.trace.push_back({-1, "state", result.grounded_index, 0, 0, 0,
                          absl::StrCat(StateName(result.state), ": ", reason, " (object '",
                                       arg_object.head, "', ", matching.size(), " of ",
                                       result.candidates.size(), " candidates name it)")});
  return result;
}

}  // namespace grounding
