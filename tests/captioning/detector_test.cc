// The NanoDet detector: box decoding and NMS on hand-made head outputs (exact values
// either side of thresholds), loader errors, and the real model on Debian's darknet
// sample photos against hand-annotated boxes (data/captioning/darknet_boxes.jsonl).
#include <fstream>
#include <map>
#include <set>
#include <thread>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "opencv2/imgcodecs.hpp"
#include "services/captioning/coco_classes.h"
#include "services/captioning/opencv_dnn_detector.h"
#include "tests/captioning/darknet_truth.h"
#include "tests/captioning/fake_detector.h"
#include "tests/captioning/test_paths.h"

namespace captioning {
namespace {

using captioning_test::Det;

TEST(BoxIouTest, ComputesOverlap) {
  EXPECT_FLOAT_EQ(BoxIou({0, 0, 10, 10}, {0, 0, 10, 10}), 1.0f);
  EXPECT_FLOAT_EQ(BoxIou({0, 0, 10, 10}, {5, 0, 10, 10}), 50.0f / 150.0f);
  EXPECT_FLOAT_EQ(BoxIou({0, 0, 10, 10}, {20, 20, 5, 5}), 0.0f);
  EXPECT_FLOAT_EQ(BoxIou({0, 0, 0, 0}, {0, 0, 0, 0}), 0.0f);
}

TEST(NonMaxSuppressionTest, SuppressesSameClassAboveThresholdOnly) {
  // IoU of these two boxes is 50/150 = 0.333.
  std::vector<Detection> d = {Det(1, 0, 0, 10, 10, 0.9f), Det(1, 5, 0, 10, 10, 0.8f)};
  EXPECT_EQ(NonMaxSuppression(d, 0.33f, 10).size(), 1u);  // 0.333 > 0.33: suppressed
  EXPECT_EQ(NonMaxSuppression(d, 0.34f, 10).size(), 2u);  // 0.333 <= 0.34: kept
}

TEST(NonMaxSuppressionTest, KeepsOtherClassesAndOrdersByScore) {
  std::vector<Detection> d = {Det(2, 0, 0, 10, 10, 0.5f), Det(1, 0, 0, 10, 10, 0.9f),
                              Det(1, 0, 0, 10, 10, 0.7f)};
  std::vector<Detection> kept = NonMaxSuppression(d, 0.6f, 10);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].class_id, 1);
  EXPECT_FLOAT_EQ(kept[0].score, 0.9f);
  EXPECT_EQ(kept[1].class_id, 2);
  EXPECT_EQ(NonMaxSuppression(d, 0.6f, 1).size(), 1u);
}

TEST(MergeSameObjectTest, OtherClassesOnTheSameBoxBecomeAlternatives) {
  // A horse also detected as a cow (IoU 0.9) and as a sheep at its point; a cow far away.
  Detection horse = Det(17, 0, 0, 100, 100, 0.6f);
  horse.alternatives = {{18, 0.3f}};
  Detection cow = Det(19, 0, 0, 100, 90, 0.5f);
  cow.alternatives = {{17, 0.45f}, {18, 0.4f}};
  const std::vector<Detection> merged =
      MergeSameObject({cow, horse, Det(19, 300, 0, 50, 50, 0.7f)}, 0.7f);
  ASSERT_EQ(merged.size(), 2u);
  EXPECT_EQ(merged[0].class_id, 19);  // the far cow, best score first
  EXPECT_TRUE(merged[0].alternatives.empty());
  EXPECT_EQ(merged[1].class_id, 17);
  ASSERT_EQ(merged[1].alternatives.size(), 2u);
  EXPECT_EQ(merged[1].alternatives[0].class_id, 19);  // cow 0.5, then sheep at its best, 0.4
  EXPECT_FLOAT_EQ(merged[1].alternatives[0].score, 0.5f);
  EXPECT_EQ(merged[1].alternatives[1].class_id, 18);
  EXPECT_FLOAT_EQ(merged[1].alternatives[1].score, 0.4f);
  // Below the IoU: two objects.
  EXPECT_EQ(MergeSameObject({horse, Det(19, 50, 0, 100, 100, 0.5f)}, 0.7f).size(), 2u);
}

// Head outputs for a 64x64 input: strides 8/16/32 -> 8x8, 4x4, 2x2 points.
std::vector<cv::Mat> EmptyHead() {
  std::vector<cv::Mat> outs;
  for (int n : {64, 16, 4}) outs.push_back(cv::Mat::zeros(n, 80, CV_32F));
  for (int n : {64, 16, 4}) outs.push_back(cv::Mat::zeros(n, 44, CV_32F));
  return outs;
}

TEST(DecodeHeadTest, DecodesDistributionDistancesAtTheRightPoint) {
  std::vector<cv::Mat> outs = EmptyHead();
  // Stride 16, point (x=1, y=2) -> row 9, centre (24, 40); class 41 (cup) score 0.5.
  outs[1].at<float>(9, 41) = 0.5f;
  float* logits = outs[4].ptr<float>(9);
  // Sides l, t, r, b peaked at bins 1, 2, 0, 3 (logit 30: softmax is one-hot to 1e-12).
  const int peaks[4] = {1, 2, 0, 3};
  for (int side = 0; side < 4; ++side) logits[side * 11 + peaks[side]] = 30.0f;
  std::vector<Detection> d = OpenCvDnnDetector::DecodeHead(outs, 64, 0.5f);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].class_id, 41);
  EXPECT_NEAR(d[0].box.x, 24 - 16, 1e-3);
  EXPECT_NEAR(d[0].box.y, 40 - 32, 1e-3);
  EXPECT_NEAR(d[0].box.width, 16 + 0, 1e-3);
  EXPECT_NEAR(d[0].box.height, 32 + 48, 1e-3);
  EXPECT_TRUE(d[0].alternatives.empty());  // no runner-up above the default floor
  // Just below the threshold: nothing.
  EXPECT_TRUE(OpenCvDnnDetector::DecodeHead(outs, 64, 0.5001f).empty());
  // A runner-up class at the point is kept from alternative_min_score.
  outs[1].at<float>(9, 45) = 0.3f;
  d = OpenCvDnnDetector::DecodeHead(outs, 64, 0.5f, 0.2f);
  ASSERT_EQ(d.size(), 1u);
  ASSERT_EQ(d[0].alternatives.size(), 1u);
  EXPECT_EQ(d[0].alternatives[0].class_id, 45);
  EXPECT_FLOAT_EQ(d[0].alternatives[0].score, 0.3f);
  EXPECT_TRUE(OpenCvDnnDetector::DecodeHead(outs, 64, 0.5f, 0.31f)[0].alternatives.empty());
}

TEST(DecodeHeadTest, UniformLogitsGiveTheMeanBin) {
  std::vector<cv::Mat> outs = EmptyHead();
  outs[0].at<float>(0, 0) = 0.9f;  // stride 8, point (0, 0), centre (4, 4)
  std::vector<Detection> d = OpenCvDnnDetector::DecodeHead(outs, 64, 0.35f);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NEAR(d[0].box.x, 4 - 5 * 8, 1e-3);  // mean of bins 0..10 is 5
  EXPECT_NEAR(d[0].box.width, 10 * 8, 1e-3);
}

TEST(DecodeHeadTest, RowsFollowTheInputWidthForNonSquareInputs) {
  // 64 wide x 32 high: stride 8 -> 8 x 4 points, stride 16 -> 4 x 2, stride 32 -> 2 x 1.
  std::vector<cv::Mat> outs;
  for (int n : {32, 8, 2}) outs.push_back(cv::Mat::zeros(n, 80, CV_32F));
  for (int n : {32, 8, 2}) outs.push_back(cv::Mat::zeros(n, 44, CV_32F));
  outs[0].at<float>(13, 2) = 0.7f;  // row 13 = y 1, x 5 -> centre (44, 12)
  std::vector<Detection> d = OpenCvDnnDetector::DecodeHead(outs, 64, 0.35f);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].class_id, 2);
  EXPECT_NEAR(d[0].box.x + d[0].box.width / 2, 44, 1e-3);
  EXPECT_NEAR(d[0].box.y + d[0].box.height / 2, 12, 1e-3);
}

TEST(NewDetectorTest, MissingModelIsNotFoundNamingThePath) {
  DetectorOptions options;
  options.model_path = "/nonexistent/nanodet.onnx";
  auto d = NewDetector(options);
  EXPECT_EQ(d.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(std::string(d.status().message()), testing::HasSubstr("/nonexistent/nanodet.onnx"));
}

TEST(NewDetectorTest, UnknownKindAndBackendAreInvalid) {
  DetectorOptions options;
  options.model_path = captioning_test::ModelPath();
  options.kind = "yolo9000";
  EXPECT_EQ(NewDetector(options).status().code(), absl::StatusCode::kInvalidArgument);
  options.kind = "nanodet";
  options.dnn_backend = "tpu";
  EXPECT_EQ(NewDetector(options).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(NewDetectorTest, CorruptModelIsDataLoss) {
  const std::string path = testing::TempDir() + "/corrupt.onnx";
  std::ofstream(path) << "not an onnx file";
  DetectorOptions options;
  options.model_path = path;
  EXPECT_EQ(NewDetector(options).status().code(), absl::StatusCode::kDataLoss);
}

TEST(OpenCvDnnDetectorTest, RejectsEmptyImage) {
  DetectorOptions options;
  options.model_path = captioning_test::ModelPath();
  auto d = NewDetector(options);
  ASSERT_TRUE(d.ok()) << d.status() << "; " << captioning_test::kSetupHint;
  EXPECT_EQ((*d)->Detect(cv::Mat()).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(OpenCvDnnDetectorTest, OddImageShapesRunWithoutFailing) {
  DetectorOptions options;
  options.model_path = captioning_test::ModelPath();
  auto detector = NewDetector(options);
  ASSERT_TRUE(detector.ok()) << detector.status() << "; " << captioning_test::kSetupHint;
  for (const cv::Size size : {cv::Size(1, 1), cv::Size(3, 1000), cv::Size(1000, 3),
                              cv::Size(33, 65), cv::Size(2000, 1500)}) {
    cv::Mat image(size, CV_8UC3, cv::Scalar(30, 160, 220));
    auto d = (*detector)->Detect(image);
    ASSERT_TRUE(d.ok()) << size << ": " << d.status();
    for (const Detection& x : *d) {
      EXPECT_GE(x.box.x, 0);
      EXPECT_LE(x.box.x + x.box.width, size.width + 1e-3);
    }
  }
}

TEST(OpenCvDnnDetectorTest, ConcurrentCallsGiveTheSameDetections) {
  DetectorOptions options;
  options.model_path = captioning_test::ModelPath();
  auto detector = NewDetector(options);
  ASSERT_TRUE(detector.ok()) << detector.status() << "; " << captioning_test::kSetupHint;
  cv::Mat image = cv::imread(captioning_test::PhotoPath("person.jpg"));
  ASSERT_FALSE(image.empty()) << captioning_test::kSetupHint;
  auto reference = (*detector)->Detect(image);
  ASSERT_TRUE(reference.ok());
  std::vector<std::vector<Detection>> results(3);
  std::vector<std::thread> threads;
  for (auto& r : results) {
    threads.emplace_back([&detector, &image, &r] { r = *(*detector)->Detect(image); });
  }
  for (auto& t : threads) t.join();
  for (const auto& r : results) {
    ASSERT_EQ(r.size(), reference->size());
    for (size_t i = 0; i < r.size(); ++i) {
      EXPECT_EQ(r[i].class_id, (*reference)[i].class_id);
      EXPECT_FLOAT_EQ(r[i].score, (*reference)[i].score);
    }
  }
}

// Classes the detector may confuse with the truth and still count ("near classes").
const std::map<std::string, std::set<std::string>>& NearClasses() {
  static const auto* near = new std::map<std::string, std::set<std::string>>{
      {"horse", {"horse", "cow", "sheep", "zebra"}},
      {"dog", {"dog", "cat", "sheep", "bear"}},
      {"truck", {"truck", "car", "bus"}},
      {"bicycle", {"bicycle", "motorcycle"}},
      {"person", {"person"}},
  };
  return *near;
}

TEST(OpenCvDnnDetectorTest, FindsTheMainObjectsOfTheDarknetPhotos) {
  DetectorOptions options;
  options.model_path = captioning_test::ModelPath();
  auto detector = NewDetector(options);
  ASSERT_TRUE(detector.ok()) << detector.status() << "; " << captioning_test::kSetupHint;
  int photos = 0, objects = 0, found = 0;
  for (const captioning_test::TruthPhoto& truth : captioning_test::ReadDarknetTruth()) {
    ASSERT_FALSE(truth.bgr.empty());
    ASSERT_EQ(truth.bgr.cols, truth.width);
    ++photos;
    auto detections = (*detector)->Detect(truth.bgr);
    ASSERT_TRUE(detections.ok()) << detections.status();
    for (const captioning_test::TruthObject& object : truth.objects) {
      ++objects;
      const std::set<std::string>& ok_names = NearClasses().at(object.class_name);
      float best_iou = 0;
      std::string best_name = "(none)";
      for (const Detection& d : *detections) {
        const std::string name = CocoClassAt(d.class_id).name;
        if (ok_names.count(name) && BoxIou(d.box, object.box) > best_iou) {
          best_iou = BoxIou(d.box, object.box);
          best_name = name;
        }
      }
      std::cout << "  " << truth.image << " " << object.class_name << ": " << best_name
                << " IoU " << best_iou << "\n";
      EXPECT_GE(best_iou, 0.5f) << truth.image << " " << object.class_name;
      if (best_iou >= 0.5f) ++found;
    }
  }
  EXPECT_EQ(photos, 3);
  std::cout << "darknet photos: " << found << "/" << objects << " main objects found\n";
}

}  // namespace
}  // namespace captioning
