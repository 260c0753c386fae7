#include "common/validation.h"

#include <cmath>
#include <string>

#include "absl/strings/str_cat.h"

namespace common {
namespace {

absl::Status Invalid(absl::string_view field, absl::string_view what) {
  return absl::InvalidArgumentError(absl::StrCat(field, ": ", what));
}

}  // namespace

const Limits& DefaultLimits() {
  static const Limits kLimits;
  return kLimits;
}

bool IsValidUtf8(absl::string_view text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  size_t n = text.size();
  size_t i = 0;
  while (i < n) {
    unsigned char c = s[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    size_t len;
    uint32_t cp;
    if ((c & 0xE0) == 0xC0) {
      len = 2;
      cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      len = 3;
      cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      len = 4;
      cp = c & 0x07;
    } else {
      return false;
    }
    if (i + len > n) return false;
    for (size_t k = 1; k < len; ++k) {
      if ((s[i + k] & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (s[i + k] & 0x3F);
    }
    if ((len == 2 && cp < 0x80) || (len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) ||
        cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
      return false;
    }
    i += len;
  }
  return true;
}

absl::Status ValidateRobotId(absl::string_view field, absl::string_view robot_id,
                             const Limits& limits) {
  if (robot_id.empty()) return Invalid(field, "must not be empty");
  if (robot_id.size() > limits.max_robot_id_bytes) {
    return Invalid(field, absl::StrCat(robot_id.size(), " bytes exceeds the limit of ",
                                       limits.max_robot_id_bytes, " bytes"));
  }
  for (char c : robot_id) {
    bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
              c == '_' || c == '-' || c == '.';
    if (!ok) return Invalid(field, "must match [A-Za-z0-9_.-]{1,64}");
  }
  return absl::OkStatus();
}

absl::Status ValidateText(absl::string_view field, absl::string_view text, size_t max_bytes,
                          bool allow_empty) {
  if (text.size() > max_bytes) {
    return Invalid(field, absl::StrCat(text.size(), " bytes exceeds the limit of ", max_bytes,
                                       " bytes"));
  }
  if (!IsValidUtf8(text)) return Invalid(field, "is not valid UTF-8");
  bool blank = true;
  for (unsigned char c : text) {
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F) {
      return Invalid(field, absl::StrCat("contains control character 0x",
                                         absl::Hex(c, absl::kZeroPad2)));
    }
    if (c != ' ' && c != '\t' && c != '\n' && c != '\r') blank = false;
  }
  if (!allow_empty && blank) return Invalid(field, "must not be empty");
  return absl::OkStatus();
}

absl::Status ValidateBox(absl::string_view field, const ttr::v1::Box& box) {
  if (!std::isfinite(box.x()) || !std::isfinite(box.y()) || !std::isfinite(box.w()) ||
      !std::isfinite(box.h())) {
    return Invalid(field, "coordinates must be finite");
  }
  if (box.w() <= 0 || box.h() <= 0) {
    return Invalid(field, absl::StrCat("width and height must be > 0 (got ", box.w(), " x ",
                                       box.h(), ")"));
  }
  return absl::OkStatus();
}

absl::Status ValidateRegions(absl::string_view field,
                             const google::protobuf::RepeatedPtrField<ttr::v1::Region>& regions,
                             const Limits& limits) {
  if (static_cast<size_t>(regions.size()) > limits.max_regions) {
    return Invalid(field, absl::StrCat(regions.size(), " regions exceeds the limit of ",
                                       limits.max_regions));
  }
  // Field names are built only for an error: scenes have hundreds of regions.
  for (int i = 0; i < regions.size(); ++i) {
    const auto& r = regions[i];
    auto prefix = [&] { return absl::StrCat(field, "[", i, "]"); };
    if (!r.has_box()) return Invalid(prefix(), "box is required");
    if (!ValidateBox("", r.box()).ok()) return ValidateBox(absl::StrCat(prefix(), ".box"), r.box());
    if (!ValidateText("", r.caption(), limits.max_caption_bytes, /*allow_empty=*/true).ok()) {
      return ValidateText(absl::StrCat(prefix(), ".caption"), r.caption(), limits.max_caption_bytes,
                          /*allow_empty=*/true);
    }
    if (std::isnan(r.score())) return Invalid(absl::StrCat(prefix(), ".score"), "is NaN");
  }
  return absl::OkStatus();
}

absl::Status ValidateScene(absl::string_view field, const ttr::v1::Scene& scene,
                           const Limits& limits) {
  switch (scene.content_case()) {
    case ttr::v1::Scene::kImage:
      if (scene.image().empty()) return Invalid(absl::StrCat(field, ".image"), "is empty");
      if (scene.image().size() > limits.max_image_bytes) {
        return Invalid(absl::StrCat(field, ".image"),
                       absl::StrCat(scene.image().size(), " bytes exceeds the limit of ",
                                    limits.max_image_bytes, " bytes"));
      }
      return absl::OkStatus();
    case ttr::v1::Scene::kRegions:
      return ValidateRegions(absl::StrCat(field, ".regions.regions"), scene.regions().regions(),
                             limits);
    default:
      return Invalid(field, "must set image or regions");
  }
}

}  // namespace common
