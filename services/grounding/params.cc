#include "services/grounding/params.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "nlohmann/json.hpp"

namespace grounding {

namespace {

using nlohmann::json;

absl::StatusOr<float> Number(const json& j, const std::string& key, const std::string& where) {
  if (!j.contains(key)) return absl::InvalidArgumentError(absl::StrCat(where, key, ": missing"));
  if (!j[key].is_number()) {
    return absl::InvalidArgumentError(absl::StrCat(where, key, ": not a number"));
  }
  const double v = j[key].get<double>();
  if (!std::isfinite(v)) return absl::InvalidArgumentError(absl::StrCat(where, key, ": not finite"));
  return static_cast<float>(v);
}

absl::StatusOr<GroundingParams> ParseOne(const json& j, const std::string& where) {
  if (!j.is_object()) return absl::InvalidArgumentError(absl::StrCat(where, ": not an object"));
  GroundingParams p;
  auto alpha = Number(j, "alpha", where);
  if (!alpha.ok()) return alpha.status();
  auto beta = Number(j, "beta", where);
  if (!beta.ok()) return beta.status();
  if (*alpha < -1 || *alpha > 1) {
    return absl::InvalidArgumentError(absl::StrCat(where, "alpha: ", *alpha, " outside [-1, 1]"));
  }
  if (*beta < 0 || *beta > 1) {
    return absl::InvalidArgumentError(absl::StrCat(where, "beta: ", *beta, " outside [0, 1]"));
  }
  p.alpha = *alpha;
  p.beta = *beta;
  // Optional (older files lack them): the object-identity parameters of ttr.
  if (j.contains("containment")) {
    auto c = Number(j, "containment", where);
    if (!c.ok()) return c.status();
    if (*c < 0 || *c > 1) {
      return absl::InvalidArgumentError(absl::StrCat(where, "containment: ", *c, " outside [0, 1]"));
    }
    p.containment = *c;
  }
  if (j.contains("min_score")) {
    auto m = Number(j, "min_score", where);
    if (!m.ok()) return m.status();
    p.min_score = *m;
  }
  if (!j.contains("weights") || !j["weights"].is_object()) {
    return absl::InvalidArgumentError(absl::StrCat(where, "weights: missing or not an object"));
  }
  for (int c = 0; c < common::kNumSemanticClasses; ++c) {
    auto w = Number(j["weights"], common::SemanticClassName(static_cast<common::SemanticClass>(c)),
                    where + "weights.");
    if (!w.ok()) return w.status();
    p.weights[c] = *w;
  }
  return p;
}

double Rounded(float v) { return std::round(static_cast<double>(v) * 1e4) / 1e4; }

json ToJsonOne(const GroundingParams& p) {
  json w = json::object();
  for (int c = 0; c < common::kNumSemanticClasses; ++c) {
    w[common::SemanticClassName(static_cast<common::SemanticClass>(c))] = Rounded(p.weights[c]);
  }
  return json{{"alpha", Rounded(p.alpha)},
              {"beta", Rounded(p.beta)},
              {"containment", Rounded(p.containment)},
              {"min_score", Rounded(p.min_score)},
              {"weights", w}};
}

}  // namespace

absl::StatusOr<ParamsByVariant> ParseParams(const std::string& json_text) {
  json j = json::parse(json_text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return absl::InvalidArgumentError("grounding params: malformed JSON");
  auto top = ParseOne(j, "");
  if (!top.ok()) return top.status();
  ParamsByVariant out;
  out.fill(*top);
  if (j.contains("variants")) {
    if (!j["variants"].is_object()) {
      return absl::InvalidArgumentError("variants: not an object");
    }
    for (const auto& [name, value] : j["variants"].items()) {
      Variant v;
      if (!ParseVariant(name, &v)) {
        return absl::InvalidArgumentError(absl::StrCat("variants.", name, ": unknown variant"));
      }
      auto p = ParseOne(value, absl::StrCat("variants.", name, "."));
      if (!p.ok()) return p.status();
      out[static_cast<int>(v)] = *p;
    }
  }
  return out;
}

absl::StatusOr<ParamsByVariant> LoadParams(const std::string& path) {
  std::ifstream in(path);
  if (!in) return absl::NotFoundError(absl::StrCat("grounding params: cannot read ", path));
  std::stringstream ss;
  ss << in.rdbuf();
  auto p = ParseParams(ss.str());
  if (!p.ok()) return absl::InvalidArgumentError(absl::StrCat(path, ": ", p.status().message()));
  return p;
}

std::string ParamsToJson(const ParamsByVariant& params) {
  json j = ToJsonOne(params[static_cast<int>(Variant::kTtr)]);
  json variants = json::object();
  for (Variant v : kAllVariants) variants[VariantName(v)] = ToJsonOne(params[static_cast<int>(v)]);
  j["variants"] = variants;
  return j.dump(2) + "\n";
}

}  // namespace grounding
