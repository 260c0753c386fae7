// Typed access to the fields of one parsed JSON object, for the dataset and
// scene readers. Every failure is INVALID_ARGUMENT with the message
// "<field>: <why>" (e.g. "choice: not an integer"), the form the JSONL reader
// prefixes with "<file>:<line>: ". Nothing here throws. Pure functions;
// thread-safe.
#ifndef TTR_COMMON_JSON_FIELDS_H_
#define TTR_COMMON_JSON_FIELDS_H_

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "nlohmann/json.hpp"

namespace common {

// INVALID_ARGUMENT "<field>: <why>".
absl::Status FieldError(absl::string_view field, absl::string_view why);

// `object[key]`, which must be present and a string ("<key>: missing",
// "<key>: not a string"). `object` must be a JSON object.
absl::StatusOr<std::string> RequiredString(const nlohmann::json& object, const char* key);

// `object[key]` when present (must be a string), else `fallback`.
absl::StatusOr<std::string> OptionalString(const nlohmann::json& object, const char* key,
                                           std::string fallback = "");

// `object[key]` when present (must be an integer, not 1.5 or "1"), else `fallback`.
absl::StatusOr<int> OptionalInt(const nlohmann::json& object, const char* key, int fallback);

// `object[key]` when present (must be a finite number), else `fallback`.
absl::StatusOr<double> OptionalNumber(const nlohmann::json& object, const char* key,
                                      double fallback);

}  // namespace common

#endif  // TTR_COMMON_JSON_FIELDS_H_
