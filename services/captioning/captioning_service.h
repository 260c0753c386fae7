// gRPC adapter for ttr.v1.CaptioningService. Validates the request; an image goes to
// the Captioner (decode, detect, attributes, dense captions); pre-computed regions are
// validated and passed through (truncated to max_regions when it is set). Thread-safe.
#ifndef TTR_SERVICES_CAPTIONING_CAPTIONING_SERVICE_H_
#define TTR_SERVICES_CAPTIONING_CAPTIONING_SERVICE_H_

#include <memory>
#include <string>

#include "services/captioning/captioner.h"
#include "services/captioning/detector.h"
#include "common/arena_allocator.h"
#include "ttr/v1/captioning.grpc.pb.h"

namespace captioning {

class CaptioningServiceImpl final : public ttr::v1::CaptioningService::CallbackService {
 public:
  // `detector` may be null (model missing): image requests then get FAILED_PRECONDITION
  // with `detector_error`, region pass-through keeps working.
  CaptioningServiceImpl(std::unique_ptr<Detector> detector, CaptionerOptions options,
                        std::string detector_error = "");

  grpc::ServerUnaryReactor* Caption(grpc::CallbackServerContext* context,
                                    const ttr::v1::CaptionRequest* request,
                                    ttr::v1::CaptionResponse* response) override;
  // The call as the RPC has it, on the calling thread, for a direct in-process
  // caller too (ttr-stack's session).
  absl::Status Caption(const ttr::v1::CaptionRequest& request, ttr::v1::CaptionResponse* response);

 private:
  // Each call's request and response live on one arena (common/arena_allocator.h).
  common::ArenaMessageAllocator<ttr::v1::CaptionRequest, ttr::v1::CaptionResponse> caption_allocator_;
  std::unique_ptr<Detector> detector_;
  Captioner captioner_;
};

}  // namespace captioning

#endif  // TTR_SERVICES_CAPTIONING_CAPTIONING_SERVICE_H_
