// gRPC adapter for ttr.v1.GroundingService: validates a GroundRequest (sizes,
// UTF-8, boxes, scores, variant), converts it to domain types, runs the
// Grounder and converts the result. Thread-safe (the Grounder is const).
#ifndef TTR_SERVICES_GROUNDING_GROUNDING_SERVICE_H_
#define TTR_SERVICES_GROUNDING_GROUNDING_SERVICE_H_

#include <memory>

#include "absl/status/status.h"
#include "services/grounding/grounder.h"
#include "services/grounding/lexicon.h"
#include "common/arena_allocator.h"
#include "common/metrics.h"
#include "ttr/v1/grounding.grpc.pb.h"

namespace grounding {

// Checks a request before conversion; INVALID_ARGUMENT naming the field and limit.
absl::Status ValidateGroundRequest(const ttr::v1::GroundRequest& request, size_t max_regions);

class GroundingServiceImpl final : public ttr::v1::GroundingService::CallbackService {
 public:
  // `lexicon` is owned and used by the grounder for every call. `metrics` (not
  // owned, may be null) counts ttr_cache_lookups_total{cache="description"}.
  GroundingServiceImpl(std::unique_ptr<Lexicon> lexicon, const ParamsByVariant& params,
                       GrounderOptions options = {}, common::MetricRegistry* metrics = nullptr);

  grpc::ServerUnaryReactor* Ground(grpc::CallbackServerContext* context,
                                   const ttr::v1::GroundRequest* request,
                                   ttr::v1::GroundResponse* response) override;

 private:
  // Each call's request and response live on one arena (common/arena_allocator.h).
  common::ArenaMessageAllocator<ttr::v1::GroundRequest, ttr::v1::GroundResponse> ground_allocator_;
  std::unique_ptr<Lexicon> lexicon_;
  GrounderOptions options_;
  Grounder grounder_;
  common::CacheCounters description_cache_;
};

}  // namespace grounding

#endif  // TTR_SERVICES_GROUNDING_GROUNDING_SERVICE_H_
