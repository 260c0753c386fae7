#include "services/grounding/grounding_service.h"

#include <algorithm>
#include <memory>
#include <cmath>
#include <string>

#include "absl/functional/function_ref.h"
#include "absl/strings/str_cat.h"
#include "common/grpc_status.h"
#include "common/metrics.h"
#include "common/phrase_proto.h"
#include "common/status_macros.h"
#include "common/validation.h"
#include "services/grounding/proto_convert.h"

namespace grounding {

namespace {

// Every string of an annotated phrase must be valid UTF-8 within the text limit.
// Field names ("regions[3].caption.tokens[2].lemma") are built only for an
// error: a 60-region scene has hundreds of token strings to check per call.
absl::Status ValidatePhrase(absl::FunctionRef<std::string()> field,
                            const ttr::v1::AnnotatedPhrase& p, size_t max_bytes, bool allow_empty) {
  if (!common::ValidateText("", p.text(), max_bytes, allow_empty).ok()) {
    return common::ValidateText(absl::StrCat(field(), ".text"), p.text(), max_bytes, allow_empty);
  }
  auto invalid = [&](absl::string_view what) {
    return absl::InvalidArgumentError(absl::StrCat(field(), what, ": invalid UTF-8"));
  };
  for (int i = 0; i < p.tokens_size(); ++i) {
    if (!common::IsValidUtf8(p.tokens(i).text())) return invalid(absl::StrCat(".tokens[", i, "].text"));
    if (!common::IsValidUtf8(p.tokens(i).lemma())) {
      return invalid(absl::StrCat(".tokens[", i, "].lemma"));
    }
  }
  if (!common::IsValidUtf8(p.object_head())) return invalid(".object_head");
  if (!common::IsValidUtf8(p.landmark())) return invalid(".landmark");
  for (int i = 0; i < p.attributes_size(); ++i) {
    if (!common::IsValidUtf8(p.attributes(i).text())) {
      return invalid(absl::StrCat(".attributes[", i, "].text"));
    }
  }
  return absl::OkStatus();
}

// A phrase sent without class vectors (the session sends none) gets those of
// `vectors`: Annotate with_vectors computes the same sums with the same table.
void FillClassVectors(const language::Embeddings* vectors, common::AnnotatedPhrase* phrase) {
  if (vectors == nullptr || phrase->tokens.empty()) return;
  for (const auto& v : phrase->class_vectors) {
    if (!v.empty()) return;  // Sent with the request: used as given.
  }
  vectors->ClassVectors(phrase->tokens, &phrase->class_vectors);
}

}  // namespace

absl::Status ValidateGroundRequest(const ttr::v1::GroundRequest& request, size_t max_regions) {
  const common::Limits& limits = common::DefaultLimits();
  if (auto s = ValidatePhrase([] { return std::string("argument"); }, request.argument(),
                              limits.max_text_bytes, false);
      !s.ok()) {
    return s;
  }
  if (static_cast<size_t>(request.regions_size()) > max_regions) {
    return absl::InvalidArgumentError(absl::StrCat("regions: ", request.regions_size(),
                                                   " regions exceeds the limit of ", max_regions));
  }
  Variant variant;
  if (!ParseVariant(request.variant(), &variant)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "variant: '", request.variant(), "' is not one of ttr, swi, avg, meteor"));
  }
  for (int i = 0; i < request.regions_size(); ++i) {
    const auto& r = request.regions(i);
    auto f = [i] { return absl::StrCat("regions[", i, "]"); };
    if (!common::ValidateBox("", r.region().box()).ok()) {
      return common::ValidateBox(absl::StrCat(f(), ".region.box"), r.region().box());
    }
    if (!common::ValidateText("", r.region().caption(), limits.max_caption_bytes, true).ok()) {
      return common::ValidateText(absl::StrCat(f(), ".region.caption"), r.region().caption(),
                                  limits.max_caption_bytes, /*allow_empty=*/true);
    }
    if (!std::isfinite(r.region().score())) {
      return absl::InvalidArgumentError(absl::StrCat(f(), ".region.score: must be finite"));
    }
    if (auto s = ValidatePhrase([&] { return absl::StrCat(f(), ".caption"); }, r.caption(),
                                limits.max_caption_bytes, true);
        !s.ok()) {
      return s;
    }
  }
  return absl::OkStatus();
}

GroundingServiceImpl::GroundingServiceImpl(std::unique_ptr<Lexicon> lexicon,
                                           const ParamsByVariant& params, GrounderOptions options,
                                           common::MetricRegistry* metrics, GroundLimits limits,
                                           std::shared_ptr<const language::Embeddings> vectors)
    : lexicon_(std::move(lexicon)),
      options_(options),
      grounder_(lexicon_.get(), params, options),
      description_cache_("description", metrics),
      limits_(limits),
      vectors_(std::move(vectors)),
      large_pool_(std::max(1, limits.large_threads), std::max(0, limits.max_queued_large),
                  limits.large_nice) {
  SetMessageAllocatorFor_Ground(&ground_allocator_);
}

absl::Status GroundingServiceImpl::GroundNow(const common::Stop& stop,
                                             const ttr::v1::GroundRequest& request,
                                             ttr::v1::GroundResponse* response) {
  TTR_RETURN_IF_ERROR(ValidateGroundRequest(request, options_.max_regions));
  Variant variant;
  ParseVariant(request.variant(), &variant);  // Checked above.
  // Stops within a few hundred regions once the caller's deadline passes or it cancels.
  TTR_RETURN_IF_ERROR(stop.Check());  // A large request may have waited for its thread.
  std::vector<Region> regions = RegionsFromProto(request);
  common::AnnotatedPhrase argument = common::FromProto(request.argument());
  FillClassVectors(vectors_.get(), &argument);
  for (Region& r : regions) FillClassVectors(vectors_.get(), &r.caption);
  auto result = grounder_.Ground(argument, regions, variant, /*params=*/nullptr, stop);
  if (!result.ok()) return result.status();
  ToProto(*result, response);
  for (int i = 0; i < result->descriptions_memoized; ++i) description_cache_.Record(true);
  for (int i = 0; i < result->descriptions_computed; ++i) description_cache_.Record(false);
  return absl::OkStatus();
}

void GroundingServiceImpl::Ground(common::Stop stop, const ttr::v1::GroundRequest& request,
                                  ttr::v1::GroundResponse* response, common::UnaryDone done) {
  if (request.regions_size() <= limits_.inline_regions) {
    done(GroundNow(stop, request, response));
    return;
  }
  common::RunOnPool(
      large_pool_, [this, stop, &request, response] { return GroundNow(stop, request, response); },
      std::move(done), [this] {
        return absl::ResourceExhaustedError(absl::StrCat(
            "Ground: busy: ", limits_.max_queued_large, " requests of more than ",
            limits_.inline_regions, " regions are already waiting; retry after ",
            limits_.retry_after_ms, " ms"));
      });
}

grpc::ServerUnaryReactor* GroundingServiceImpl::Ground(grpc::CallbackServerContext* context,
                                                       const ttr::v1::GroundRequest* request,
                                                       ttr::v1::GroundResponse* response) {
  return common::RunUnary(context, "Ground", limits_.retry_after_ms,
                          [&](common::Stop stop, common::UnaryDone done) {
                            Ground(std::move(stop), *request, response, std::move(done));
                          });
}

}  // namespace grounding
