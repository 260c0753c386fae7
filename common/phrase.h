// Domain types for analysed text, shared by language (produces them), grounding
// and dialogue (consume them). Plain structs, no generated code; conversion to
// and from ttr.v1 protos is in common/phrase_proto.h.
#ifndef TTR_COMMON_PHRASE_H_
#define TTR_COMMON_PHRASE_H_

#include <array>
#include <string>
#include <vector>

namespace common {

enum class SemanticClass { kObject = 0, kAttribute = 1, kSpatialLandmark = 2, kOther = 3 };
inline constexpr int kNumSemanticClasses = 4;

// "object", "attribute", "spatial_landmark", "other" (the dataset spelling).
const char* SemanticClassName(SemanticClass c);
// Parses the dataset spelling; false when unknown.
bool ParseSemanticClass(const std::string& name, SemanticClass* out);

enum class AttributeKind { kUnspecified, kColour, kMaterial, kSize, kPattern, kShape, kState, kType };
const char* AttributeKindName(AttributeKind k);  // "colour", "material", ...

struct Token {
  std::string text;   // Lowercased surface form.
  std::string lemma;  // WordNet base form (text when WordNet has none).
  std::string pos;    // "n", "v", "a", "r" or "x".
  SemanticClass semantic_class = SemanticClass::kOther;
  float confidence = 0;  // CRF marginal of the label.
};

struct Attribute {
  std::string text;  // "red", "red and white", "plastic".
  AttributeKind kind = AttributeKind::kUnspecified;
  bool operator==(const Attribute& o) const { return text == o.text && kind == o.kind; }
};

struct AnnotatedPhrase {
  std::string text;
  std::vector<Token> tokens;
  std::string object_head;             // Lemma of the object head; "" when none.
  std::vector<Attribute> attributes;   // In phrase order.
  std::string landmark;                // Lemma of the spatial landmark; "" when none.
  // Sum of the word vectors of the tokens of each class, indexed by SemanticClass;
  // empty vectors when not computed. SWI(lambda) = sum_c lambda_c * class_vectors[c].
  std::array<std::vector<float>, kNumSemanticClasses> class_vectors;
};

}  // namespace common

#endif  // TTR_COMMON_PHRASE_H_
