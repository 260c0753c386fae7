#include "clients/scene_io.h"

#include <fstream>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "common/region_json.h"
#include "common/status_macros.h"

namespace clients {
namespace {

bool LooksLikeImage(const std::string& bytes) {
  return (bytes.size() > 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) ||
         (bytes.size() > 3 && static_cast<unsigned char>(bytes[0]) == 0xFF &&
          static_cast<unsigned char>(bytes[1]) == 0xD8);
}

}  // namespace

absl::StatusOr<ttr::v1::Scene> SceneFromJson(const nlohmann::json& json) {
  ttr::v1::Scene scene;
  std::vector<common::JsonRegion> regions;
  if (json.is_array()) {
    TTR_ASSIGN_OR_RETURN(regions, common::RegionListFromJson(json, "regions"));
  } else if (json.is_object()) {
    TTR_ASSIGN_OR_RETURN(regions, common::RegionsField(json));
    TTR_ASSIGN_OR_RETURN(const common::JsonImageSize size, common::ImageSizeField(json));
    if (json.contains("image")) {
      scene.mutable_image_size()->set_width(size.width);
      scene.mutable_image_size()->set_height(size.height);
    }
  } else {
    return absl::InvalidArgumentError("scene: need an object or an array of regions");
  }
  ttr::v1::RegionList* list = scene.mutable_regions();
  for (const common::JsonRegion& r : regions) {
    ttr::v1::Region* region = list->add_regions();
    ttr::v1::Box* b = region->mutable_box();
    b->set_x(r.box.x);
    b->set_y(r.box.y);
    b->set_w(r.box.w);
    b->set_h(r.box.h);
    region->set_caption(r.caption);
    if (r.score.has_value()) region->set_score(*r.score);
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
