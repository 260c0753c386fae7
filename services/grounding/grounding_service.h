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
#include "common/worker_pool.h"
#include "ttr/v1/grounding.grpc.pb.h"

namespace grounding {

// Checks a request before conversion; INVALID_ARGUMENT naming the field and limit.
absl::Status ValidateGroundRequest(const ttr::v1::GroundRequest& request, size_t max_regions);

// Where Ground runs. gRPC has as many callback threads as cores (2 here), and a
// Ground of thousands of regions takes a core for up to a second: run inline,
// two of them stall every other call of the process (in ttr-stack, every small
// turn's parse, Annotate and Ask) for that long. Large ones run on their own
// thread, which also bounds their share of the CPU.
struct GroundLimits {
  // Requests of more than this many regions are large. Default 256.
  int inline_regions = 256;
  // Threads that run large requests. Default 1.
  int large_threads = 1;
  // Niceness added to those threads, so small calls win the CPU. Default 5.
  int large_nice = 5;
  // Large requests waiting for a thread; past this, RESOURCE_EXHAUSTED "Ground:
  // busy ... retry after N ms" (trailer retry-after-ms). Default 32.
  int max_queued_large = 32;
  // Suggested wait in that answer. Default 200 ms.
  int retry_after_ms = 200;
};

class GroundingServiceImpl final : public ttr::v1::GroundingService::CallbackService {
 public:
  // `lexicon` is owned and used by the grounder for every call. `metrics` (not
  // owned, may be null) counts ttr_cache_lookups_total{cache="description"}.
  GroundingServiceImpl(std::unique_ptr<Lexicon> lexicon, const ParamsByVariant& params,
                       GrounderOptions options = {}, common::MetricRegistry* metrics = nullptr,
                       GroundLimits limits = {});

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
  GroundLimits limits_;
  common::WorkerPool large_pool_;
  // Validates, grounds and fills `response`.
  absl::Status GroundNow(grpc::CallbackServerContext* context, const ttr::v1::GroundRequest& request,
                         ttr::v1::GroundResponse* response);
};

}  // namespace grounding

#endif  // TTR_SERVICES_GROUNDING_GROUNDING_SERVICE_H_
