#include "common/json_fields.h"

#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"

namespace common {
namespace {

// The member `key` of `object`, or null when absent (or `object` is no object).
const nlohmann::json* Find(const nlohmann::json& object, const char* key) {
  if (!object.is_object()) return nullptr;
  auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

}  // namespace

absl::Status FieldError(absl::string_view field, absl::string_view why) {
  return absl::InvalidArgumentError(absl::StrCat(field, ": ", why));
}

absl::StatusOr<std::string> RequiredString(const nlohmann::json& object, const char* key) {
  const nlohmann::json* v = Find(object, key);
  if (v == nullptr) return FieldError(key, "missing");
  if (!v->is_string()) return FieldError(key, "not a string");
  return v->get<std::string>();
}

absl::StatusOr<std::string> OptionalString(const nlohmann::json& object, const char* key,
                                           std::string fallback) {
  const nlohmann::json* v = Find(object, key);
  if (v == nullptr) return fallback;
  if (!v->is_string()) return FieldError(key, "not a string");
  return v->get<std::string>();
}

absl::StatusOr<int> OptionalInt(const nlohmann::json& object, const char* key, int fallback) {
  const nlohmann::json* v = Find(object, key);
  if (v == nullptr) return fallback;
  if (!v->is_number_integer()) return FieldError(key, "not an integer");
  const int64_t x = v->get<int64_t>();
  if (x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max()) {
    return FieldError(key, "out of range");
  }
  return static_cast<int>(x);
}

absl::StatusOr<double> OptionalNumber(const nlohmann::json& object, const char* key,
                                      double fallback) {
  const nlohmann::json* v = Find(object, key);
  if (v == nullptr) return fallback;
  if (!v->is_number()) return FieldError(key, "not a number");
  const double x = v->get<double>();
  if (!std::isfinite(x)) return FieldError(key, "not finite");
  return x;
}

}  // namespace common
