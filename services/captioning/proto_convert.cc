#include "services/captioning/proto_convert.h"

namespace captioning {

void ToProto(const DenseRegion& region, ttr::v1::Region* proto) {
  proto->mutable_box()->set_x(region.box.x);
  proto->mutable_box()->set_y(region.box.y);
  proto->mutable_box()->set_w(region.box.width);
  proto->mutable_box()->set_h(region.box.height);
  proto->set_caption(region.caption);
  proto->set_score(region.score);
}

void ToProto(const CaptionResult& result, ttr::v1::CaptionResponse* response) {
  for (const DenseRegion& r : result.regions) ToProto(r, response->add_regions());
  response->mutable_image_size()->set_width(result.width);
  response->mutable_image_size()->set_height(result.height);
}

}  // namespace captioning
