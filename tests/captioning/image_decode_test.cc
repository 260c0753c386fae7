// Image decoding: valid JPEG/PNG, limits on bytes and pixels (checked from the header,
// before decoding), non-images, truncation, and a fuzz-style sweep over corrupted
// payloads that must only ever give OK or INVALID_ARGUMENT.
#include "services/captioning/image_decode.h"

#include <random>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "opencv2/imgcodecs.hpp"
#include "opencv2/imgproc.hpp"

namespace captioning {
namespace {

std::string Encode(const cv::Mat& image, const std::string& ext) {
  std::vector<unsigned char> buffer;
  EXPECT_TRUE(cv::imencode(ext, image, buffer));
  return std::string(buffer.begin(), buffer.end());
}

cv::Mat TestImage(int w, int h) {
  cv::Mat image(h, w, CV_8UC3, cv::Scalar(200, 120, 40));
  cv::circle(image, cv::Point(w / 2, h / 2), std::min(w, h) / 3, cv::Scalar(20, 30, 220), -1);
  return image;
}

TEST(DecodeImageTest, DecodesJpegAndPng) {
  for (const std::string ext : {".jpg", ".png"}) {
    auto image = DecodeImage("scene.image", Encode(TestImage(64, 48), ext));
    ASSERT_TRUE(image.ok()) << ext << ": " << image.status();
    EXPECT_EQ(image->cols, 64);
    EXPECT_EQ(image->rows, 48);
    EXPECT_EQ(image->type(), CV_8UC3);
  }
}

TEST(DecodeImageTest, ReadsHeaderSizes) {
  auto jpeg = ReadImageHeader("f", Encode(TestImage(33, 17), ".jpg"));
  ASSERT_TRUE(jpeg.ok());
  EXPECT_EQ(jpeg->format, "jpeg");
  EXPECT_EQ(jpeg->width, 33);
  EXPECT_EQ(jpeg->height, 17);
  auto png = ReadImageHeader("f", Encode(TestImage(33, 17), ".png"));
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png->format, "png");
  EXPECT_EQ(png->width, 33);
}

TEST(DecodeImageTest, EmptyAndNonImagesAreInvalidNamingTheField) {
  auto empty = DecodeImage("scene.image", "");
  EXPECT_EQ(empty.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(empty.status().message()), testing::HasSubstr("scene.image"));
  auto text = DecodeImage("scene.image", "hello, this is not a picture");
  EXPECT_EQ(text.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(text.status().message()), testing::HasSubstr("not a JPEG or PNG"));
}

TEST(DecodeImageTest, ByteLimitIsExactAndNamed) {
  const std::string png = Encode(TestImage(32, 32), ".png");
  ImageLimits limits;
  limits.max_bytes = png.size();
  EXPECT_TRUE(DecodeImage("scene.image", png, limits).ok());
  limits.max_bytes = png.size() - 1;
  auto over = DecodeImage("scene.image", png, limits);
  EXPECT_EQ(over.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(over.status().message()), testing::HasSubstr("exceeds the limit"));
}

TEST(DecodeImageTest, PixelLimitsAreExact) {
  const std::string jpeg = Encode(TestImage(100, 50), ".jpg");
  ImageLimits limits;
  limits.max_width = 100;
  limits.max_height = 50;
  limits.max_pixels = 5000;
  EXPECT_TRUE(DecodeImage("scene.image", jpeg, limits).ok());
  limits.max_pixels = 4999;
  EXPECT_EQ(DecodeImage("scene.image", jpeg, limits).status().code(),
            absl::StatusCode::kInvalidArgument);
  limits.max_pixels = 5000;
  limits.max_width = 99;
  EXPECT_EQ(DecodeImage("scene.image", jpeg, limits).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(DecodeImageTest, HugeDimensionsInTheHeaderAreRejectedBeforeDecoding) {
  std::string png = Encode(TestImage(8, 8), ".png");
  // IHDR width/height -> 60000 x 60000 (the CRC no longer matches; never decoded).
  for (int offset : {16, 20}) {
    png[offset] = 0;
    png[offset + 1] = 0;
    png[offset + 2] = static_cast<char>(0xea);
    png[offset + 3] = 0x60;
  }
  auto r = DecodeImage("scene.image", png);
  EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(r.status().message()), testing::HasSubstr("60000x60000"));
}

TEST(DecodeImageTest, TruncatedImagesAreInvalid) {
  for (const std::string ext : {".jpg", ".png"}) {
    const std::string bytes = Encode(TestImage(64, 64), ext);
    auto r = DecodeImage("scene.image", bytes.substr(0, bytes.size() / 2));
    EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument) << ext;
    EXPECT_THAT(std::string(r.status().message()), testing::HasSubstr("truncated")) << ext;
  }
}

TEST(DecodeImageTest, CorruptedPayloadsNeverCrashAndOnlyFailAsInvalidArgument) {
  std::mt19937 rng(12345);
  int ok = 0, invalid = 0;
  for (const std::string ext : {".jpg", ".png"}) {
    const std::string good = Encode(TestImage(96, 64), ext);
    for (int trial = 0; trial < 150; ++trial) {
      std::string bytes = good;
      switch (trial % 3) {
        case 0:  // truncate anywhere
          bytes.resize(std::uniform_int_distribution<size_t>(0, good.size() - 1)(rng));
          break;
        case 1:  // flip a few random bytes (header included)
          for (int k = 0; k < 1 + trial % 7; ++k) {
            bytes[std::uniform_int_distribution<size_t>(0, bytes.size() - 1)(rng)] ^=
                static_cast<char>(1 + rng() % 255);
          }
          break;
        default:  // keep the signature, replace the rest with garbage
          for (size_t i = 4; i < bytes.size(); ++i) bytes[i] = static_cast<char>(rng());
          break;
      }
      auto r = DecodeImage("scene.image", bytes);
      if (r.ok()) {
        ++ok;
        // A flipped size byte in the header may legitimately change the decoded size.
        EXPECT_GT(r->cols, 0);
        EXPECT_GT(r->rows, 0);
        EXPECT_EQ(r->type(), CV_8UC3);
      } else {
        ++invalid;
        EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument) << r.status();
      }
    }
  }
  EXPECT_GT(invalid, 100);  // most corruptions are caught
  EXPECT_EQ(ok + invalid, 300);
}

}  // namespace
}  // namespace captioning
