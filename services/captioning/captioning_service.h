// gRPC adapter for ttr.v1.CaptioningService. Validates requests and passes
// pre-computed regions through; image captioning is not built yet. Thread-safe.
#ifndef TTR_SERVICES_CAPTIONING_CAPTIONING_SERVICE_H_
#define TTR_SERVICES_CAPTIONING_CAPTIONING_SERVICE_H_

#include "ttr/v1/captioning.grpc.pb.h"

namespace captioning {

class CaptioningServiceImpl final : public ttr::v1::CaptioningService::CallbackService {
 public:
  grpc::ServerUnaryReactor* Caption(grpc::CallbackServerContext* context,
                                    const ttr::v1::CaptionRequest* request,
                                    ttr::v1::CaptionResponse* response) override;
};

}  // namespace captioning

#endif  // TTR_SERVICES_CAPTIONING_CAPTIONING_SERVICE_H_
