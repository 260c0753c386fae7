// gRPC adapter for ttr.v1.LanguageService over language::Analyzer: validates
// each request (INVALID_ARGUMENT naming the field and the limit), converts,
// calls the analyzer and converts back. Thread-safe (the analyzer is).
#ifndef TTR_SERVICES_LANGUAGE_LANGUAGE_SERVICE_H_
#define TTR_SERVICES_LANGUAGE_LANGUAGE_SERVICE_H_

#include <memory>

#include "services/language/analyzer.h"
#include "common/arena_allocator.h"
#include "common/metrics.h"
#include "ttr/v1/language.grpc.pb.h"

namespace language {

class LanguageServiceImpl final : public ttr::v1::LanguageService::CallbackService {
 public:
  // `weights`: the served SWI class weights (Encode requests may override them).
  // `metrics` (not owned, may be null) counts ttr_cache_lookups_total{cache="annotation"}.
  LanguageServiceImpl(std::unique_ptr<Analyzer> analyzer, ClassWeights weights,
                      common::MetricRegistry* metrics = nullptr);

  grpc::ServerUnaryReactor* ParseInstruction(grpc::CallbackServerContext* context,
                                             const ttr::v1::ParseInstructionRequest* request,
                                             ttr::v1::ParseInstructionResponse* response) override;
  grpc::ServerUnaryReactor* Annotate(grpc::CallbackServerContext* context,
                                     const ttr::v1::AnnotateRequest* request,
                                     ttr::v1::AnnotateResponse* response) override;
  grpc::ServerUnaryReactor* Encode(grpc::CallbackServerContext* context,
                                   const ttr::v1::EncodeRequest* request,
                                   ttr::v1::EncodeResponse* response) override;

  const Analyzer& analyzer() const { return *analyzer_; }

 private:
  // Each call's request and response live on one arena (common/arena_allocator.h).
  common::ArenaMessageAllocator<ttr::v1::ParseInstructionRequest, ttr::v1::ParseInstructionResponse> parse_instruction_allocator_;
  common::ArenaMessageAllocator<ttr::v1::AnnotateRequest, ttr::v1::AnnotateResponse> annotate_allocator_;
  common::ArenaMessageAllocator<ttr::v1::EncodeRequest, ttr::v1::EncodeResponse> encode_allocator_;
  std::unique_ptr<Analyzer> analyzer_;
  ClassWeights weights_;
  common::CacheCounters annotation_cache_;  // The analyzer's text -> annotation cache.
};

}  // namespace language

#endif  // TTR_SERVICES_LANGUAGE_LANGUAGE_SERVICE_H_
