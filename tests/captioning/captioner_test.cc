// Dense captions: attributes and relations from detections, caption wording and box
// variants, max_regions handling, and the unavailable-detector path.
#include "services/captioning/captioner.h"

#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "opencv2/imgcodecs.hpp"
#include "opencv2/imgproc.hpp"
#include "tests/captioning/fake_detector.h"

namespace captioning {
namespace {

using captioning_test::Det;
using captioning_test::FakeDetector;
using testing::ElementsAre;

constexpr int kPerson = 0, kBicycle = 1, kHorse = 17, kDog = 16, kCow = 19, kCup = 41, kTable = 60,
              kBed = 59;

std::vector<std::string> Captions(const std::vector<DenseRegion>& regions) {
  std::vector<std::string> out;
  for (const DenseRegion& r : regions) out.push_back(r.caption);
  return out;
}

TEST(ArticleTest, UsesAnBeforeVowels) {
  EXPECT_STREQ(Article("orange cup"), "an");
  EXPECT_STREQ(Article("red cup"), "a");
  EXPECT_STREQ(Article(""), "a");
}

TEST(ComposeCaptionsTest, WritesVisualGenomeStyleVariants) {
  ObjectDescription o;
  o.detection = Det(kCup, 100, 100, 50, 60, 0.8f);
  o.name = "cup";
  o.colour = "red";
  o.relation = "on the dining table";
  o.side = "on the left";
  const std::vector<DenseRegion> r = ComposeCaptions(o, cv::Size(640, 480), CaptionerOptions());
  EXPECT_THAT(Captions(r), ElementsAre("a red cup on the dining table", "the cup is red",
                                       "red cup", "the cup on the left"));
  // Scores fall per variant; boxes differ slightly but overlap strongly.
  EXPECT_FLOAT_EQ(r[0].score, 0.8f);
  for (size_t k = 1; k < r.size(); ++k) {
    EXPECT_LT(r[k].score, r[k - 1].score);
    EXPECT_NE(r[k].box, r[0].box);
    EXPECT_GT(BoxIou(r[k].box, r[0].box), 0.85f);
  }
}

TEST(ComposeCaptionsTest, WithoutAttributesStillGivesSeveralCaptions) {
  ObjectDescription o;
  o.detection = Det(kPerson, 10, 10, 50, 100, 0.6f);
  o.name = "person";
  const std::vector<DenseRegion> r = ComposeCaptions(o, cv::Size(640, 480), CaptionerOptions());
  EXPECT_THAT(Captions(r), ElementsAre("a person", "person", "the person"));
}

TEST(ComposeCaptionsTest, SizeAndTwoColourWording) {
  ObjectDescription o;
  o.detection = Det(kCup, 10, 10, 50, 50, 0.6f);
  o.name = "cup";
  o.colour = "red and white";
  o.size = "large";
  CaptionerOptions options;
  options.captions_per_object = 10;
  EXPECT_THAT(Captions(ComposeCaptions(o, cv::Size(640, 480), options)),
              ElementsAre("a large red and white cup", "the cup is red and white",
                          "red and white cup", "the cup is large"));
  options.captions_per_object = 2;
  EXPECT_EQ(ComposeCaptions(o, cv::Size(640, 480), options).size(), 2u);
}

TEST(DescribeObjectsTest, FindsSupportNeighbourAndSide) {
  cv::Mat image(480, 640, CV_8UC3, cv::Scalar(128, 128, 128));
  const std::vector<Detection> d = {
      Det(kCup, 300, 180, 40, 50, 0.9f),    // base at y=230, inside the table's top part
      Det(kTable, 150, 200, 400, 200, 0.8f),
      Det(kDog, 20, 300, 100, 90, 0.7f),    // left, beside the table's leg? no vertical gap
      Det(kBed, 560, 250, 80, 150, 0.6f),
  };
  const std::vector<ObjectDescription> o = DescribeObjects(image, d, CaptionerOptions());
  EXPECT_EQ(o[0].relation, "on the dining table");
  EXPECT_EQ(o[0].side, "");
  EXPECT_EQ(o[2].relation, "next to the dining table");
  EXPECT_EQ(o[2].side, "on the left");
  EXPECT_EQ(o[3].side, "on the right");
}

TEST(DescribeObjectsTest, PeopleRideHorsesButCupsDoNot) {
  cv::Mat image(480, 640, CV_8UC3, cv::Scalar(128, 128, 128));
  const std::vector<Detection> d = {Det(kPerson, 300, 100, 60, 180, 0.9f),
                                    Det(kHorse, 250, 200, 200, 200, 0.8f),
                                    Det(kCup, 330, 150, 10, 100, 0.5f)};
  const std::vector<ObjectDescription> o = DescribeObjects(image, d, CaptionerOptions());
  EXPECT_EQ(o[0].relation, "on the horse");
  EXPECT_NE(o[2].relation, "on the horse");
}

TEST(DescribeObjectsTest, LoneObjectSizeFollowsTheClassUsualSize) {
  cv::Mat image(400, 400, CV_8UC3, cv::Scalar(128, 128, 128));
  CaptionerOptions options;
  // Cup usual area 2% of the image (3200 px here): 4x = 12800 px is the "large" edge.
  EXPECT_EQ(DescribeObjects(image, {Det(kCup, 0, 0, 100, 129, 0.9f)}, options)[0].size, "large");
  EXPECT_EQ(DescribeObjects(image, {Det(kCup, 0, 0, 100, 127, 0.9f)}, options)[0].size, "");
  // Bicycle usual area 8% (12800 px): 0.1x = 1280 px is the "small" edge.
  EXPECT_EQ(DescribeObjects(image, {Det(kBicycle, 0, 0, 20, 63, 0.9f)}, options)[0].size, "small");
  EXPECT_EQ(DescribeObjects(image, {Det(kBicycle, 0, 0, 20, 65, 0.9f)}, options)[0].size, "");
}

TEST(DescribeObjectsTest, SeveralOfAClassAreSizedAgainstEachOther) {
  cv::Mat image(400, 400, CV_8UC3, cv::Scalar(128, 128, 128));
  CaptionerOptions options;
  const std::vector<ObjectDescription> apart = DescribeObjects(
      image, {Det(kCup, 0, 0, 10, 10, 0.9f), Det(kCup, 200, 0, 10, 20, 0.9f),
              Det(kCup, 100, 0, 10, 15, 0.9f)}, options);
  EXPECT_EQ(apart[0].size, "small");  // 100 px vs 200 px: exactly 2x
  EXPECT_EQ(apart[1].size, "large");
  EXPECT_EQ(apart[2].size, "");
  const std::vector<ObjectDescription> close = DescribeObjects(
      image, {Det(kCup, 0, 0, 10, 10, 0.9f), Det(kCup, 200, 0, 10, 19, 0.9f)}, options);
  EXPECT_EQ(close[0].size, "");
  EXPECT_EQ(close[1].size, "");
}

TEST(LikelyOtherNamesTest, CloseOrLowScoresNameTheRunnerUp) {
  CaptionerOptions options;  // close_ratio 0.6, uncertain_score 0.45, low_score_ratio 0.35
  Detection d = Det(kHorse, 0, 0, 100, 100, 0.6f);
  d.alternatives = {{kCow, 0.5f}, {kDog, 0.1f}};
  std::vector<LikelyName> names = LikelyOtherNames(d, options);
  ASSERT_EQ(names.size(), 1u);
  EXPECT_EQ(names[0].name, "cow");
  EXPECT_FLOAT_EQ(names[0].score, 0.5f);
  d.alternatives = {{kCow, 0.3f}};  // 0.3 < 0.6 * 0.6: the horse is sure enough
  EXPECT_TRUE(LikelyOtherNames(d, options).empty());
  d.score = 0.42f;  // a low score: 0.3 >= 0.35 * 0.42, so the cow is likely too
  EXPECT_EQ(LikelyOtherNames(d, options).size(), 1u);
}

TEST(CaptionerTest, TwoCloseClassesGetCaptionsForBothOnTheSameBox) {
  cv::Mat image(480, 640, CV_8UC3, cv::Scalar(40, 120, 40));
  cv::rectangle(image, cv::Rect(300, 200, 120, 90), cv::Scalar(245, 245, 245), cv::FILLED);
  Detection d = Det(kCow, 300, 200, 120, 90, 0.55f);
  d.alternatives = {{kHorse, 0.5f}};
  FakeDetector detector({d});
  Captioner captioner(&detector, CaptionerOptions());
  auto result = captioner.CaptionDecoded(image, 0);
  ASSERT_TRUE(result.ok()) << result.status();
  std::vector<const DenseRegion*> cows, horses;
  for (const DenseRegion& r : result->regions) {
    if (r.caption.find("cow") != std::string::npos) cows.push_back(&r);
    if (r.caption.find("horse") != std::string::npos) horses.push_back(&r);
  }
  ASSERT_FALSE(cows.empty());
  ASSERT_EQ(horses.size(), 2u);
  EXPECT_EQ(horses[0]->caption, "a white horse");
  EXPECT_EQ(horses[1]->caption, "white horse");
  EXPECT_EQ(cows[0]->caption, "a white cow");
  EXPECT_FLOAT_EQ(horses[0]->score, 0.5f);  // each name with its own score
  EXPECT_FLOAT_EQ(cows[0]->score, 0.55f);
  EXPECT_EQ(horses[0]->box, cows[0]->box);  // the same box: one object, two names
}

TEST(CaptionerTest, NoCaptionBelowTheCalibratedScore) {
  cv::Mat image(480, 640, CV_8UC3, cv::Scalar(128, 128, 128));
  FakeDetector detector({Det(kCup, 10, 10, 50, 50, 0.39f), Det(kDog, 300, 200, 100, 100, 0.41f)});
  Captioner captioner(&detector, CaptionerOptions());  // min_caption_score 0.40
  auto result = captioner.CaptionDecoded(image, 0);
  ASSERT_TRUE(result.ok());
  ASSERT_FALSE(result->regions.empty());
  for (const DenseRegion& r : result->regions) {
    EXPECT_EQ(r.caption.find("cup"), std::string::npos) << r.caption;
  }
}

std::string RedCupPng() {
  cv::Mat image(480, 640, CV_8UC3, cv::Scalar(235, 235, 235));
  cv::rectangle(image, cv::Rect(60, 200, 60, 80), cv::Scalar(30, 30, 210), cv::FILLED);
  std::vector<unsigned char> png;
  cv::imencode(".png", image, png);
  return std::string(png.begin(), png.end());
}

TEST(CaptionerTest, CaptionsAnImageFromMeasuredPixels) {
  FakeDetector detector({Det(kCup, 55, 195, 70, 90, 0.8f)});
  Captioner captioner(&detector, CaptionerOptions());
  auto result = captioner.CaptionImage("scene.image", RedCupPng(), 0);
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_EQ(result->width, 640);
  EXPECT_EQ(result->height, 480);
  EXPECT_THAT(Captions(result->regions),
              ElementsAre("a red cup on the left", "the cup is red", "red cup", "cup on the left"));
  EXPECT_EQ(captioner.Name(), "fake+attributes");
}

TEST(CaptionerTest, MaxRegionsLimitsAndValidates) {
  FakeDetector detector({Det(kCup, 55, 195, 70, 90, 0.8f)});
  Captioner captioner(&detector, CaptionerOptions());
  auto two = captioner.CaptionImage("scene.image", RedCupPng(), 2);
  ASSERT_TRUE(two.ok());
  EXPECT_EQ(two->regions.size(), 2u);
  EXPECT_EQ(captioner.CaptionImage("scene.image", RedCupPng(), -1).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_TRUE(captioner.EffectiveMaxRegions(10000).ok());
  EXPECT_EQ(captioner.EffectiveMaxRegions(10001).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(*captioner.EffectiveMaxRegions(0), CaptionerOptions().default_max_regions);
}

TEST(CaptionerTest, BadImageIsInvalidArgument) {
  FakeDetector detector({});
  Captioner captioner(&detector, CaptionerOptions());
  EXPECT_EQ(captioner.CaptionImage("scene.image", "GIF89a....", 0).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(CaptionerTest, MissingDetectorIsFailedPreconditionNamingTheModel) {
  Captioner captioner(nullptr, CaptionerOptions(), "detector model /x/nanodet.onnx not found");
  auto r = captioner.CaptionImage("scene.image", RedCupPng(), 0);
  EXPECT_EQ(r.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(std::string(r.status().message()), testing::HasSubstr("/x/nanodet.onnx"));
  EXPECT_EQ(captioner.Name(), "unavailable");
}

}  // namespace
}  // namespace captioning
