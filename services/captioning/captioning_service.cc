#include "services/captioning/captioning_service.h"

#include "common/grpc_status.h"
#include "common/validation.h"

namespace captioning {

grpc::ServerUnaryReactor* CaptioningServiceImpl::Caption(grpc::CallbackServerContext* context,
                                                         const ttr::v1::CaptionRequest* request,
                                                         ttr::v1::CaptionResponse* response) {
  if (absl::Status s = common::ValidateScene("scene", request->scene()); !s.ok()) {
    return common::FinishUnary(context, s);
  }
  if (request->scene().has_image()) {
    return common::FinishUnary(
        context, absl::UnimplementedError(
                     "Caption: image input needs the detector-based captioner, which is not "
                     "built yet; send scene.regions instead"));
  }
  *response->mutable_regions() = request->scene().regions().regions();
  *response->mutable_image_size() = request->scene().image_size();
  response->set_captioner("passthrough");
  return common::FinishUnary(context, grpc::Status::OK);
}

}  // namespace captioning
