// The hand boxes of Debian's darknet sample photos (data/captioning/darknet_boxes.jsonl)
// with each photo read from <build>/testdata/darknet, for the detector tests. Records a
// test failure for a missing file. Header-only.
#ifndef TTR_TESTS_CAPTIONING_DARKNET_TRUTH_H_
#define TTR_TESTS_CAPTIONING_DARKNET_TRUTH_H_

#include <fstream>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "opencv2/imgcodecs.hpp"
#include "tests/captioning/test_paths.h"

namespace captioning_test {

struct TruthObject {
  std::string class_name;  // COCO class, e.g. "horse".
  cv::Rect2f box;
};

struct TruthPhoto {
  std::string image;  // e.g. "dog.jpg".
  int width = 0;      // As annotated.
  cv::Mat bgr;        // Empty when the file is missing (a failure is recorded).
  std::vector<TruthObject> objects;
};

inline std::vector<TruthPhoto> ReadDarknetTruth() {
  std::vector<TruthPhoto> photos;
  std::ifstream in("data/captioning/darknet_boxes.jsonl");
  EXPECT_TRUE(in.good()) << "run from the repository root";
  std::string line;
  while (std::getline(in, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    TruthPhoto p;
    p.image = j["image"].get<std::string>();
    p.width = j["width"].get<int>();
    p.bgr = cv::imread(PhotoPath(p.image));
    EXPECT_FALSE(p.bgr.empty()) << PhotoPath(p.image) << " missing; " << kSetupHint;
    for (const auto& o : j["objects"]) {
      const auto& b = o["box"];
      p.objects.push_back({o["class"].get<std::string>(), cv::Rect2f(b[0], b[1], b[2], b[3])});
    }
    photos.push_back(std::move(p));
  }
  return photos;
}

}  // namespace captioning_test

#endif  // TTR_TESTS_CAPTIONING_DARKNET_TRUTH_H_
