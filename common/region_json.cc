#include "common/region_json.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "common/json_fields.h"
#include "common/status_macros.h"

namespace common {

absl::StatusOr<JsonBox> BoxFromJson(const nlohmann::json& value, const std::string& field) {
  if (!value.is_array() || value.size() != 4) {
    return FieldError(field, "not 4 numbers [x, y, w, h]");
  }
  float v[4];
  for (size_t i = 0; i < 4; ++i) {
    const std::string at = absl::StrCat(field, "[", i, "]");
    if (!value[i].is_number()) return FieldError(at, "not a number");
    v[i] = value[i].get<float>();  // 1e39 overflows a float: checked next.
    if (!std::isfinite(v[i])) return FieldError(at, "not finite");
  }
  if (!(v[2] > 0)) return FieldError(field, absl::StrCat("w must be > 0 (got ", v[2], ")"));
  if (!(v[3] > 0)) return FieldError(field, absl::StrCat("h must be > 0 (got ", v[3], ")"));
  return JsonBox{v[0], v[1], v[2], v[3]};
}

absl::StatusOr<JsonRegion> RegionFromJson(const nlohmann::json& value, const std::string& field) {
  if (!value.is_object()) return FieldError(field, "not an object");
  JsonRegion region;
  auto box = value.find("box");
  if (box == value.end()) return FieldError(field + ".box", "missing");
  TTR_ASSIGN_OR_RETURN(region.box, BoxFromJson(*box, field + ".box"));
  auto caption = value.find("caption");
  if (caption == value.end()) return FieldError(field + ".caption", "missing");
  if (!caption->is_string()) return FieldError(field + ".caption", "not a string");
  region.caption = caption->get<std::string>();
  auto score = value.find("score");
  if (score != value.end()) {
    if (!score->is_number()) return FieldError(field + ".score", "not a number");
    const float s = score->get<float>();
    if (!std::isfinite(s)) return FieldError(field + ".score", "not finite");
    region.score = s;
  }
  return region;
}

absl::StatusOr<std::vector<JsonRegion>> RegionListFromJson(const nlohmann::json& value,
                                                          const std::string& field) {
  if (!value.is_array()) return FieldError(field, "not an array");
  std::vector<JsonRegion> out;
  out.reserve(value.size());
  for (size_t i = 0; i < value.size(); ++i) {
    TTR_ASSIGN_OR_RETURN(JsonRegion r, RegionFromJson(value[i], absl::StrCat(field, "[", i, "]")));
    out.push_back(std::move(r));
  }
  return out;
}

absl::StatusOr<std::vector<JsonRegion>> RegionsField(const nlohmann::json& object,
                                                    const char* key) {
  auto it = object.is_object() ? object.find(key) : object.end();
  if (!object.is_object() || it == object.end()) return FieldError(key, "missing");
  return RegionListFromJson(*it, key);
}

absl::StatusOr<JsonImageSize> ImageSizeField(const nlohmann::json& object) {
  JsonImageSize size;
  auto it = object.is_object() ? object.find("image") : object.end();
  if (!object.is_object() || it == object.end()) return size;
  if (!it->is_object()) return FieldError("image", "not an object");
  for (auto [key, out] : {std::pair<const char*, int*>{"width", &size.width},
                          std::pair<const char*, int*>{"height", &size.height}}) {
    auto v = it->find(key);
    if (v == it->end()) continue;
    const std::string field = absl::StrCat("image.", key);
    if (!v->is_number_integer()) return FieldError(field, "not an integer");
    const int64_t x = v->get<int64_t>();
    if (x < 0 || x > 1000000) return FieldError(field, absl::StrCat("out of range (got ", x, ")"));
    *out = static_cast<int>(x);
  }
  return size;
}

}  // namespace common
