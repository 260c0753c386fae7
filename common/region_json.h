// Regions and scenes in the DESIGN.md section 4 JSON layout, read the same way
// by every tool and client:
//   {"image": {"width": 640, "height": 480},
//    "regions": [{"box": [x, y, w, h], "caption": "a blue plastic cup", "score": 0.91}]}
// `box` is [x, y, w, h] in pixels: four finite numbers, w > 0 and h > 0.
// `caption` is a required string, `score` an optional finite number. Failures
// are INVALID_ARGUMENT "<field>: <why>" naming the exact field, e.g.
// "regions[3].box: w must be > 0 (got 0)". Pure functions; thread-safe.
#ifndef TTR_COMMON_REGION_JSON_H_
#define TTR_COMMON_REGION_JSON_H_

#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "nlohmann/json.hpp"

namespace common {

struct JsonBox {
  float x = 0, y = 0, w = 0, h = 0;
};

struct JsonRegion {
  JsonBox box;
  std::string caption;
  std::optional<float> score;  // Absent when the JSON has none.
};

struct JsonImageSize {
  int width = 0, height = 0;  // 0 when unknown.
};

// `value` (named `field` in errors) as a box.
absl::StatusOr<JsonBox> BoxFromJson(const nlohmann::json& value, const std::string& field);

// `value` (named `field` in errors) as a region object; unknown members are ignored.
absl::StatusOr<JsonRegion> RegionFromJson(const nlohmann::json& value, const std::string& field);

// `value` (named `field`) as an array of regions; the first bad one fails,
// named "<field>[i]...".
absl::StatusOr<std::vector<JsonRegion>> RegionListFromJson(const nlohmann::json& value,
                                                          const std::string& field);

// The array `object[key]` of regions ("<key>: missing" when absent).
absl::StatusOr<std::vector<JsonRegion>> RegionsField(const nlohmann::json& object,
                                                    const char* key = "regions");

// The optional `object["image"]`: {"width", "height"}, each an optional integer >= 0.
// Absent = {0, 0}.
absl::StatusOr<JsonImageSize> ImageSizeField(const nlohmann::json& object);

}  // namespace common

#endif  // TTR_COMMON_REGION_JSON_H_
