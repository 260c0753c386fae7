// Decodes JPEG/PNG bytes from a request into a BGR image within limits. The header is
// read first (format signature, pixel dimensions) so an oversized image is rejected
// before any pixel buffer is allocated; a payload that is truncated (no JPEG EOI / PNG
// IEND), not an image, or that OpenCV cannot decode gets INVALID_ARGUMENT. Never throws.
// Pure; thread-safe.
#ifndef TTR_SERVICES_CAPTIONING_IMAGE_DECODE_H_
#define TTR_SERVICES_CAPTIONING_IMAGE_DECODE_H_

#include <cstddef>
#include <cstdint>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "opencv2/core.hpp"

namespace captioning {

struct ImageLimits {
  size_t max_bytes = 8 << 20;         // Encoded size (matches common::Limits::max_image_bytes).
  int max_width = 8192;               // Pixels.
  int max_height = 8192;              // Pixels.
  int64_t max_pixels = 24'000'000;    // width * height (decoded size 3 bytes each).
};

struct ImageHeader {
  std::string format;  // "jpeg" or "png".
  int width = 0;
  int height = 0;
};

// Reads format and size from the first bytes. INVALID_ARGUMENT naming `field` when the
// bytes are not a JPEG/PNG or the header is malformed or truncated.
absl::StatusOr<ImageHeader> ReadImageHeader(absl::string_view field, absl::string_view bytes);

// Decodes to 8-bit BGR. INVALID_ARGUMENT naming `field` and the limit broken.
absl::StatusOr<cv::Mat> DecodeImage(absl::string_view field, absl::string_view bytes,
                                    const ImageLimits& limits = ImageLimits());

}  // namespace captioning

#endif  // TTR_SERVICES_CAPTIONING_IMAGE_DECODE_H_
