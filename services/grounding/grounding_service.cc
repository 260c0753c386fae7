#include "services/grounding/grounding_service.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "common/grpc_status.h"
#include "common/phrase_proto.h"
#include "common/validation.h"
#include "services/grounding/proto_convert.h"

namespace grounding {

namespace {

absl::Status ValidateUtf8(const std::string& field, const std::string& text) {
  if (common::IsValidUtf8(text)) return absl::OkStatus();
  return absl::InvalidArgumentError(absl::StrCat(field, ": invalid UTF-8"));
}

// Every string of an annotated phrase must be valid UTF-8 within the text limit.
absl::Status ValidatePhrase(const std::string& field, const ttr::v1::AnnotatedPhrase& p,
                            size_t max_bytes, bool allow_empty) {
  if (auto s = common::ValidateText(field + ".text", p.text(), max_bytes, allow_empty); !s.ok()) {
    return s;
  }
  for (int i = 0; i < p.tokens_size(); ++i) {
    const std::string f = absl::StrCat(field, ".tokens[", i, "]");
    if (auto s = ValidateUtf8(f + ".text", p.tokens(i).text()); !s.ok()) return s;
    if (auto s = ValidateUtf8(f + ".lemma", p.tokens(i).lemma()); !s.ok()) return s;
  }
  if (auto s = ValidateUtf8(field + ".object_head", p.object_head()); !s.ok()) return s;
  if (auto s = ValidateUtf8(field + ".landmark", p.landmark()); !s.ok()) return s;
  for (int i = 0; i < p.attributes_size(); ++i) {
    if (auto s = ValidateUtf8(absl::StrCat(field, ".attributes[", i, "].text"), p.attributes(i).text());
        !s.ok()) {
      return s;
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status ValidateGroundRequest(const ttr::v1::GroundRequest& request, size_t max_regions) {
  const common::Limits& limits = common::DefaultLimits();
  if (auto s = ValidatePhrase("argument", request.argument(), limits.max_text_bytes, false); !s.ok()) {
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
    const std::string f = absl::StrCat("regions[", i, "]");
    if (auto s = common::ValidateBox(f + ".region.box", r.region().box()); !s.ok()) return s;
    if (auto s = common::ValidateText(f + ".region.caption", r.region().caption(),
                                      limits.max_caption_bytes, /*allow_empty=*/true);
        !s.ok()) {
      return s;
    }
    if (!std::isfinite(r.region().score())) {
      return absl::InvalidArgumentError(absl::StrCat(f, ".region.score: must be finite"));
    }
    if (auto s = ValidatePhrase(f + ".caption", r.caption(), limits.max_caption_bytes, true); !s.ok()) {
      return s;
    }
  }
  return absl::OkStatus();
}

GroundingServiceImpl::GroundingServiceImpl(std::unique_ptr<Lexicon> lexicon,
                                           const ParamsByVariant& params, GrounderOptions options)
    : lexicon_(std::move(lexicon)), options_(options), grounder_(lexicon_.get(), params, options) {
  SetMessageAllocatorFor_Ground(&ground_allocator_);
}

grpc::ServerUnaryReactor* GroundingServiceImpl::Ground(grpc::CallbackServerContext* context,
                                                       const ttr::v1::GroundRequest* request,
                                                       ttr::v1::GroundResponse* response) {
  if (auto s = ValidateGroundRequest(*request, options_.max_regions); !s.ok()) {
    return common::FinishUnary(context, s);
  }
  Variant variant;
  ParseVariant(request->variant(), &variant);  // Checked above.
  const std::vector<Region> regions = RegionsFromProto(*request);
  auto result = grounder_.Ground(common::FromProto(request->argument()), regions, variant);
  if (result.ok()) ToProto(*result, response);
  return common::FinishUnary(context, result.status());
}

}  // namespace grounding
