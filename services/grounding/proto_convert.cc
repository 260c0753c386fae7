#include "services/grounding/proto_convert.h"

#include "common/phrase_proto.h"

namespace grounding {

Box FromProto(const ttr::v1::Box& box) { return Box{box.x(), box.y(), box.w(), box.h()}; }

void ToProto(const Box& box, ttr::v1::Box* out) {
  out->set_x(box.x);
  out->set_y(box.y);
  out->set_w(box.w);
  out->set_h(box.h);
}

std::vector<Region> RegionsFromProto(const ttr::v1::GroundRequest& request) {
  std::vector<Region> regions;
  regions.reserve(request.regions_size());
  for (const auto& r : request.regions()) {
    Region region;
    region.box = FromProto(r.region().box());
    region.score = r.region().score();
    region.caption = common::FromProto(r.caption());
    if (region.caption.text.empty()) region.caption.text = r.region().caption();
    regions.push_back(std::move(region));
  }
  return regions;
}

ttr::v1::AmbiguityState ToProto(AmbiguityState state) {
  switch (state) {
    case AmbiguityState::kNQ: return ttr::v1::AMBIGUITY_STATE_NQ;
    case AmbiguityState::kAA: return ttr::v1::AMBIGUITY_STATE_AA;
    case AmbiguityState::kIMA: return ttr::v1::AMBIGUITY_STATE_IMA;
    case AmbiguityState::kAM: return ttr::v1::AMBIGUITY_STATE_AM;
    case AmbiguityState::kANF: return ttr::v1::AMBIGUITY_STATE_ANF;
    case AmbiguityState::kAOA: return ttr::v1::AMBIGUITY_STATE_AOA;
    case AmbiguityState::kNF: return ttr::v1::AMBIGUITY_STATE_NF;
  }
  return ttr::v1::AMBIGUITY_STATE_UNSPECIFIED;
}

void ToProto(const Candidate& c, ttr::v1::Candidate* out) {
  ToProto(c.box, out->mutable_box());
  out->set_caption(c.caption);
  out->set_object_head(c.object_head);
  for (const auto& a : c.attributes) {
    auto* pa = out->add_attributes();
    pa->set_text(a.text);
    pa->set_kind(common::ToProto(a.kind));
  }
  out->set_score(c.score);
  for (int i : c.region_indices) out->add_region_indices(i);
  out->set_matches_argument(c.matches_argument);
}

void ToProto(const GroundResult& result, ttr::v1::GroundResponse* out) {
  out->set_state(ToProto(result.state));
  for (const auto& c : result.candidates) ToProto(c, out->add_candidates());
  out->set_grounded_index(result.grounded_index);
  for (const auto& t : result.trace) {
    auto* pt = out->add_trace();
    pt->set_region_index(t.region_index);
    pt->set_action(t.action);
    pt->set_into_candidate(t.into_candidate);
    pt->set_similarity(t.similarity);
    pt->set_iou(t.iou);
    pt->set_pair_similarity(t.pair_similarity);
    pt->set_note(t.note);
  }
  out->set_variant(VariantName(result.variant));
}

}  // namespace grounding
