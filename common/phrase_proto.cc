#include "common/phrase_proto.h"

namespace common {

ttr::v1::SemanticClass ToProto(SemanticClass c) {
  switch (c) {
    case SemanticClass::kObject: return ttr::v1::SEMANTIC_CLASS_OBJECT;
    case SemanticClass::kAttribute: return ttr::v1::SEMANTIC_CLASS_ATTRIBUTE;
    case SemanticClass::kSpatialLandmark: return ttr::v1::SEMANTIC_CLASS_SPATIAL_LANDMARK;
    case SemanticClass::kOther: return ttr::v1::SEMANTIC_CLASS_OTHER;
  }
  return ttr::v1::SEMANTIC_CLASS_OTHER;
}

SemanticClass FromProto(ttr::v1::SemanticClass c) {
  switch (c) {
    case ttr::v1::SEMANTIC_CLASS_OBJECT: return SemanticClass::kObject;
    case ttr::v1::SEMANTIC_CLASS_ATTRIBUTE: return SemanticClass::kAttribute;
    case ttr::v1::SEMANTIC_CLASS_SPATIAL_LANDMARK: return SemanticClass::kSpatialLandmark;
    default: return SemanticClass::kOther;
  }
}

ttr::v1::AttributeKind ToProto(AttributeKind k) {
  return static_cast<ttr::v1::AttributeKind>(static_cast<int>(k));
}

AttributeKind FromProto(ttr::v1::AttributeKind k) {
  int v = static_cast<int>(k);
  if (v < 0 || v > static_cast<int>(AttributeKind::kType)) return AttributeKind::kUnspecified;
  return static_cast<AttributeKind>(v);
}

void ToProto(const AnnotatedPhrase& phrase, ttr::v1::AnnotatedPhrase* out) {
  out->set_text(phrase.text);
  for (const Token& t : phrase.tokens) {
    ttr::v1::Token* p = out->add_tokens();
    p->set_text(t.text);
    p->set_lemma(t.lemma);
    p->set_pos(t.pos);
    p->set_semantic_class(ToProto(t.semantic_class));
    p->set_confidence(t.confidence);
  }
  out->set_object_head(phrase.object_head);
  for (const Attribute& a : phrase.attributes) {
    ttr::v1::Attribute* p = out->add_attributes();
    p->set_text(a.text);
    p->set_kind(ToProto(a.kind));
  }
  out->set_landmark(phrase.landmark);
  for (int c = 0; c < kNumSemanticClasses; ++c) {
    if (phrase.class_vectors[c].empty()) continue;
    ttr::v1::ClassVector* v = out->add_class_vectors();
    v->set_semantic_class(ToProto(static_cast<SemanticClass>(c)));
    v->mutable_values()->Assign(phrase.class_vectors[c].begin(), phrase.class_vectors[c].end());
  }
}

AnnotatedPhrase FromProto(const ttr::v1::AnnotatedPhrase& proto) {
  AnnotatedPhrase phrase;
  phrase.text = proto.text();
  phrase.tokens.reserve(proto.tokens_size());
  phrase.attributes.reserve(proto.attributes_size());
  for (const ttr::v1::Token& p : proto.tokens()) {
    phrase.tokens.push_back(
        {p.text(), p.lemma(), p.pos(), FromProto(p.semantic_class()), p.confidence()});
  }
  phrase.object_head = proto.object_head();
  for (const ttr::v1::Attribute& a : proto.attributes()) {
    phrase.attributes.push_back({a.text(), FromProto(a.kind())});
  }
  phrase.landmark = proto.landmark();
  for (const ttr::v1::ClassVector& v : proto.class_vectors()) {
    phrase.class_vectors[static_cast<int>(FromProto(v.semantic_class()))].assign(
        v.values().begin(), v.values().end());
  }
  return phrase;
}

}  // namespace common
