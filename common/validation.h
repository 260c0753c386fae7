// Request validation shared by every handler. Each check returns
// INVALID_ARGUMENT with a message that names the field and the limit, e.g.
//   instruct.instruction: 1048576 bytes exceeds the limit of 2000 bytes
// Pure functions; thread-safe.
#ifndef TTR_COMMON_VALIDATION_H_
#define TTR_COMMON_VALIDATION_H_

#include <cstddef>
#include "absl/strings/string_view.h"

#include "absl/status/status.h"
#include "ttr/v1/common.pb.h"

namespace common {

// Limits shared by all services (a serious deployment rarely needs to change them).
struct Limits {
  size_t max_text_bytes = 2000;          // Instruction, answer, phrase, caption text.
  size_t max_caption_bytes = 500;        // One region caption.
  size_t max_regions = 10000;            // Regions in one scene.
  size_t max_phrases = 1024;             // Phrases in one Annotate/Encode batch.
  size_t max_image_bytes = 8 << 20;      // Encoded image bytes.
  size_t max_robot_id_bytes = 64;        // Robot id length.
};

const Limits& DefaultLimits();

// robot_id: 1..64 bytes of [A-Za-z0-9_.-].
absl::Status ValidateRobotId(absl::string_view field, absl::string_view robot_id,
                             const Limits& limits = DefaultLimits());

// Text must be valid UTF-8, at most `max_bytes`, free of control characters other
// than tab/newline, and (when `allow_empty` is false) not empty or only spaces.
absl::Status ValidateText(absl::string_view field, absl::string_view text, size_t max_bytes,
                          bool allow_empty = false);

// True when `text` is well-formed UTF-8 (no overlongs, no surrogates).
bool IsValidUtf8(absl::string_view text);

// Box: finite coordinates, w > 0, h > 0.
absl::Status ValidateBox(absl::string_view field, const ttr::v1::Box& box);

// Region list: count <= limits.max_regions, each box valid, caption valid UTF-8 of
// at most limits.max_caption_bytes (may be empty), score not NaN.
absl::Status ValidateRegions(absl::string_view field,
                             const google::protobuf::RepeatedPtrField<ttr::v1::Region>& regions,
                             const Limits& limits = DefaultLimits());

// Scene: exactly one of image / regions; image bytes within limits.max_image_bytes.
absl::Status ValidateScene(absl::string_view field, const ttr::v1::Scene& scene,
                           const Limits& limits = DefaultLimits());

}  // namespace common

#endif  // TTR_COMMON_VALIDATION_H_
