// Conversions between captioning domain types and ttr.v1 protos (the only file of the
// service that knows both). Pure; thread-safe.
#ifndef TTR_SERVICES_CAPTIONING_PROTO_CONVERT_H_
#define TTR_SERVICES_CAPTIONING_PROTO_CONVERT_H_

#include "services/captioning/captioner.h"
#include "ttr/v1/captioning.pb.h"

namespace captioning {

// Fills regions and image_size of `response` (captioner name is the caller's).
void ToProto(const CaptionResult& result, ttr::v1::CaptionResponse* response);

void ToProto(const DenseRegion& region, ttr::v1::Region* proto);

}  // namespace captioning

#endif  // TTR_SERVICES_CAPTIONING_PROTO_CONVERT_H_
