// gRPC adapter for ttr.v1.LanguageService over language::Analyzer: validates
// each request (INVALID_ARGUMENT naming the field and the limit), converts,
// calls the analyzer and converts back. Annotate is bounded (AnnotateLimits):
// large batches run on their own small pool, never on gRPC's callback threads,
// and every batch stops once its caller's deadline passes or it is cancelled.
// The same handlers serve an RPC and a direct in-process call (ttr-stack's
// session). Thread-safe (the analyzer is).
#ifndef TTR_SERVICES_LANGUAGE_LANGUAGE_SERVICE_H_
#define TTR_SERVICES_LANGUAGE_LANGUAGE_SERVICE_H_

#include <atomic>
#include <memory>

#include "services/language/analyzer.h"
#include "common/arena_allocator.h"
#include "common/metrics.h"
#include "common/stop.h"
#include "common/worker_pool.h"
#include "ttr/v1/language.grpc.pb.h"

namespace language {

// How much Annotate work may run at once, with the defaults.
struct AnnotateLimits {
  // Batches of more than this many phrases are large: they run on the large-batch
  // pool. Smaller ones run at once on the calling thread. Default 32.
  int inline_phrases = 32;
  // Threads that run large batches (each batch on one thread). Default 2.
  int large_batch_threads = 2;
  // Niceness added to those threads, so small calls win the CPU. Default 5.
  int large_batch_nice = 5;
  // Large batches waiting for a thread; past this, RESOURCE_EXHAUSTED "busy ...
  // retry after N ms" (trailer retry-after-ms). Default 32.
  int max_queued_large_batches = 32;
  // Suggested wait in that answer. Default 200 ms.
  int retry_after_ms = 200;
};

class LanguageServiceImpl final : public ttr::v1::LanguageService::CallbackService {
 public:
  // `weights`: the served SWI class weights (Encode requests may override them).
  // `metrics` (not owned, may be null) counts ttr_cache_lookups_total{cache="annotation"}.
  // `large_batch_pool` (not owned; a test seam) runs the large batches instead of
  // a pool of limits.large_batch_threads threads the service starts.
  LanguageServiceImpl(std::unique_ptr<Analyzer> analyzer, ClassWeights weights,
                      common::MetricRegistry* metrics = nullptr,
                      const AnnotateLimits& limits = AnnotateLimits(),
                      common::WorkerPool* large_batch_pool = nullptr);
  ~LanguageServiceImpl() override;

  grpc::ServerUnaryReactor* ParseInstruction(grpc::CallbackServerContext* context,
                                             const ttr::v1::ParseInstructionRequest* request,
                                             ttr::v1::ParseInstructionResponse* response) override;
  grpc::ServerUnaryReactor* Annotate(grpc::CallbackServerContext* context,
                                     const ttr::v1::AnnotateRequest* request,
                                     ttr::v1::AnnotateResponse* response) override;
  grpc::ServerUnaryReactor* Encode(grpc::CallbackServerContext* context,
                                   const ttr::v1::EncodeRequest* request,
                                   ttr::v1::EncodeResponse* response) override;

  // The calls as the RPCs have them, for a direct in-process caller too:
  // ParseInstruction and small Annotate batches run at once on the calling
  // thread, large batches on the large-batch pool. `request` and `response`
  // must live until `done` ran.
  void ParseInstruction(common::Stop stop, const ttr::v1::ParseInstructionRequest& request,
                        ttr::v1::ParseInstructionResponse* response, common::UnaryDone done);
  void Annotate(common::Stop stop, const ttr::v1::AnnotateRequest& request,
                ttr::v1::AnnotateResponse* response, common::UnaryDone done);

  const Analyzer& analyzer() const { return *analyzer_; }
  // Annotate calls stopped early because the caller's deadline passed or it cancelled.
  int64_t annotates_abandoned() const { return annotates_abandoned_.load(); }
  // Large Annotate batches refused because the large-batch queue was full.
  int64_t annotates_refused() const { return annotates_refused_.load(); }

 private:
  // Each call's request and response live on one arena (common/arena_allocator.h).
  common::ArenaMessageAllocator<ttr::v1::ParseInstructionRequest, ttr::v1::ParseInstructionResponse> parse_instruction_allocator_;
  common::ArenaMessageAllocator<ttr::v1::AnnotateRequest, ttr::v1::AnnotateResponse> annotate_allocator_;
  common::ArenaMessageAllocator<ttr::v1::EncodeRequest, ttr::v1::EncodeResponse> encode_allocator_;
  // Annotates every phrase of `request` into `response`, checking `stop` (the
  // caller's deadline and cancellation) every few phrases.
  // A large batch is shared out in chunks with the large-batch pool's free threads.
  absl::Status AnnotateAll(const common::Stop& stop, const ttr::v1::AnnotateRequest& request,
                           ttr::v1::AnnotateResponse* response);
  // Annotates phrases [begin, end) into the response's phrases already added.
  absl::Status AnnotateRange(const common::Stop& stop, const ttr::v1::AnnotateRequest& request,
                             int begin, int end, ttr::v1::AnnotateResponse* response);
  absl::Status ParseNow(const ttr::v1::ParseInstructionRequest& request,
                        ttr::v1::ParseInstructionResponse* response);

  std::unique_ptr<Analyzer> analyzer_;
  ClassWeights weights_;
  common::CacheCounters annotation_cache_;  // The analyzer's text -> annotation cache.
  const AnnotateLimits limits_;
  std::atomic<int64_t> annotates_abandoned_{0};
  std::atomic<int64_t> annotates_refused_{0};
  std::unique_ptr<common::WorkerPool> own_pool_;  // Last: joined first.
  common::WorkerPool* large_batches_;
};

}  // namespace language

#endif  // TTR_SERVICES_LANGUAGE_LANGUAGE_SERVICE_H_
