// Domain types of the grounding library: regions with their caption analysis,
// the tuned parameters, candidates and the readable trace. Plain structs with no
// generated code; services/grounding/proto_convert.h maps them to ttr.v1.
#ifndef TTR_SERVICES_GROUNDING_TYPES_H_
#define TTR_SERVICES_GROUNDING_TYPES_H_

#include <array>
#include <string>
#include <vector>

#include "common/phrase.h"

namespace grounding {

// DenseCap box: [x, y, w, h] in pixels, top-left origin.
struct Box {
  float x = 0, y = 0, w = 0, h = 0;
};

// One dense-caption region with the language analysis of its caption.
struct Region {
  Box box;
  float score = 0;                 // Captioner logit; unbounded, must be finite.
  common::AnnotatedPhrase caption;  // caption.text is the caption itself.
};

// The system variants of the paper's Table 6, same pipeline otherwise.
enum class Variant {
  kMeteor,  // METEOR alignment as f(A, c); no suppression.
  kAvg,     // Uniform-weight averaged embeddings; no suppression (DAN-like).
  kSwi,     // Semantic weight interpolation; no suppression.
  kTtr,       // SWI plus object identity: one candidate per physical object.
  kTtrPaper,  // SWI plus the paper's alpha/beta redundancy suppression.
};
inline constexpr std::array<Variant, 5> kAllVariants = {
    Variant::kMeteor, Variant::kAvg, Variant::kSwi, Variant::kTtr, Variant::kTtrPaper};
const char* VariantName(Variant v);  // "meteor", "avg", "swi", "ttr", "ttr-paper".
// Parses a variant name; "" means ttr. False when unknown.
bool ParseVariant(const std::string& name, Variant* out);

// Cutoffs and class weights of one variant (DESIGN.md section 3).
struct GroundingParams {
  float alpha = 0.5f;  // Similarity cutoff: keep captions with f(A, c) > alpha.
  float beta = 0.5f;   // IoU cutoff of redundancy suppression (ttr, ttr-paper).
  // ttr: two descriptions of one object whose boxes overlap by more than this
  // intersection-over-the-smaller-box are one physical object (when they name
  // the same object with compatible attributes).
  float containment = 0.5f;
  // ttr: an object described by one caption only, with a captioner score below
  // this, is not made a candidate (dense captioners hallucinate; a second
  // caption of the same object makes it real). DenseCap scores are logits, so 0
  // is "as likely as not"; captioners with scores in [0, 1] are never cut.
  float min_score = 0.0f;
  // SWI class weights lambda, indexed by common::SemanticClass
  // (object, attribute, spatial_landmark, other).
  std::array<float, common::kNumSemanticClasses> weights = {1.0f, 0.6f, 0.2f, 0.05f};
};

enum class AmbiguityState { kNQ, kAA, kIMA, kAM, kANF, kAOA, kNF };
const char* StateName(AmbiguityState s);  // "NQ", "AA", ...
bool ParseState(const std::string& name, AmbiguityState* out);

// One physical object the grounding decided is a candidate for the argument.
struct Candidate {
  Box box;                                   // Union of the merged regions' boxes.
  std::string caption;                       // Best region's caption (+ merged attributes).
  std::string object_head;                   // Object head lemma of the best region.
  std::vector<common::Attribute> attributes;  // Merged attribute set, no duplicates.
  float score = 0;                           // f(A, best region).
  std::vector<int> region_indices;           // Merged regions, best first.
  bool matches_argument = false;             // Its object names the argument's object.
  // Other names captions on the same box gave the object (the captioner was unsure
  // what it is: "cow" for a candidate named "horse"). Not on the wire: the dialogue
  // finds them from the scene regions (services/dialogue/question.cc).
  std::vector<std::string> other_heads;
};

// One step of the decision, for a developer reading why a state came out.
struct TraceEntry {
  int region_index = -1;
  std::string action;       // "pruned", "kept", "merged", "suppressed", "state".
  int into_candidate = -1;  // Candidate index when kept/merged/suppressed.
  float similarity = 0;     // f(A, c_i).
  float iou = 0;            // IoU with the candidate's best region (merged/suppressed).
  float pair_similarity = 0;  // f(c_i, c_1) (merged/suppressed).
  std::string note;
};

struct GroundResult {
  AmbiguityState state = AmbiguityState::kNF;
  std::vector<Candidate> candidates;  // Sorted by score, best first.
  int grounded_index = -1;            // Candidate grounded for NQ; -1 otherwise.
  std::vector<TraceEntry> trace;
  Variant variant = Variant::kTtr;
  // Candidate captions described from the grounder's memo / described afresh.
  int descriptions_memoized = 0;
  int descriptions_computed = 0;
};

// IoU of two boxes in [0, 1]; 0 when either has no area.
float IoU(const Box& a, const Box& b);
// Intersection over the smaller box's area in [0, 1]: 1 when one box lies inside
// the other; 0 when either has no area.
float Containment(const Box& a, const Box& b);
// Smallest box containing both.
Box UnionBox(const Box& a, const Box& b);

}  // namespace grounding

#endif  // TTR_SERVICES_GROUNDING_TYPES_H_
