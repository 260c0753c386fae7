#include "services/grounding/types.h"

#include <algorithm>

namespace grounding {

const char* VariantName(Variant v) {
  switch (v) {
    case Variant::kMeteor: return "meteor";
    case Variant::kAvg: return "avg";
    case Variant::kSwi: return "swi";
    case Variant::kTtr: return "ttr";
    case Variant::kTtrPaper: return "ttr-paper";
  }
  return "ttr";
}

bool ParseVariant(const std::string& name, Variant* out) {
  if (name.empty()) {
    *out = Variant::kTtr;
    return true;
  }
  for (Variant v : kAllVariants) {
    if (name == VariantName(v)) {
      *out = v;
      return true;
    }
  }
  return false;
}

namespace {
constexpr std::array<AmbiguityState, 7> kStates = {
    AmbiguityState::kNQ,  AmbiguityState::kAA,  AmbiguityState::kIMA, AmbiguityState::kAM,
    AmbiguityState::kANF, AmbiguityState::kAOA, AmbiguityState::kNF};
}  // namespace

const char* StateName(AmbiguityState s) {
  switch (s) {
    case AmbiguityState::kNQ: return "NQ";
    case AmbiguityState::kAA: return "AA";
    case AmbiguityState::kIMA: return "IMA";
    case AmbiguityState::kAM: return "AM";
    case AmbiguityState::kANF: return "ANF";
    case AmbiguityState::kAOA: return "AOA";
    case AmbiguityState::kNF: return "NF";
  }
  return "NF";
}

bool ParseState(const std::string& name, AmbiguityState* out) {
  for (AmbiguityState s : kStates) {
    if (name == StateName(s)) {
      *out = s;
      return true;
    }
  }
  return false;
}

float Containment(const Box& a, const Box& b) {
  if (!(a.w > 0 && a.h > 0 && b.w > 0 && b.h > 0)) return 0;
  const float ix = std::max(0.0f, std::min(a.x + a.w, b.x + b.w) - std::max(a.x, b.x));
  const float iy = std::max(0.0f, std::min(a.y + a.h, b.y + b.h) - std::max(a.y, b.y));
  return ix * iy / std::min(a.w * a.h, b.w * b.h);
}

float IoU(const Box& a, const Box& b) {
  if (!(a.w > 0 && a.h > 0 && b.w > 0 && b.h > 0)) return 0;
  const float ix = std::max(0.0f, std::min(a.x + a.w, b.x + b.w) - std::max(a.x, b.x));
  const float iy = std::max(0.0f, std::min(a.y + a.h, b.y + b.h) - std::max(a.y, b.y));
  const float inter = ix * iy;
  const float uni = a.w * a.h + b.w * b.h - inter;
  return uni > 0 ? inter / uni : 0;
}

Box UnionBox(const Box& a, const Box& b) {
  const float x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
  const float x1 = std::max(a.x + a.w, b.x + b.w), y1 = std::max(a.y + a.h, b.y + b.h);
  return Box{x0, y0, x1 - x0, y1 - y0};
}

}  // namespace grounding
