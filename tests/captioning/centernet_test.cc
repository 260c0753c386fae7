// The CenterNet backend: peak decoding on synthetic heat maps (a peak's box from its four
// distances, non-peaks and sub-threshold cells dropped, the runner-up class kept, the
// stride), and the real converted model on Debian's darknet photos against hand boxes
// (data/captioning/darknet_boxes.jsonl), checking only box recall (labels are measured
// by ttr-eval detection).
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "services/captioning/centernet_detector.h"
#include "tests/captioning/darknet_truth.h"
#include "tests/captioning/test_paths.h"

namespace captioning {
namespace {

// [1, h, w, c] zeros, as the converted model's NHWC outputs.
cv::Mat Nhwc(int h, int w, int c) {
  const int sizes[4] = {1, h, w, c};
  return cv::Mat(4, sizes, CV_32F, cv::Scalar(0));
}
float& At(cv::Mat& m, int y, int x, int c) {
  return m.ptr<float>()[(static_cast<size_t>(y) * m.size[2] + x) * m.size[3] + c];
}

TEST(DecodeCenterNetTest, APeakGivesItsBoxFromTheFourDistances) {
  cv::Mat heat = Nhwc(8, 10, 80), wh = Nhwc(8, 10, 4);
  // Class 17 (horse) peaks at cell (x 6, y 3) -> point (24, 12) in input pixels.
  At(heat, 3, 6, 17) = 0.6f;
  At(heat, 3, 5, 17) = 0.5f;  // a shoulder of the same peak: not a detection
  At(heat, 4, 6, 17) = 0.59f;
  At(wh, 3, 6, 0) = 10;  // left
  At(wh, 3, 6, 1) = 4;   // top
  At(wh, 3, 6, 2) = 6;   // right
  At(wh, 3, 6, 3) = 20;  // bottom
  At(wh, 3, 5, 0) = 99;  // the shoulder's distances must not be used
  std::vector<Detection> d = CenterNetDetector::DecodeCenterNet(heat, wh, 0.3f);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].class_id, 17);
  EXPECT_FLOAT_EQ(d[0].score, 0.6f);
  EXPECT_FLOAT_EQ(d[0].box.x, 24 - 10);
  EXPECT_FLOAT_EQ(d[0].box.y, 12 - 4);
  EXPECT_FLOAT_EQ(d[0].box.width, 10 + 6);
  EXPECT_FLOAT_EQ(d[0].box.height, 4 + 20);
  EXPECT_TRUE(d[0].alternatives.empty());
  // Just above the peak's value: nothing.
  EXPECT_TRUE(CenterNetDetector::DecodeCenterNet(heat, wh, 0.6001f).empty());
}

TEST(DecodeCenterNetTest, SeparatePeaksAndClassesAreSeparateDetections) {
  cv::Mat heat = Nhwc(8, 8, 80), wh = Nhwc(8, 8, 4);
  At(heat, 1, 1, 0) = 0.9f;  // person
  At(heat, 6, 6, 0) = 0.8f;  // another person, far away
  At(heat, 1, 1, 16) = 0.4f;  // dog at the first person's cell: its own peak in class 16
  At(heat, 0, 0, 0) = 0.95f;  // beats the first person's cell (neighbour): that one goes
  std::vector<Detection> d = CenterNetDetector::DecodeCenterNet(heat, wh, 0.3f);
  ASSERT_EQ(d.size(), 3u);
  // Row-major cell order, then class.
  EXPECT_EQ(d[0].class_id, 0);
  EXPECT_FLOAT_EQ(d[0].score, 0.95f);
  EXPECT_EQ(d[1].class_id, 16);
  EXPECT_FLOAT_EQ(d[1].box.x, 4);  // cell (1, 1) -> point (4, 4), zero distances
  EXPECT_FLOAT_EQ(d[1].box.y, 4);
  EXPECT_EQ(d[2].class_id, 0);
  EXPECT_FLOAT_EQ(d[2].score, 0.8f);
  EXPECT_FLOAT_EQ(d[2].box.x, 24);
}

TEST(DecodeCenterNetTest, TheCellsRunnerUpClassIsAnAlternative) {
  cv::Mat heat = Nhwc(4, 4, 80), wh = Nhwc(4, 4, 4);
  At(heat, 2, 2, 19) = 0.5f;   // cow
  At(heat, 2, 2, 17) = 0.35f;  // horse, same cell
  At(heat, 2, 2, 18) = 0.2f;   // sheep
  std::vector<Detection> d = CenterNetDetector::DecodeCenterNet(heat, wh, 0.45f, 0.3f);
  ASSERT_EQ(d.size(), 1u);  // the horse is below the score threshold
  ASSERT_EQ(d[0].alternatives.size(), 1u);
  EXPECT_EQ(d[0].alternatives[0].class_id, 17);
  EXPECT_FLOAT_EQ(d[0].alternatives[0].score, 0.35f);
  EXPECT_TRUE(CenterNetDetector::DecodeCenterNet(heat, wh, 0.45f, 0.36f)[0].alternatives.empty());
}

TEST(DecodeCenterNetTest, MismatchedShapesDecodeToNothing) {
  cv::Mat heat = Nhwc(4, 4, 80);
  At(heat, 1, 1, 3) = 0.9f;
  EXPECT_TRUE(CenterNetDetector::DecodeCenterNet(heat, Nhwc(4, 5, 4), 0.3f).empty());
  EXPECT_TRUE(CenterNetDetector::DecodeCenterNet(heat, Nhwc(4, 4, 2), 0.3f).empty());
  EXPECT_EQ(CenterNetDetector::DecodeCenterNet(heat, Nhwc(4, 4, 4), 0.3f).size(), 1u);
}

TEST(CenterNetDetectorTest, MissingModelIsNotFound) {
  DetectorOptions options;
  options.kind = "centernet";
  options.model_path = "/nonexistent/centernet.onnx";
  auto d = NewDetector(options);
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.status().code(), absl::StatusCode::kNotFound);
  EXPECT_NE(d.status().message().find("/nonexistent/centernet.onnx"), std::string::npos);
}

TEST(CenterNetDetectorTest, FindsTheMainObjectBoxesOfTheDarknetPhotos) {
  DetectorOptions options;
  options.kind = "centernet";
  options.model_path = captioning_test::BuildDir() + "/models/centernet.onnx";
  auto detector = NewDetector(options);
  ASSERT_TRUE(detector.ok()) << detector.status() << "; " << captioning_test::kSetupHint;
  EXPECT_EQ((*detector)->Name(), "centernet");
  int objects = 0, found = 0;
  for (const captioning_test::TruthPhoto& truth : captioning_test::ReadDarknetTruth()) {
    ASSERT_FALSE(truth.bgr.empty());
    auto detections = (*detector)->Detect(truth.bgr);
    ASSERT_TRUE(detections.ok()) << detections.status();
    for (const captioning_test::TruthObject& object : truth.objects) {
      ++objects;
      float best = 0;
      for (const Detection& d : *detections) best = std::max(best, BoxIou(d.box, object.box));
      std::cout << "  " << truth.image << " " << object.class_name << ": best IoU " << best
                << "\n";
      if (best >= 0.5f) ++found;
    }
  }
  std::cout << "darknet photos (CenterNet): " << found << "/" << objects << " boxes\n";
  EXPECT_GE(found, objects - 2);
}

}  // namespace
}  // namespace captioning
