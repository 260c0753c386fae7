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
#include "common/status_macros.h"
#include "services/grounding/identity.h"
#include "services/grounding/matching.h"
#include "services/grounding/similarity.h"
#include "services/grounding/state.h"

namespace grounding {

using common::AnnotatedPhrase;
using common::Attribute;
using common::SemanticClass;

namespace {

bool Finite(float v) { return std::isfinite(v); }

// Appends `v` as printf's "%.3f" does (the value times 1000 is exact in a
// double and rounds to nearest, ties to even, as glibc's printf).
void AppendFixed3(float v, std::string* out) {
  const double scaled = std::nearbyint(std::fabs(static_cast<double>(v)) * 1000.0);
  if (std::signbit(v)) out->push_back('-');
  const auto n = static_cast<long long>(scaled);
  absl::StrAppend(out, n / 1000, ".");
  const int frac = static_cast<int>(n % 1000);
  out->push_back(static_cast<char>('0' + frac / 100));
  out->push_back(static_cast<char>('0' + frac / 10 % 10));
  out->push_back(static_cast<char>('0' + frac % 10));
}

}  // namespace

std::string PrunedNote(float f, float alpha) {
  if (!std::isfinite(f) || !std::isfinite(alpha) || std::fabs(f) > 1e9f || std::fabs(alpha) > 1e9f) {
    return absl::StrFormat("f=%.3f <= alpha=%.3f", f, alpha);
  }
  std::string note;
  note.reserve(24);
  note.append("f=");
  AppendFixed3(f, &note);
  note.append(" <= alpha=");
  AppendFixed3(alpha, &note);
  return note;
}

namespace {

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


// The paper's redundancy suppression (ttr-paper; the other variants keep every
// relevant caption): c1 = best remaining caption; a later caption with IoU > beta
// and f(c_i, c1) > alpha is redundant with it: merged (attributes and box) when it
// names c1's object, else suppressed.
std::vector<Candidate> SuppressRedundancy(absl::Span<const Region> regions,
                                          const std::vector<int>& relevant,
                                          const std::vector<ObjectDescription>& described,
                                          const std::vector<float>& sim,
                                          const std::vector<std::vector<float>>& vecs,
                                          const GroundingParams& p, bool suppress,
                                          const Lexicon& lexicon, std::vector<TraceEntry>* trace) {
  std::vector<Candidate> out;
  std::vector<bool> removed(regions.size(), false);
  for (size_t r = 0; r < relevant.size(); ++r) {
    const int c1 = relevant[r];
    if (removed[c1]) continue;
    Candidate cand;
    cand.box = regions[c1].box;
    cand.object_head = described[c1].object.head;
    cand.attributes = described[c1].attributes;
    cand.score = sim[c1];
    cand.region_indices.push_back(c1);
    const int index = static_cast<int>(out.size());
    trace->push_back({c1, "kept", index, sim[c1], 0, 0, absl::StrCat("'", regions[c1].caption.text, "'")});
    bool merged_any = false;
    for (size_t k = r + 1; suppress && k < relevant.size(); ++k) {
      const int ci = relevant[k];
      if (removed[ci]) continue;
      const float iou = IoU(regions[ci].box, regions[c1].box);
      if (!(iou > p.beta)) continue;
      const float pair = Dot(vecs[ci], vecs[c1]);
      if (!(pair > p.alpha)) continue;
      removed[ci] = true;
      const bool same = NamesObject(described[c1].object, described[ci].object, lexicon);
      if (same) {
        MergeAttributes(described[ci].attributes, &cand.attributes);
        cand.box = UnionBox(cand.box, regions[ci].box);
        cand.region_indices.push_back(ci);
        merged_any = true;
      }
      trace->push_back({ci, same ? "merged" : "suppressed", index, sim[ci], iou, pair,
                        absl::StrCat("'", regions[ci].caption.text,
                                     same ? "' into '" : "' overlaps '", regions[c1].caption.text,
                                     same ? "'" : "' but names another object")});
    }
    cand.caption = merged_any ? CandidateCaption(cand.attributes, described[c1].object)
                              : regions[c1].caption.text;
    out.push_back(std::move(cand));
  }
  return out;
}

// When no relevant caption's head names the argument's object by its own name
// (or a listed synonym: NameLevel 2), the captions that mention it elsewhere ("a
// man wearing a silver backpack", "a woman reading a newspaper") stand in; a
// caption about a thing only related to it ("a man holding papers" for "the
// newspaper") does not keep them out, and the closest name then wins.
absl::Status AddMentions(absl::Span<const Region> regions, const std::vector<int>& order,
                         const std::vector<bool>& usable, const ObjectTerm& arg_object,
                         const Lexicon& lexicon, const common::Stop& stop,
                         std::vector<ObjectDescription>* described, std::vector<int>* relevant) {
  for (int i : *relevant) {
    if (NameLevel(arg_object, (*described)[i].object, lexicon) == 2) return absl::OkStatus();
  }
  // Membership of `relevant`, for the regions added below.
  std::vector<bool> in_relevant(regions.size(), false);
  for (int i : *relevant) in_relevant[i] = true;
  for (size_t k = 0; k < order.size(); ++k) {
    if (k % kRegionsPerStopCheck == 0) TTR_RETURN_IF_ERROR(stop.Check());
    const int i = order[k];
    if (!usable[i] || (in_relevant[i] && NamesObject(arg_object, (*described)[i].object, lexicon))) {
      continue;  // A caption about the object (or a related one) stays what it is.
    }
    ObjectDescription m = DescribeMention(regions[i].caption, arg_object, lexicon);
    if (m.object.empty()) continue;
    (*described)[i] = std::move(m);
    if (!in_relevant[i]) {
      in_relevant[i] = true;
      relevant->push_back(i);
    }
  }
  return absl::OkStatus();
}

}  // namespace

Grounder::Grounder(const Lexicon* lexicon, const ParamsByVariant& params, GrounderOptions options)
    : lexicon_(lexicon), params_(params), options_(options) {}

ObjectDescription Grounder::Describe(const AnnotatedPhrase& phrase, bool* memoized) const {
  std::optional<ObjectDescription> hit = memo_->Find(phrase);
  *memoized = hit.has_value();
  if (hit) return *std::move(hit);
  ObjectDescription d = DescribeObject(phrase, *lexicon_);
  memo_->Put(phrase, d);
  return d;
}

// f(A, c_i) of every caption, unit caption vectors for f(c_i, c_1), and the
// region indices best first.
struct Ranking {
  std::vector<std::vector<float>> vecs;
  std::vector<float> sim;
  std::vector<bool> usable;  // False for an empty caption.
  std::vector<int> order;
};

namespace {

// Everything Ground checks before it reads a caption. `dim` gets the vector size.
absl::Status ValidateInputs(const AnnotatedPhrase& argument, absl::Span<const Region> regions,
                            Variant variant, size_t max_regions) {
  if (regions.size() > max_regions) {
    return absl::InvalidArgumentError(
        absl::StrCat("regions: ", regions.size(), " regions exceeds the limit of ", max_regions));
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
  if (variant != Variant::kMeteor && !regions.empty() && dim == 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        "argument.class_vectors: variant ", VariantName(variant), " needs class vectors"));
  }
  return absl::OkStatus();
}

Ranking Rank(const AnnotatedPhrase& argument, const ObjectTerm& arg_object,
             absl::Span<const Region> regions, const GroundingParams& p, Variant variant,
             const Lexicon& lexicon) {
  const size_t n = regions.size();
  Ranking r;
  r.vecs.resize(n);
  r.sim.assign(n, 0.0f);
  r.usable.assign(n, true);
  const bool vector_variant = variant != Variant::kMeteor;
  std::array<float, common::kNumSemanticClasses> weights = p.weights;
  if (variant == Variant::kAvg) weights.fill(1.0f);
  std::vector<float> arg_vec;
  if (vector_variant) {
    arg_vec = SwiVector(argument, weights);
    Normalise(&arg_vec);
  }
  for (size_t i = 0; i < n; ++i) {
    const AnnotatedPhrase& cap = regions[i].caption;
    if (cap.text.empty() && cap.tokens.empty()) {
      r.usable[i] = false;
      continue;
    }
    if (vector_variant) {
      r.vecs[i] = CaptionVector(cap, argument, arg_object, weights, lexicon);
      Normalise(&r.vecs[i]);
      r.sim[i] = Dot(arg_vec, r.vecs[i]);
    } else {
      r.sim[i] = MeteorScore(argument, cap, lexicon);
    }
  }
  r.order.resize(n);
  std::iota(r.order.begin(), r.order.end(), 0);
  std::stable_sort(r.order.begin(), r.order.end(),
                   [&](int a, int b) { return r.sim[a] > r.sim[b]; });
  return r;
}

}  // namespace

absl::StatusOr<std::vector<int>> Grounder::SelectRelevant(
    absl::Span<const Region> regions, const Ranking& ranking, const ObjectTerm& arg_object,
    const GroundingParams& p, Variant variant, const common::Stop& stop,
    std::vector<ObjectDescription>* described, GroundResult* result) const {
  std::vector<int> relevant;
  for (size_t k = 0; k < ranking.order.size(); ++k) {
    if (k % kRegionsPerStopCheck == 0) TTR_RETURN_IF_ERROR(stop.Check());
    const int i = ranking.order[k];
    if (!ranking.usable[i]) {
      result->trace.push_back({i, "pruned", -1, 0, 0, 0, "empty caption"});
      continue;
    }
    // ttr keeps every caption that names the argument's object, however low its
    // f(A, c): an unknown word ("placemat") has no vector to be similar with.
    bool names = false;
    if (ranking.sim[i] <= p.alpha && variant == Variant::kTtr) {
      bool memoized = false;
      (*described)[i] = Describe(regions[i].caption, &memoized);
      names = NamesObject(arg_object, (*described)[i].object, *lexicon_);
    }
    if (ranking.sim[i] > p.alpha || names) {
      relevant.push_back(i);
    } else {
      result->trace.push_back({i, "pruned", -1, ranking.sim[i], 0, 0, PrunedNote(ranking.sim[i], p.alpha)});
    }
  }
  for (size_t k = 0; k < relevant.size(); ++k) {
    if (k % kRegionsPerStopCheck == 0) TTR_RETURN_IF_ERROR(stop.Check());
    const int i = relevant[k];
    bool memoized = false;
    (*described)[i] = Describe(regions[i].caption, &memoized);
    ++(memoized ? result->descriptions_memoized : result->descriptions_computed);
  }
  return relevant;
}

absl::StatusOr<GroundResult> Grounder::Ground(const AnnotatedPhrase& given_argument,
                                              absl::Span<const Region> regions, Variant variant,
                                              const GroundingParams* override_params,
                                              const common::Stop& stop) const {
  const AnnotatedPhrase argument = ArgumentForGrounding(given_argument);
  const GroundingParams& p = override_params ? *override_params : params(variant);
  ObjectDescription arg_description = DescribeObject(argument, *lexicon_);
  if (arg_description.object.empty()) arg_description.object = ArgumentObject(argument);
  const ObjectTerm& arg_object = arg_description.object;
  if (regions.size() <= options_.max_regions && arg_object.empty()) {
    return absl::InvalidArgumentError(absl::StrCat("argument: '", argument.text,
                                                   "' names no object (no object or noun token)"));
  }
  TTR_RETURN_IF_ERROR(ValidateInputs(argument, regions, variant, options_.max_regions));

  GroundResult result;
  result.variant = variant;
  TTR_RETURN_IF_ERROR(stop.Check());
  const Ranking ranking = Rank(argument, arg_object, regions, p, variant, *lexicon_);
  std::vector<ObjectDescription> described(regions.size());
  TTR_ASSIGN_OR_RETURN(std::vector<int> relevant,
                       SelectRelevant(regions, ranking, arg_object, p, variant, stop, &described,
                                      &result));
  std::vector<int> matching;
  if (variant == Variant::kTtr) {
    TTR_RETURN_IF_ERROR(AddMentions(regions, ranking.order, ranking.usable, arg_object, *lexicon_,
                                    stop, &described, &relevant));
    TTR_ASSIGN_OR_RETURN(ObjectsResult objects,
                         IdentifyObjects(regions, relevant, described, ranking.sim, arg_object, p,
                                         *lexicon_, &result.trace, stop));
    result.candidates = std::move(objects.candidates);
    matching = std::move(objects.matching);
  } else {
    TTR_RETURN_IF_ERROR(stop.Check());
    result.candidates = SuppressRedundancy(regions, relevant, described, ranking.sim, ranking.vecs,
                                           p, /*suppress=*/variant == Variant::kTtrPaper,
                                           *lexicon_, &result.trace);
    for (size_t i = 0; i < result.candidates.size(); ++i) {
      Candidate& c = result.candidates[i];
      c.matches_argument = NamesObject(arg_object, described[c.region_indices[0]].object, *lexicon_);
      if (c.matches_argument) matching.push_back(static_cast<int>(i));
    }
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
