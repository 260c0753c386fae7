#include "clients/scene_io.h"

#include <fstream>
#include <sstream>

#include "absl/strings/str_cat.h"

namespace clients {
namespace {

bool LooksLikeImage(const std::string& bytes) {
  return (bytes.size() > 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) ||
         (bytes.size() > 3 && static_cast<unsigned char>(bytes[0]) == 0xFF &&
          static_cast<unsigned char>(bytes[1]) == 0xD8);
}

absl::Status RegionFromJson(const nlohmann::json& json, const std::string& where,
                            ttr::v1::Region* region) {
  if (!json.is_object()) return absl::InvalidArgumentError(where + ": not an object");
  auto box = json.find("box");
  if (box == json.end() || !box->is_array() || box->size() != 4) {
    return absl::InvalidArgumentError(where + ".box: need 4 numbers [x, y, w, h]");
  }
  for (const auto& v : *box) {
    if (!v.is_number()) return absl::InvalidArgumentError(where + ".box: need 4 numbers");
  }
  ttr::v1::Box* b = region->mutable_box();
  b->set_x((*box)[0].get<float>());
  b->set_y((*box)[1].get<float>());
  b->set_w((*box)[2].get<float>());
  b->set_h((*box)[3].get<float>());
  auto caption = json.find("caption");
  if (caption == json.end() || !caption->is_string()) {
    return absl::InvalidArgumentError(where + ".caption: need a string");
  }
  region->set_caption(caption->get<std::string>());
  auto score = json.find("score");
  if (score != json.end()) {
    if (!score->is_number()) return absl::InvalidArgumentError(where + ".score: need a number");
    region->set_score(score->get<float>());
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<ttr::v1::Scene> SceneFromJson(const nlohmann::json& json) {
  ttr::v1::Scene scene;
  const nlohmann::json* regions = nullptr;
  if (json.is_array()) {
    regions = &json;
  } else if (json.is_object()) {
    auto it = json.find("regions");
    if (it == json.end() || !it->is_array()) {
      return absl::InvalidArgumentError("regions: need an array of regions");
    }
    regions = &*it;
    auto image = json.find("image");
    if (image != json.end() && image->is_object()) {
      scene.mutable_image_size()->set_width(image->value("width", 0));
      scene.mutable_image_size()->set_height(image->value("height", 0));
    }
  } else {
    return absl::InvalidArgumentError("scene: need an object or an array of regions");
  }
  ttr::v1::RegionList* list = scene.mutable_regions();
  for (size_t i = 0; i < regions->size(); ++i) {
    absl::Status s =
        RegionFromJson((*regions)[i], absl::StrCat("regions[", i, "]"), list->add_regions());
    if (!s.ok()) return s;
  }
  return scene;
}

absl::StatusOr<std::string> ReadFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot read '", path, "'"));
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

absl::StatusOr<ttr::v1::Scene> LoadSceneFile(const std::string& path) {
  absl::StatusOr<std::string> bytes = ReadFileBytes(path);
  if (!bytes.ok()) return bytes.status();
  if (LooksLikeImage(*bytes)) {
    ttr::v1::Scene scene;
    scene.set_image(*std::move(bytes));
    return scene;
  }
  nlohmann::json json = nlohmann::json::parse(*bytes, nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded()) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": neither a PNG/JPEG image nor valid JSON"));
  }
  absl::StatusOr<ttr::v1::Scene> scene = SceneFromJson(json);
  if (!scene.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": ", scene.status().message()));
  }
  return scene;
}

}  // namespace clients
