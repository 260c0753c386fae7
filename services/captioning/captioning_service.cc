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

absl::Status CaptioningServiceImpl::Caption(const ttr::v1::CaptionRequest& request,
                                           ttr::v1::CaptionResponse* response) {
  if (absl::Status s = common::ValidateScene("scene", request.scene()); !s.ok()) return s;
  absl::StatusOr<int> max_regions = captioner_.EffectiveMaxRegions(request.max_regions());
  if (!max_regions.ok()) return max_regions.status();
  if (request.scene().has_image()) {
    absl::StatusOr<CaptionResult> result =
        captioner_.CaptionImage("scene.image", request.scene().image(), *max_regions);
    if (!result.ok()) return result.status();
    ToProto(*result, response);
    response->set_captioner(captioner_.Name());
    return absl::OkStatus();
  }
  const auto& regions = request.scene().regions().regions();
  const int keep = request.max_regions() > 0 ? std::min(request.max_regions(), regions.size())
                                             : regions.size();
  for (int i = 0; i < keep; ++i) *response->add_regions() = regions[i];
  *response->mutable_image_size() = request.scene().image_size();
  response->set_captioner("passthrough");
  return absl::OkStatus();
}

grpc::ServerUnaryReactor* CaptioningServiceImpl::Caption(grpc::CallbackServerContext* context,
                                                         const ttr::v1::CaptionRequest* request,
                                                         ttr::v1::CaptionResponse* response) {
  return common::FinishUnary(context, Caption(*request, response));
}

}  // namespace captioning
