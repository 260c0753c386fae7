// gRPC adapter for ttr.v1.GroundingService. Validates requests; the grounding
// algorithm is not built yet, so valid requests get UNIMPLEMENTED. Thread-safe.
#ifndef TTR_SERVICES_GROUNDING_GROUNDING_SERVICE_H_
#define TTR_SERVICES_GROUNDING_GROUNDING_SERVICE_H_

#include "ttr/v1/grounding.grpc.pb.h"

namespace grounding {

class GroundingServiceImpl final : public ttr::v1::GroundingService::CallbackService {
 public:
  grpc::ServerUnaryReactor* Ground(grpc::CallbackServerContext* context,
                                   const ttr::v1::GroundRequest* request,
                                   ttr::v1::GroundResponse* response) override;
};

}  // namespace grounding

#endif  // TTR_SERVICES_GROUNDING_GROUNDING_SERVICE_H_
