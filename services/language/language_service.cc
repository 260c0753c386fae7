#include "services/language/language_service.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <cmath>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/grpc_status.h"
#include "common/metrics.h"
#include "common/phrase_proto.h"
#include "common/validation.h"
#include "services/language/proto_convert.h"

namespace language {
namespace {

absl::Status ValidatePhrases(const google::protobuf::RepeatedPtrField<std::string>& phrases) {
  const common::Limits& limits = common::DefaultLimits();
  if (phrases.empty()) return absl::InvalidArgumentError("phrases: must not be empty");
  if (static_cast<size_t>(phrases.size()) > limits.max_phrases) {
    return absl::InvalidArgumentError(absl::StrCat(
        "phrases: ", phrases.size(), " phrases exceeds the limit of ", limits.max_phrases));
  }
  for (int i = 0; i < phrases.size(); ++i) {
    absl::Status s = common::ValidateText(absl::StrCat("phrases[", i, "]"), phrases[i],
                                          limits.max_text_bytes);
    if (!s.ok()) return s;
  }
  return absl::OkStatus();
}

// Analyzer errors name "text"; the RPC names the request field.
absl::Status Renamed(const absl::Status& s, const std::string& field) {
  std::string message(s.message());
  if (message.rfind("text", 0) == 0) message = field + message.substr(4);
  return absl::Status(s.code(), message);
}

absl::Status MergeWeights(const ttr::v1::EncodeRequest& request, ClassWeights* w) {
  if (!request.has_weights()) return absl::OkStatus();
  const ttr::v1::ClassWeights& o = request.weights();
  const std::pair<bool, float> given[] = {{o.has_object(), o.object()},
                                          {o.has_attribute(), o.attribute()},
                                          {o.has_spatial_landmark(), o.spatial_landmark()},
                                          {o.has_other(), o.other()}};
  for (int c = 0; c < common::kNumSemanticClasses; ++c) {
    if (!given[c].first) continue;
    if (!std::isfinite(given[c].second) || given[c].second < 0) {
      return absl::InvalidArgumentError(absl::StrCat(
          "weights.", common::SemanticClassName(static_cast<common::SemanticClass>(c)),
          ": must be a finite number >= 0"));
    }
    (*w)[c] = given[c].second;
  }
  return absl::OkStatus();
}

}  // namespace

LanguageServiceImpl::~LanguageServiceImpl() { own_pool_.reset(); }

LanguageServiceImpl::LanguageServiceImpl(std::unique_ptr<Analyzer> analyzer, ClassWeights weights,
                                         common::MetricRegistry* metrics,
                                         const AnnotateLimits& limits,
                                         common::WorkerPool* large_batch_pool)
    : analyzer_(std::move(analyzer)),
      weights_(weights),
      annotation_cache_("annotation", metrics),
      limits_(limits),
      own_pool_(large_batch_pool != nullptr
                    ? nullptr
                    : std::make_unique<common::WorkerPool>(limits.large_batch_threads,
                                                           limits.max_queued_large_batches,
                                                           limits.large_batch_nice)),
      large_batches_(large_batch_pool != nullptr ? large_batch_pool : own_pool_.get()) {
  SetMessageAllocatorFor_ParseInstruction(&parse_instruction_allocator_);
  SetMessageAllocatorFor_Annotate(&annotate_allocator_);
  SetMessageAllocatorFor_Encode(&encode_allocator_);
}

absl::Status LanguageServiceImpl::ParseNow(const ttr::v1::ParseInstructionRequest& request,
                                           ttr::v1::ParseInstructionResponse* response) {
  absl::Status s =
      common::ValidateText("text", request.text(), common::DefaultLimits().max_text_bytes);
  if (!s.ok()) return s;
  absl::StatusOr<ParsedInstruction> parsed = analyzer_->ParseInstruction(request.text());
  if (!parsed.ok()) return parsed.status();
  ToProto(*parsed, response->mutable_task());
  if (!request.describe_arguments()) return absl::OkStatus();
  const bool with_vectors = !request.describe_without_vectors();
  for (int i = 0; i < response->task().arguments_size(); ++i) {
    bool hit = false;
    absl::StatusOr<common::AnnotatedPhrase> d = analyzer_->Annotate(
        ArgumentDescription(response->task().arguments(i).text()), with_vectors, &hit);
    annotation_cache_.Record(hit);
    if (!d.ok()) {
      return Renamed(d.status(), absl::StrCat("task.arguments[", i, "] description"));
    }
    common::ToProto(*d, response->add_argument_descriptions());
  }
  return absl::OkStatus();
}

void LanguageServiceImpl::ParseInstruction(common::Stop /*stop*/,
                                           const ttr::v1::ParseInstructionRequest& request,
                                           ttr::v1::ParseInstructionResponse* response,
                                           common::UnaryDone done) {
  done(ParseNow(request, response));
}

grpc::ServerUnaryReactor* LanguageServiceImpl::ParseInstruction(
    grpc::CallbackServerContext* context, const ttr::v1::ParseInstructionRequest* request,
    ttr::v1::ParseInstructionResponse* response) {
  return common::FinishUnary(context, ParseNow(*request, response));
}

// Phrases annotated between two looks at the caller's deadline and cancellation.
constexpr int kPhrasesPerCheck = 16;

// Phrases a large batch hands out at a time to the threads sharing it.
constexpr int kPhrasesPerChunk = 16;

absl::Status LanguageServiceImpl::AnnotateRange(const common::Stop& stop,
                                                const ttr::v1::AnnotateRequest& request, int begin,
                                                int end, ttr::v1::AnnotateResponse* response) {
  for (int i = begin; i < end; ++i) {
    if ((i - begin) % kPhrasesPerCheck == 0) {
      if (absl::Status s = stop.Check(); !s.ok()) {
        return absl::Status(s.code(), absl::StrCat(s.message(), "; stopped after ", i, " of ",
                                                   request.phrases_size(), " phrases"));
      }
    }
    bool hit = false;
    absl::StatusOr<common::AnnotatedPhrase> p =
        analyzer_->Annotate(request.phrases(i), request.with_vectors(), &hit);
    annotation_cache_.Record(hit);
    if (!p.ok()) return Renamed(p.status(), absl::StrCat("phrases[", i, "]"));
    common::ToProto(*p, response->mutable_phrases(i));
  }
  return absl::OkStatus();
}

absl::Status LanguageServiceImpl::AnnotateAll(const common::Stop& stop,
                                              const ttr::v1::AnnotateRequest& request,
                                              ttr::v1::AnnotateResponse* response) {
  const int n = request.phrases_size();
  for (int i = 0; i < n; ++i) response->add_phrases();
  // A large batch is shared in chunks with the pool's free threads (the
  // analyzer is thread-safe); each chunk fills its own phrases.
  const int chunks = (n + kPhrasesPerChunk - 1) / kPhrasesPerChunk;
  std::vector<absl::Status> status(static_cast<size_t>(chunks));
  common::RunShared(*large_batches_, chunks, limits_.large_batch_threads - 1, [&](int c) {
    status[static_cast<size_t>(c)] = AnnotateRange(
        stop, request, c * kPhrasesPerChunk, std::min(n, (c + 1) * kPhrasesPerChunk), response);
  });
  for (const absl::Status& s : status) {  // The first phrase's error, as one thread would.
    if (s.ok()) continue;
    if (absl::IsDeadlineExceeded(s) || absl::IsCancelled(s)) annotates_abandoned_.fetch_add(1);
    response->clear_phrases();
    return s;
  }
  return absl::OkStatus();
}

void LanguageServiceImpl::Annotate(common::Stop stop, const ttr::v1::AnnotateRequest& request,
                                   ttr::v1::AnnotateResponse* response, common::UnaryDone done) {
  if (absl::Status s = ValidatePhrases(request.phrases()); !s.ok()) {
    done(s);
    return;
  }
  if (request.phrases_size() <= limits_.inline_phrases) {
    done(AnnotateAll(stop, request, response));
    return;
  }
  common::RunOnPool(
      *large_batches_,
      [this, stop, &request, response] { return AnnotateAll(stop, request, response); },
      std::move(done), [this] {
        annotates_refused_.fetch_add(1);
        return absl::ResourceExhaustedError(absl::StrCat(
            "Annotate: busy: ", limits_.max_queued_large_batches, " batches of more than ",
            limits_.inline_phrases, " phrases are already waiting; retry after ",
            limits_.retry_after_ms, " ms"));
      });
}

grpc::ServerUnaryReactor* LanguageServiceImpl::Annotate(grpc::CallbackServerContext* context,
                                                        const ttr::v1::AnnotateRequest* request,
                                                        ttr::v1::AnnotateResponse* response) {
  return common::RunUnary(context, "Annotate", limits_.retry_after_ms,
                          [&](common::Stop stop, common::UnaryDone done) {
                            Annotate(std::move(stop), *request, response, std::move(done));
                          });
}

grpc::ServerUnaryReactor* LanguageServiceImpl::Encode(grpc::CallbackServerContext* context,
                                                      const ttr::v1::EncodeRequest* request,
                                                      ttr::v1::EncodeResponse* response) {
  if (absl::Status s = ValidatePhrases(request->phrases()); !s.ok()) {
    return common::FinishUnary(context, s);
  }
  ClassWeights weights = weights_;
  if (absl::Status s = MergeWeights(*request, &weights); !s.ok()) {
    return common::FinishUnary(context, s);
  }
  if (!analyzer_->has_embeddings()) {
    return common::FinishUnary(context,
                               absl::FailedPreconditionError("Encode: no word vectors loaded"));
  }
  response->set_dimension(analyzer_->dimension());
  for (int i = 0; i < request->phrases_size(); ++i) {
    absl::StatusOr<common::AnnotatedPhrase> p = analyzer_->Annotate(request->phrases(i), true);
    if (!p.ok()) {
      return common::FinishUnary(context, Renamed(p.status(), absl::StrCat("phrases[", i, "]")));
    }
    const std::vector<float> v = Swi(*p, weights);
    response->add_vectors()->mutable_values()->Assign(v.begin(), v.end());
  }
  return common::FinishUnary(context, absl::OkStatus());
}

}  // namespace language
