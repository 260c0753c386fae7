#include "services/captioning/captioning_service.h"

#include <algorithm>
#include <utility>

#include "common/grpc_status.h"
#include "common/validation.h"
#include "services/captioning/proto_convert.h"

namespace captioning {

CaptioningServiceImpl::CaptioningServiceImpl(std::unique_ptr<Detector> detector,
                                             CaptionerOptions options,
                                             std::string detector_error)
    : detector_(std::move(detector)),
      captioner_(detector_.get(), std::move(options), std::move(detector_error)) {
  SetMessageAllocatorFor_Caption(&caption_allocator_);
}

grpc::ServerUnaryReactor* CaptioningServiceImpl::Caption(grpc::CallbackServerContext* context,
                                                         const ttr::v1::CaptionRequest* request,
                                                         ttr::v1::CaptionResponse* response) {
  if (absl::Status s = common::ValidateScene("scene", request->scene()); !s.ok()) {
    return common::FinishUnary(context, s);
  }
  absl::StatusOr<int> max_regions = captioner_.EffectiveMaxRegions(request->max_regions());
  if (!max_regions.ok()) return common::FinishUnary(context, max_regions.status());
  if (request->scene().has_image()) {
    absl::StatusOr<CaptionResult> result =
        captioner_.CaptionImage("scene.image", request->scene().image(), *max_regions);
    if (!result.ok()) return common::FinishUnary(context, result.status());
    ToProto(*result, response);
    response->set_captioner(captioner_.Name());
    return common::FinishUnary(context, grpc::Status::OK);
  }
  const auto& regions = request->scene().regions().regions();
  const int keep = request->max_regions() > 0 ? std::min(request->max_regions(), regions.size())
                                              : regions.size();
  for (int i = 0; i < keep; ++i) *response->add_regions() = regions[i];
  *response->mutable_image_size() = request->scene().image_size();
  response->set_captioner("passthrough");
  return common::FinishUnary(context, grpc::Status::OK);
}

}  // namespace captioning
