#include "services/session/deployment_map.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "nlohmann/json.hpp"

namespace session {
namespace {

// Lowercase words; punctuation other than '-' separates words.
std::vector<std::string> Words(absl::string_view text) {
  std::string cleaned;
  cleaned.reserve(text.size());
  for (char c : text) {
    unsigned char u = static_cast<unsigned char>(c);
    cleaned.push_back(std::isalnum(u) || c == '-' || c == '\'' || u >= 0x80
                          ? static_cast<char>(std::tolower(u))
                          : ' ');
  }
  return absl::StrSplit(cleaned, ' ', absl::SkipEmpty());
}

std::string Normalized(absl::string_view text) { return absl::StrJoin(Words(text), " "); }

absl::StatusOr<double> Coordinate(const nlohmann::json& area, const char* key,
                                  const std::string& where) {
  if (!area.contains(key)) return 0.0;
  if (!area[key].is_number()) {
    return absl::InvalidArgumentError(absl::StrCat(where, ".", key, ": must be a number"));
  }
  double v = area[key].get<double>();
  if (!std::isfinite(v)) {
    return absl::InvalidArgumentError(absl::StrCat(where, ".", key, ": must be finite"));
  }
  return v;
}

}  // namespace

DeploymentMap::DeploymentMap(std::vector<MapArea> areas) : areas_(std::move(areas)) {}

absl::StatusOr<DeploymentMap> DeploymentMap::Parse(absl::string_view json_text) {
  nlohmann::json doc = nlohmann::json::parse(json_text.begin(), json_text.end(), nullptr,
                                             /*allow_exceptions=*/false);
  if (doc.is_discarded() || !doc.is_object()) {
    return absl::InvalidArgumentError("map: not a JSON object");
  }
  if (!doc.contains("areas") || !doc["areas"].is_array()) {
    return absl::InvalidArgumentError("map: \"areas\" must be an array");
  }
  std::vector<MapArea> areas;
  std::set<std::string> seen;
  for (size_t i = 0; i < doc["areas"].size(); ++i) {
    const nlohmann::json& a = doc["areas"][i];
    const std::string where = absl::StrCat("map.areas[", i, "]");
    if (!a.is_object() || !a.contains("name") || !a["name"].is_string() ||
        Normalized(a["name"].get<std::string>()).empty()) {
      return absl::InvalidArgumentError(absl::StrCat(where, ".name: a non-empty string is required"));
    }
    MapArea area;
    area.name = Normalized(a["name"].get<std::string>());
    if (a.contains("aliases")) {
      if (!a["aliases"].is_array()) {
        return absl::InvalidArgumentError(absl::StrCat(where, ".aliases: must be an array"));
      }
      for (const auto& alias : a["aliases"]) {
        if (!alias.is_string() || Normalized(alias.get<std::string>()).empty()) {
          return absl::InvalidArgumentError(
              absl::StrCat(where, ".aliases: every alias must be a non-empty string"));
        }
        area.aliases.push_back(Normalized(alias.get<std::string>()));
      }
    }
    for (const std::string* n : {&area.name}) {
      if (!seen.insert(*n).second) {
        return absl::InvalidArgumentError(absl::StrCat(where, ": \"", *n, "\" is used twice"));
      }
    }
    for (const std::string& n : area.aliases) {
      if (!seen.insert(n).second) {
        return absl::InvalidArgumentError(absl::StrCat(where, ": \"", n, "\" is used twice"));
      }
    }
    auto x = Coordinate(a, "x", where);
    if (!x.ok()) return x.status();
    auto y = Coordinate(a, "y", where);
    if (!y.ok()) return y.status();
    auto theta = Coordinate(a, "theta", where);
    if (!theta.ok()) return theta.status();
    area.x = *x;
    area.y = *y;
    area.theta = *theta;
    areas.push_back(std::move(area));
  }
  return DeploymentMap(std::move(areas));
}

absl::StatusOr<DeploymentMap> DeploymentMap::Load(const std::string& path) {
  std::ifstream in(path);
  if (!in) return absl::NotFoundError(absl::StrCat("map file ", path, ": cannot be read"));
  std::stringstream buffer;
  buffer << in.rdbuf();
  auto map = Parse(buffer.str());
  if (!map.ok()) {
    return absl::Status(map.status().code(), absl::StrCat(path, ": ", map.status().message()));
  }
  return map;
}

const MapArea* DeploymentMap::Find(absl::string_view span) const {
  const std::string words = absl::StrCat(" ", Normalized(span), " ");
  const MapArea* best = nullptr;
  size_t best_length = 0;
  for (const MapArea& area : areas_) {
    auto consider = [&](const std::string& name) {
      if (name.size() > best_length && words.find(absl::StrCat(" ", name, " ")) != std::string::npos) {
        best = &area;
        best_length = name.size();
      }
    };
    consider(area.name);
    for (const std::string& alias : area.aliases) consider(alias);
  }
  return best;
}

}  // namespace session
