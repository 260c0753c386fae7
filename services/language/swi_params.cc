#include "services/language/swi_params.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "nlohmann/json.hpp"

namespace language {

ClassWeights DefaultClassWeights() { return {1.0f, 0.5f, 0.2f, 0.05f}; }

absl::StatusOr<ClassWeights> ReadClassWeights(const std::string& path) {
  std::ifstream in(path);
  if (!in) return absl::NotFoundError(absl::StrCat("swi params: cannot open ", path));
  std::stringstream buffer;
  buffer << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(buffer.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": not a JSON object"));
  }
  ClassWeights w = DefaultClassWeights();
  if (!j.contains("weights")) return w;
  const nlohmann::json& weights = j["weights"];
  if (!weights.is_object()) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": weights: not an object"));
  }
  for (int c = 0; c < common::kNumSemanticClasses; ++c) {
    const char* name = common::SemanticClassName(static_cast<common::SemanticClass>(c));
    if (!weights.contains(name)) continue;
    const nlohmann::json& v = weights[name];
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 0) {
      return absl::InvalidArgumentError(
          absl::StrCat(path, ": weights.", name, ": must be a finite number >= 0"));
    }
    w[c] = v.get<float>();
  }
  return w;
}

}  // namespace language
