// gRPC adapter for ttr.v1.GroundingService: validates a GroundRequest (sizes,
// UTF-8, boxes, scores, variant), converts it to domain types, gives phrases
// sent without class vectors those of its word vectors (the language
// service's table, so the same sums Annotate with_vectors makes), runs the
// Grounder and converts the result. The same handler serves an RPC and a
// direct in-process call (ttr-stack's session). Thread-safe (the Grounder is const).
#ifndef TTR_SERVICES_GROUNDING_GROUNDING_SERVICE_H_
#define TTR_SERVICES_GROUNDING_GROUNDING_SERVICE_H_

#include <memory>

#include "absl/status/status.h"
#include "services/grounding/grounder.h"
#include "services/grounding/lexicon.h"
#include "services/language/embeddings.h"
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
  // `vectors` (may be null: requests must then carry class vectors) gives the
  // class vectors of phrases sent without them.
  GroundingServiceImpl(std::unique_ptr<Lexicon> lexicon, const ParamsByVariant& params,
                       GrounderOptions options = {}, common::MetricRegistry* metrics = nullptr,
                       GroundLimits limits = {},
                       std::shared_ptr<const language::Embeddings> vectors = nullptr);

  grpc::ServerUnaryReactor* Ground(grpc::CallbackServerContext* context,
                                   const ttr::v1::GroundRequest* request,
                                   ttr::v1::GroundResponse* response) override;
  // The call as an RPC has it, for a direct in-process caller too: a request of
  // more than limits.inline_regions regions runs on the large-work thread,
  // others at once on the calling thread. `request` and `response` must live
  // until `done` ran.
  void Ground(common::Stop stop, const ttr::v1::GroundRequest& request,
              ttr::v1::GroundResponse* response, common::UnaryDone done);

 private:
  // Each call's request and response live on one arena (common/arena_allocator.h).
  common::ArenaMessageAllocator<ttr::v1::GroundRequest, ttr::v1::GroundResponse> ground_allocator_;
  std::unique_ptr<Lexicon> lexicon_;
  GrounderOptions options_;
  Grounder grounder_;
  common::CacheCounters description_cache_;
  GroundLimits limits_;
  std::shared_ptr<const language::Embeddings> vectors_;
  common::WorkerPool large_pool_;
  // Validates, grounds and fills `response`.
  absl::Status GroundNow(const common::Stop& stop, const ttr::v1::GroundRequest& request,
                         ttr::v1::GroundResponse* response);
};

}  // namespace grounding

#endif  // TTR_SERVICES_GROUNDING_GROUNDING_SERVICE_H_
