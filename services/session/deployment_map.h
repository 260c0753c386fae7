// The deployment's map of named areas (kitchen, bedroom ...): names, aliases and
// coordinates, read from a JSON file (data/maps/*.json). Static arguments of a
// task ("from the kitchen") are grounded against it. Immutable after loading, so
// thread-safe.
//
//   {"name": "home", "areas": [{"name": "kitchen", "aliases": ["kitchenette"],
//                               "x": 4.2, "y": 1.5, "theta": 0.0}]}
#ifndef TTR_SERVICES_SESSION_DEPLOYMENT_MAP_H_
#define TTR_SERVICES_SESSION_DEPLOYMENT_MAP_H_

#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace session {

struct MapArea {
  std::string name;                  // Canonical name, lowercase: "living room".
  std::vector<std::string> aliases;  // Other names, lowercase: "lounge".
  double x = 0;                      // Metres in the map frame.
  double y = 0;
  double theta = 0;                  // Heading, radians.
};

class DeploymentMap {
 public:
  DeploymentMap() = default;  // An empty map: nothing is grounded from it.
  explicit DeploymentMap(std::vector<MapArea> areas);

  // Parses the JSON text. INVALID_ARGUMENT names the offending entry (missing
  // name, non-finite coordinate, a name or alias used twice).
  static absl::StatusOr<DeploymentMap> Parse(absl::string_view json_text);
  // Reads and parses a file; NOT_FOUND when it cannot be read.
  static absl::StatusOr<DeploymentMap> Load(const std::string& path);

  // The area that an argument span names ("from the kitchen", "to the lounge"),
  // by whole-word match of a name or alias anywhere in the span (the longest
  // match wins); nullptr when none does.
  const MapArea* Find(absl::string_view span) const;

  const std::vector<MapArea>& areas() const { return areas_; }

 private:
  std::vector<MapArea> areas_;
};

}  // namespace session

#endif  // TTR_SERVICES_SESSION_DEPLOYMENT_MAP_H_
