// The grounding algorithm of DESIGN.md section 3: rank the scene's captions by
// f(A, c), prune by alpha (ttr keeps every caption naming the argument's
// object), make one candidate per physical object (ttr: object identity,
// identity.h; ttr-paper: the paper's suppression, IoU > beta and f(c_i, c_1) >
// alpha), then decide the ambiguity state (state.h) from the candidates naming
// the argument's object. Entry point:
//
//   grounding::BuiltinLexicon lexicon;
//   grounding::Grounder grounder(&lexicon, grounding::ParamsByVariant{});
//   absl::StatusOr<GroundResult> r = grounder.Ground(argument, regions, Variant::kTtr);
//
// Thread-safe: Ground is const; its only state is a memo of caption descriptions
// (bounded, shared by copies). The Lexicon must outlive it.
#ifndef TTR_SERVICES_GROUNDING_GROUNDER_H_
#define TTR_SERVICES_GROUNDING_GROUNDER_H_

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "common/stop.h"
#include "services/grounding/describe.h"
#include "services/grounding/lexicon.h"
#include "services/grounding/phrase_memo.h"
#include "services/grounding/matching.h"
#include "services/grounding/state.h"
#include "services/grounding/types.h"

namespace grounding {

// Tuned parameters of every variant, indexed by Variant.
using ParamsByVariant = std::array<GroundingParams, kAllVariants.size()>;

// Regions a stage of Ground handles between two looks at its Stop.
inline constexpr size_t kRegionsPerStopCheck = 256;

struct GrounderOptions {
  size_t max_regions = 10000;  // More regions -> INVALID_ARGUMENT naming "regions".
};

struct Ranking;  // f(A, c) of each caption, best first (grounder.cc).

class Grounder {
 public:
  Grounder(const Lexicon* lexicon, const ParamsByVariant& params, GrounderOptions options = {});

  // Grounds `argument` in `regions` with `variant`. INVALID_ARGUMENT (naming the
  // field) for: more than max_regions regions, a non-finite or empty box, a
  // non-finite score, class vectors of mismatching size or with NaN/inf, an
  // argument naming no object. Zero regions -> NF. Empty captions are skipped
  // (traced). The `params` override the constructor's for this call when given.
  // `stop` is checked every kRegionsPerStopCheck regions inside each stage; when
  // it says stop, Ground returns its status (DEADLINE_EXCEEDED, CANCELLED).
  absl::StatusOr<GroundResult> Ground(const common::AnnotatedPhrase& argument,
                                      absl::Span<const Region> regions, Variant variant,
                                      const GroundingParams* params = nullptr,
                                      const common::Stop& stop = common::Stop::Never()) const;

  const GroundingParams& params(Variant v) const { return params_[static_cast<int>(v)]; }
  const Lexicon& lexicon() const { return *lexicon_; }

 private:
  // DescribeObject through a bounded memo of everything it reads of the phrase
  // (text, tokens, head, landmark, attributes): robots look at the same scenes
  // again and again, and describing a caption is string work.
  // `memoized` says whether the memo had it.
  ObjectDescription Describe(const common::AnnotatedPhrase& phrase, bool* memoized) const;
  // The regions kept after pruning, best first, with their descriptions.
  absl::StatusOr<std::vector<int>> SelectRelevant(absl::Span<const Region> regions,
                                                  const Ranking& ranking,
                                                  const ObjectTerm& arg_object,
                                                  const GroundingParams& p, Variant variant,
                                                  const common::Stop& stop,
                                                  std::vector<ObjectDescription>* described,
                                                  GroundResult* result) const;

  const Lexicon* lexicon_;
  ParamsByVariant params_;
  GrounderOptions options_;
  // ~ a few MB at most.
  std::shared_ptr<PhraseMemo<ObjectDescription>> memo_ =
      std::make_shared<PhraseMemo<ObjectDescription>>(16384);
};

// The trace note of a region pruned by alpha: "f=0.123 <= alpha=0.420", each
// number as printf's "%.3f" (one note per pruned region, so most of a scene:
// formatted by hand, snprintf costs several times more).
std::string PrunedNote(float f, float alpha);

}  // namespace grounding

#endif  // TTR_SERVICES_GROUNDING_GROUNDER_H_
