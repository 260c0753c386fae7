#include "common/phrase.h"

namespace common {

const char* SemanticClassName(SemanticClass c) {
  switch (c) {
    case SemanticClass::kObject: return "object";
    case SemanticClass::kAttribute: return "attribute";
    case SemanticClass::kSpatialLandmark: return "spatial_landmark";
    case SemanticClass::kOther: return "other";
  }
  return "other";
}

bool ParseSemanticClass(const std::string& name, SemanticClass* out) {
  for (int i = 0; i < kNumSemanticClasses; ++i) {
    if (name == SemanticClassName(static_cast<SemanticClass>(i))) {
      *out = static_cast<SemanticClass>(i);
      return true;
    }
  }
  return false;
}

const char* AttributeKindName(AttributeKind k) {
  switch (k) {
    case AttributeKind::kUnspecified: return "unspecified";
    case AttributeKind::kColour: return "colour";
    case AttributeKind::kMaterial: return "material";
    case AttributeKind::kSize: return "size";
    case AttributeKind::kPattern: return "pattern";
    case AttributeKind::kShape: return "shape";
    case AttributeKind::kState: return "state";
    case AttributeKind::kType: return "type";
  }
  return "unspecified";
}

}  // namespace common
