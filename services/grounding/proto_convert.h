// Conversions between the grounding domain types and ttr.v1 grounding protos.
// The only file of the library that sees generated code. Pure functions.
#ifndef TTR_SERVICES_GROUNDING_PROTO_CONVERT_H_
#define TTR_SERVICES_GROUNDING_PROTO_CONVERT_H_

#include <vector>

#include "services/grounding/types.h"
#include "ttr/v1/grounding.pb.h"

namespace grounding {

Box FromProto(const ttr::v1::Box& box);
void ToProto(const Box& box, ttr::v1::Box* out);
// Regions of a request, in request order. The caption's text falls back to
// region.caption when the annotation carries no text.
std::vector<Region> RegionsFromProto(const ttr::v1::GroundRequest& request);
ttr::v1::AmbiguityState ToProto(AmbiguityState state);
void ToProto(const Candidate& candidate, ttr::v1::Candidate* out);
void ToProto(const GroundResult& result, ttr::v1::GroundResponse* out);

}  // namespace grounding

#endif  // TTR_SERVICES_GROUNDING_PROTO_CONVERT_H_
