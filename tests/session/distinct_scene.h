// Test helper: scenes of N regions whose captions are all distinct and as varied
// as a captioner's ("a small red plastic cup next to the sofa"), about one in ten
// naming the cup the instruction asks for, with boxes spread over a 640 x 480
// image. Deterministic per seed; different seeds give captions never seen before
// (a cold scene for the caches). Not thread-safe to share one generator.
#ifndef TTR_TESTS_SESSION_DISTINCT_SCENE_H_
#define TTR_TESTS_SESSION_DISTINCT_SCENE_H_

#include <cstdint>
#include <string>
#include <unordered_set>

#include "ttr/v1/common.pb.h"

namespace testing_util {

inline ttr::v1::Scene DistinctCaptionScene(int regions, uint64_t seed, double cup_share = 0.1) {
  static const char* const kSizes[] = {"", "small", "large", "tiny", "big"};
  static const char* const kColours[] = {"red", "blue", "green", "yellow", "white", "black",
                                         "grey", "orange", "purple", "pink", "brown", "beige",
                                         "silver", "dark blue", "light green", "red and white"};
  static const char* const kMaterials[] = {"", "plastic", "wooden", "metal", "glass",
                                           "ceramic", "paper", "leather", "cotton"};
  static const char* const kObjects[] = {
      "book", "bottle", "box", "bowl", "plate", "lamp", "chair", "pillow", "towel", "remote",
      "phone", "laptop", "keyboard", "mouse", "plant", "vase", "jar", "can", "bag", "shoe",
      "hat", "jacket", "clock", "candle", "pen", "notebook", "basket", "tray", "spoon", "fork",
      "knife", "pan", "pot", "kettle", "toaster", "speaker", "cushion", "blanket", "folder",
      "stapler", "mug", "glass", "picture", "curtain", "shelf", "table", "sofa", "rug"};
  static const char* const kRelations[] = {"on", "near", "next to", "behind", "under", "beside",
                                           "in front of", "to the left of"};
  static const char* const kLandmarks[] = {"the table", "the shelf", "the counter", "the desk",
                                           "the sofa", "the floor", "the bed", "the window",
                                           "the sink", "the cabinet", "the wall", "the door",
                                           "the chair", "the stove", "the fridge", "a man",
                                           "the television", "a woman"};
  uint64_t state = seed * 0x9E3779B97F4A7C15ull + 0x2545F4914F6CDD1Dull;
  auto next = [&state](uint64_t n) {
    state ^= state >> 12;
    state ^= state << 25;
    state ^= state >> 27;
    return (state * 0x2545F4914F6CDD1Dull >> 11) % n;
  };
  auto pick = [&](const auto& list) { return list[next(sizeof list / sizeof list[0])]; };
  ttr::v1::Scene scene;
  scene.mutable_image_size()->set_width(640);
  scene.mutable_image_size()->set_height(480);
  auto* out = scene.mutable_regions();
  std::unordered_set<std::string> seen;
  while (out->regions_size() < regions) {
    const bool cup = next(1000) < static_cast<uint64_t>(cup_share * 1000);
    std::string caption = "a";
    for (const char* w : {pick(kSizes), pick(kColours), pick(kMaterials), cup ? "cup" : pick(kObjects)}) {
      if (*w != '\0') caption += std::string(" ") + w;
    }
    caption += std::string(" ") + pick(kRelations) + " " + pick(kLandmarks);
    if (!seen.insert(caption).second) continue;
    ttr::v1::Region* r = out->add_regions();
    r->set_caption(caption);
    const float w = 10 + next(110), h = 10 + next(110);
    r->mutable_box()->set_x(static_cast<float>(next(static_cast<uint64_t>(640 - w))));
    r->mutable_box()->set_y(static_cast<float>(next(static_cast<uint64_t>(480 - h))));
    r->mutable_box()->set_w(w);
    r->mutable_box()->set_h(h);
    r->set_score(0.3f + 0.7f * static_cast<float>(next(1000)) / 1000.0f);
  }
  return scene;
}

}  // namespace testing_util

#endif  // TTR_TESTS_SESSION_DISTINCT_SCENE_H_
