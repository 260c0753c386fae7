// libFuzzer target for the inputs robots send: region/scene JSON as the tools and
// clients read it (common/region_json.h), and ResolveRequest bytes checked the way
// the session service checks them (common/validation.h). Every input must end in
// a value or a status: no crash, no sanitizer report, no exception.
//   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DTTR_FUZZ=ON
//   ninja -C build-fuzz scene_input_fuzzer && build-fuzz/tests/scene_input_fuzzer tests/fuzz/corpus/scene_input
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/region_json.h"
#include "common/validation.h"
#include "nlohmann/json.hpp"
#include "ttr/v1/session.pb.h"

namespace {

void CheckJson(const std::string& text) {
  nlohmann::json json = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded()) return;
  if (json.is_object()) {
    (void)common::RegionsField(json);
    (void)common::ImageSizeField(json);
  }
  (void)common::RegionListFromJson(json, "regions");
  (void)common::RegionFromJson(json, "region");
  (void)common::BoxFromJson(json, "box");
}

// The checks of session::ValidateResolveRequest, field by field.
void CheckRequest(const uint8_t* data, size_t size) {
  ttr::v1::ResolveRequest request;
  if (!request.ParseFromArray(data, static_cast<int>(size))) return;
  const common::Limits& limits = common::DefaultLimits();
  (void)common::ValidateRobotId("robot_id", request.robot_id());
  if (request.has_instruct()) {
    (void)common::ValidateText("instruct.instruction", request.instruct().instruction(),
                               limits.max_text_bytes);
    if (request.instruct().has_scene()) {
      (void)common::ValidateScene("instruct.scene", request.instruct().scene());
    }
  }
  if (request.has_observe()) (void)common::ValidateScene("observe.scene", request.observe().scene());
  if (request.has_answer()) {
    (void)common::ValidateText("answer.text", request.answer().text(), limits.max_text_bytes);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  CheckJson(std::string(reinterpret_cast<const char*>(data), size));
  CheckRequest(data, size);
  return 0;
}
