// libFuzzer target for the proto-to-domain converters at the services' edges. Each
// input is parsed as a grounding GroundRequest (RegionsFromProto, the argument's
// common::FromProto, boxes back to protos) and as a dialogue AskRequest and
// InterpretRequest, which go through the dialogue handlers' path: convert (which
// validates), Ask / Interpret, convert the result back. The language service's
// converter (ToProto of a parse) is fuzzed by instruction_fuzzer. Every input must
// end in a value or a status: no crash, no sanitizer report.
//   build-fuzz/tests/proto_convert_fuzzer tests/fuzz/corpus/proto_convert
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/phrase_proto.h"
#include "services/dialogue/proto_convert.h"
#include "services/grounding/proto_convert.h"
#include "ttr/v1/dialogue.pb.h"
#include "ttr/v1/grounding.pb.h"

namespace {

void Grounding(const uint8_t* data, size_t size) {
  ttr::v1::GroundRequest request;
  if (!request.ParseFromArray(data, static_cast<int>(size))) return;
  (void)common::FromProto(request.argument());
  const std::vector<grounding::Region> regions = grounding::RegionsFromProto(request);
  ttr::v1::Box box;
  for (const grounding::Region& r : regions) grounding::ToProto(r.box, &box);
  for (const ttr::v1::AnnotatedRegion& r : request.regions()) {
    (void)grounding::FromProto(r.region().box());
  }
}

void Dialogue(const uint8_t* data, size_t size) {
  const dialogue::AskOptions ask_options;
  ttr::v1::AskRequest ask;
  if (ask.ParseFromArray(data, static_cast<int>(size))) {
    absl::StatusOr<dialogue::AskInput> input = dialogue::AskInputFromProto(ask, ask_options);
    if (input.ok()) {
      absl::StatusOr<dialogue::AskResult> result = dialogue::Ask(*input, ask_options);
      ttr::v1::AskResponse response;
      if (result.ok()) dialogue::ToProto(*result, &response);
    }
  }
  ttr::v1::InterpretRequest interpret;
  if (interpret.ParseFromArray(data, static_cast<int>(size))) {
    absl::StatusOr<dialogue::InterpretInput> input =
        dialogue::InterpretInputFromProto(interpret, ask_options.max_candidates);
    if (input.ok()) {
      ttr::v1::InterpretResponse response;
      dialogue::ToProto(dialogue::Interpret(*input, dialogue::InterpretOptions()), &response);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Grounding(data, size);
  Dialogue(data, size);
  return 0;
}
