// Reading scenes for the clients: a regions file in the DESIGN.md layout
// ({"image": {"width", "height"}, "regions": [{"box": [x, y, w, h], "caption", "score"}]},
// also accepted as a bare array of regions or one ambiguity-dataset line) or an
// encoded image (PNG/JPEG, sent as bytes). Thread-safe (no shared state).
#ifndef TTR_CLIENTS_SCENE_IO_H_
#define TTR_CLIENTS_SCENE_IO_H_

#include <string>

#include <nlohmann/json.hpp>

#include "absl/status/statusor.h"
#include "ttr/v1/common.pb.h"

namespace clients {

// A scene from parsed JSON in one of the layouts above, read by common/region_json.h.
// INVALID_ARGUMENT names the offending field (e.g. "regions[3].box: w must be > 0 (got 0)").
absl::StatusOr<ttr::v1::Scene> SceneFromJson(const nlohmann::json& json);

// A scene from a file: PNG/JPEG bytes (by signature) become Scene.image, anything
// else is parsed as JSON regions. NOT_FOUND when the file cannot be read.
absl::StatusOr<ttr::v1::Scene> LoadSceneFile(const std::string& path);

// The whole file as bytes. NOT_FOUND when it cannot be read.
absl::StatusOr<std::string> ReadFileBytes(const std::string& path);

}  // namespace clients

#endif  // TTR_CLIENTS_SCENE_IO_H_
