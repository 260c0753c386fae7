// libFuzzer target for the captioning service's image decode
// (services/captioning/image_decode.h) with small pixel limits, so a header that
// claims a large image must be rejected before decoding. Every input must end in a
// BGR image within the limits or INVALID_ARGUMENT: no crash, no sanitizer report.
//   build-fuzz/tests/image_decode_fuzzer -max_len=65536 tests/fuzz/corpus/image_decode
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "absl/strings/string_view.h"
#include "services/captioning/image_decode.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const absl::string_view bytes(reinterpret_cast<const char*>(data), size);
  captioning::ImageLimits limits;
  limits.max_bytes = 1 << 20;
  limits.max_width = 1024;
  limits.max_height = 1024;
  limits.max_pixels = 256 * 1024;
  (void)captioning::ReadImageHeader("image", bytes);
  absl::StatusOr<cv::Mat> image = captioning::DecodeImage("image", bytes, limits);
  if (image.ok()) {
    if (image->type() != CV_8UC3 || image->cols > limits.max_width ||
        image->rows > limits.max_height ||
        static_cast<int64_t>(image->cols) * image->rows > limits.max_pixels) {
      std::abort();
    }
  } else if (image.status().code() != absl::StatusCode::kInvalidArgument) {
    std::abort();
  }
  return 0;
}
