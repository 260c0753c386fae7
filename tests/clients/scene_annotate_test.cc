// Scene files for the clients and the annotated picture for operators.
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "clients/annotate.h"
#include "clients/scene_io.h"

namespace {

using ::testing::HasSubstr;

TEST(SceneFromJsonTest, ReadsTheDesignLayout) {
  auto scene = clients::SceneFromJson(nlohmann::json::parse(
      R"({"image": {"width": 640, "height": 480},
          "regions": [{"box": [12, 40, 120, 88], "caption": "a blue plastic cup", "score": 0.91}]})"));
  ASSERT_TRUE(scene.ok()) << scene.status();
  EXPECT_EQ(scene->image_size().width(), 640);
  ASSERT_EQ(scene->regions().regions_size(), 1);
  const ttr::v1::Region& r = scene->regions().regions(0);
  EXPECT_EQ(r.caption(), "a blue plastic cup");
  EXPECT_FLOAT_EQ(r.box().w(), 120);
  EXPECT_FLOAT_EQ(r.score(), 0.91f);
}

TEST(SceneFromJsonTest, AcceptsABareArrayOfRegions) {
  auto scene = clients::SceneFromJson(
      nlohmann::json::parse(R"([{"box": [0, 0, 10, 10], "caption": "a cup"}])"));
  ASSERT_TRUE(scene.ok());
  EXPECT_FALSE(scene->regions().regions(0).has_score());
}

TEST(SceneFromJsonTest, NamesTheBadField) {
  auto message = [](const std::string& json) {
    return std::string(clients::SceneFromJson(nlohmann::json::parse(json)).status().message());
  };
  auto bad_box = clients::SceneFromJson(nlohmann::json::parse(
      R"({"regions": [{"box": [0, 0, 1, 1], "caption": "a"}, {"box": [0, 0, 1], "caption": "b"}]})"));
  EXPECT_EQ(bad_box.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(std::string(bad_box.status().message()), "regions[1].box: not 4 numbers [x, y, w, h]");
  EXPECT_EQ(message(R"([{"box": [0, 0, 1, 1], "caption": 3}])"), "regions[0].caption: not a string");
  EXPECT_EQ(message(R"([{"box": [0, 0, 0, 1], "caption": "a"}])"),
            "regions[0].box: w must be > 0 (got 0)");
  EXPECT_EQ(message(R"({"image": {}})"), "regions: missing");
  EXPECT_EQ(message(R"({"image": {"width": "640"}, "regions": []})"), "image.width: not an integer");
}

TEST(LoadSceneFileTest, TellsImagesFromRegionsAndReportsMissingFiles) {
  const std::string png = ::testing::TempDir() + "/scene.png";
  cv::imwrite(png, cv::Mat(20, 30, CV_8UC3, cv::Scalar(1, 2, 3)));
  auto image = clients::LoadSceneFile(png);
  ASSERT_TRUE(image.ok()) << image.status();
  EXPECT_TRUE(image->has_image());
  auto regions = clients::LoadSceneFile("tests/clients/testdata/two_cups.json");
  ASSERT_TRUE(regions.ok()) << regions.status();
  EXPECT_EQ(regions->regions().regions_size(), 3);
  EXPECT_EQ(clients::LoadSceneFile("/nonexistent/scene.json").status().code(),
            absl::StatusCode::kNotFound);
  const std::string junk = ::testing::TempDir() + "/junk.json";
  std::ofstream(junk) << "{not json";
  EXPECT_EQ(clients::LoadSceneFile(junk).status().code(), absl::StatusCode::kInvalidArgument);
}

ttr::v1::ResolveResponse PlanOn(const ttr::v1::Box& box) {
  ttr::v1::ResolveResponse response;
  response.set_state(ttr::v1::AMBIGUITY_STATE_NQ);
  ttr::v1::Candidate* c = response.add_candidates();
  *c->mutable_box() = box;
  c->set_caption("red cup");
  ttr::v1::ActionArgument* arg = response.mutable_plan()->add_actions()->add_arguments();
  *arg->mutable_object() = *c;
  return response;
}

TEST(AnnotateTest, DrawsTheChosenObjectInGreenOnARegionsCanvas) {
  auto scene = clients::LoadSceneFile("tests/clients/testdata/two_cups.json");
  ASSERT_TRUE(scene.ok());
  auto canvas = clients::RenderAnnotation(*scene, PlanOn(scene->regions().regions(0).box()));
  ASSERT_TRUE(canvas.ok()) << canvas.status();
  EXPECT_EQ(canvas->cols, 640);
  EXPECT_EQ(canvas->rows, 480 + 48);  // The header band on top.
  // Box [80, 220, 50, 60]: its left edge at x=80, y=220+48+30 is the chosen green.
  const cv::Vec3b edge = canvas->at<cv::Vec3b>(220 + 48 + 30, 80);
  EXPECT_EQ(edge, cv::Vec3b(0, 170, 0));
  // Inside the box the canvas stays white.
  EXPECT_EQ(canvas->at<cv::Vec3b>(220 + 48 + 30, 105), cv::Vec3b(255, 255, 255));
}

TEST(AnnotateTest, WithoutAPlanNothingIsChosen) {
  ttr::v1::ResolveResponse response;
  response.mutable_question()->set_text("which one?");
  EXPECT_FALSE(clients::ChosenObject(response).has_value());
  EXPECT_TRUE(clients::ChosenObject(PlanOn(ttr::v1::Box())).has_value());
}

TEST(AnnotateTest, DecodesImagesAndRejectsUndecodableOnes) {
  ttr::v1::Scene scene;
  std::vector<uchar> png;
  cv::imencode(".png", cv::Mat(100, 200, CV_8UC3, cv::Scalar(0, 0, 0)), png);
  scene.set_image(std::string(png.begin(), png.end()));
  auto canvas = clients::RenderAnnotation(scene, ttr::v1::ResolveResponse());
  ASSERT_TRUE(canvas.ok());
  EXPECT_EQ(canvas->cols, 480);  // At least wide enough for the header text.
  EXPECT_EQ(canvas->rows, 148);
  scene.set_image("not an image");
  EXPECT_EQ(clients::RenderAnnotation(scene, ttr::v1::ResolveResponse()).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(AnnotateTest, WriteReportsAnUnwritablePath) {
  auto scene = clients::LoadSceneFile("tests/clients/testdata/two_cups.json");
  ASSERT_TRUE(scene.ok());
  EXPECT_EQ(clients::WriteAnnotation(*scene, ttr::v1::ResolveResponse(), "/nonexistent/x.png")
                .code(),
            absl::StatusCode::kInvalidArgument);
  const std::string out = ::testing::TempDir() + "/annotated.png";
  ASSERT_TRUE(clients::WriteAnnotation(*scene, ttr::v1::ResolveResponse(), out).ok());
  EXPECT_EQ(cv::imread(out).rows, 528);
}

}  // namespace
