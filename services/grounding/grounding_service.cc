#include "services/grounding/grounding_service.h"

#include "absl/strings/str_cat.h"
#include "common/grpc_status.h"
#include "common/validation.h"

namespace grounding {

grpc::ServerUnaryReactor* GroundingServiceImpl::Ground(grpc::CallbackServerContext* context,
                                                       const ttr::v1::GroundRequest* request,
                                                       ttr::v1::GroundResponse*) {
  const common::Limits& limits = common::DefaultLimits();
  absl::Status s = common::ValidateText("argument.text", request->argument().text(),
                                        limits.max_text_bytes);
  if (s.ok() && static_cast<size_t>(request->regions_size()) > limits.max_regions) {
    s = absl::InvalidArgumentError(absl::StrCat("regions: ", request->regions_size(),
                                                " regions exceeds the limit of ",
                                                limits.max_regions));
  }
  if (!s.ok()) return common::FinishUnary(context, s);
  return common::FinishUnary(
      context, absl::UnimplementedError(
                   "Ground: SWI ranking and redundancy suppression are not built yet"));
}

}  // namespace grounding
