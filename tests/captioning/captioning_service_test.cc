// The gRPC adapter against an in-process server on an OS-picked port: image requests
// (fake detector), region pass-through, validation errors and the missing-model path
// built by the flag factory.
#include "services/captioning/captioning_service.h"

#include <memory>
#include <string>
#include <vector>

#include "absl/flags/declare.h"
#include "absl/flags/flag.h"
#include "common/server.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "opencv2/imgcodecs.hpp"
#include "opencv2/imgproc.hpp"
#include "services/captioning/service_factory.h"
#include "tests/captioning/fake_detector.h"
#include "ttr/v1/captioning.grpc.pb.h"

ABSL_DECLARE_FLAG(std::string, captioning_model);

namespace captioning {
namespace {

using captioning_test::Det;

class Harness {
 public:
  explicit Harness(std::unique_ptr<CaptioningServiceImpl> service) : service_(std::move(service)) {
    common::ServerOptions options;
    options.address = "127.0.0.1:0";
    auto server = common::GrpcServer::Start(options, {service_.get()}, {"ttr.v1.CaptioningService"});
    EXPECT_TRUE(server.ok()) << server.status();
    server_ = std::move(*server);
    stub_ = ttr::v1::CaptioningService::NewStub(
        grpc::CreateChannel(server_->bound_address(), grpc::InsecureChannelCredentials()));
  }
  ~Harness() { server_->Shutdown(); }

  grpc::Status Caption(const ttr::v1::CaptionRequest& request, ttr::v1::CaptionResponse* response) {
    grpc::ClientContext context;
    return stub_->Caption(&context, request, response);
  }

 private:
  std::unique_ptr<CaptioningServiceImpl> service_;
  std::unique_ptr<common::GrpcServer> server_;
  std::unique_ptr<ttr::v1::CaptioningService::Stub> stub_;
};

std::unique_ptr<CaptioningServiceImpl> WithFakeCup() {
  return std::make_unique<CaptioningServiceImpl>(
      std::make_unique<captioning_test::FakeDetector>(
          std::vector<Detection>{Det(41, 55, 195, 70, 90, 0.8f)}),
      CaptionerOptions());
}

std::string BlueCupJpeg() {
  cv::Mat image(480, 640, CV_8UC3, cv::Scalar(235, 235, 235));
  cv::rectangle(image, cv::Rect(60, 200, 60, 80), cv::Scalar(190, 70, 30), cv::FILLED);
  std::vector<unsigned char> jpeg;
  cv::imencode(".jpg", image, jpeg);
  return std::string(jpeg.begin(), jpeg.end());
}

TEST(CaptioningServiceTest, CaptionsAnImage) {
  Harness h(WithFakeCup());
  ttr::v1::CaptionRequest request;
  request.mutable_scene()->set_image(BlueCupJpeg());
  ttr::v1::CaptionResponse response;
  ASSERT_TRUE(h.Caption(request, &response).ok());
  EXPECT_EQ(response.captioner(), "fake+attributes");
  EXPECT_EQ(response.image_size().width(), 640);
  EXPECT_EQ(response.image_size().height(), 480);
  ASSERT_EQ(response.regions_size(), 4);
  EXPECT_EQ(response.regions(0).caption(), "a blue cup on the left");
  EXPECT_FLOAT_EQ(response.regions(0).box().x(), 55);
  EXPECT_FLOAT_EQ(response.regions(0).box().w(), 70);
  EXPECT_FLOAT_EQ(response.regions(0).score(), 0.8f);
}

TEST(CaptioningServiceTest, PassesRegionsThroughUpToMaxRegions) {
  Harness h(WithFakeCup());
  ttr::v1::CaptionRequest request;
  for (const char* caption : {"a red cup", "a blue cup", "a table"}) {
    auto* r = request.mutable_scene()->mutable_regions()->add_regions();
    r->set_caption(caption);
    r->mutable_box()->set_w(10);
    r->mutable_box()->set_h(10);
  }
  request.set_max_regions(2);
  ttr::v1::CaptionResponse response;
  ASSERT_TRUE(h.Caption(request, &response).ok());
  EXPECT_EQ(response.captioner(), "passthrough");
  ASSERT_EQ(response.regions_size(), 2);
  EXPECT_EQ(response.regions(1).caption(), "a blue cup");
}

TEST(CaptioningServiceTest, RejectsBadImagesAndCounts) {
  Harness h(WithFakeCup());
  ttr::v1::CaptionRequest request;
  ttr::v1::CaptionResponse response;
  const std::string jpeg = BlueCupJpeg();
  request.mutable_scene()->set_image(jpeg.substr(0, jpeg.size() - 100));
  grpc::Status truncated = h.Caption(request, &response);
  EXPECT_EQ(truncated.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(truncated.error_message(), testing::HasSubstr("scene.image"));
  request.mutable_scene()->set_image(jpeg);
  request.set_max_regions(-3);
  grpc::Status negative = h.Caption(request, &response);
  EXPECT_EQ(negative.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(negative.error_message(), testing::HasSubstr("max_regions"));
  ttr::v1::CaptionRequest bad_utf8;
  auto* r = bad_utf8.mutable_scene()->mutable_regions()->add_regions();
  r->set_caption("\xff\xfe cup");
  r->mutable_box()->set_w(1);
  r->mutable_box()->set_h(1);
  EXPECT_EQ(h.Caption(bad_utf8, &response).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
}

TEST(CaptioningServiceTest, MissingModelAnswersImagesWithFailedPreconditionAndKeepsRegions) {
  absl::SetFlag(&FLAGS_captioning_model, "/nonexistent/nanodet.onnx");
  auto service = NewServiceFromFlags();
  absl::SetFlag(&FLAGS_captioning_model, "");
  ASSERT_TRUE(service.ok()) << service.status();
  Harness h(std::move(*service));
  ttr::v1::CaptionRequest request;
  request.mutable_scene()->set_image(BlueCupJpeg());
  ttr::v1::CaptionResponse response;
  grpc::Status status = h.Caption(request, &response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_THAT(status.error_message(), testing::HasSubstr("/nonexistent/nanodet.onnx"));
  ttr::v1::CaptionRequest regions;
  auto* r = regions.mutable_scene()->mutable_regions()->add_regions();
  r->set_caption("a cup");
  r->mutable_box()->set_w(1);
  r->mutable_box()->set_h(1);
  EXPECT_TRUE(h.Caption(regions, &response).ok());
}

}  // namespace
}  // namespace captioning
