#include "services/captioning/image_decode.h"

#include <vector>

#include "absl/strings/str_cat.h"
#include "opencv2/imgcodecs.hpp"

namespace captioning {
namespace {

uint32_t BigEndian32(const unsigned char* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
}

absl::Status Invalid(absl::string_view field, absl::string_view what) {
  return absl::InvalidArgumentError(absl::StrCat(field, ": ", what));
}

}  // namespace

absl::StatusOr<ImageHeader> ReadImageHeader(absl::string_view field, absl::string_view bytes) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  const size_t n = bytes.size();
  ImageHeader header;
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (n >= 8 && std::equal(kPng, kPng + 8, p)) {
    header.format = "png";
    if (n < 33 || std::string(bytes.substr(12, 4)) != "IHDR") {
      return Invalid(field, "PNG header is truncated or has no IHDR chunk");
    }
    const uint32_t w = BigEndian32(p + 16), h = BigEndian32(p + 20);
    if (w == 0 || h == 0 || w > (1u << 30) || h > (1u << 30)) {
      return Invalid(field, "PNG header has an invalid size");
    }
    header.width = static_cast<int>(w);
    header.height = static_cast<int>(h);
    static const unsigned char kIend[8] = {'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
    if (n < 45 || !std::equal(kIend, kIend + 8, p + n - 8)) {
      return Invalid(field, "PNG data is truncated (no IEND chunk at the end)");
    }
    return header;
  }
  if (n >= 3 && p[0] == 0xff && p[1] == 0xd8 && p[2] == 0xff) {
    header.format = "jpeg";
    size_t i = 2;
    while (i + 4 <= n) {
      if (p[i] != 0xff) return Invalid(field, "JPEG marker stream is corrupt");
      const unsigned char marker = p[i + 1];
      if (marker == 0xff) {  // fill byte
        ++i;
        continue;
      }
      if (marker == 0xd8 || marker == 0x01 || (marker >= 0xd0 && marker <= 0xd7)) {
        i += 2;
        continue;
      }
      const size_t length = (size_t{p[i + 2]} << 8) | p[i + 3];
      if (length < 2) return Invalid(field, "JPEG segment length is invalid");
      const bool sof = marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 &&
                       marker != 0xcc;
      if (sof) {
        if (i + 9 > n) break;
        header.height = (p[i + 5] << 8) | p[i + 6];
        header.width = (p[i + 7] << 8) | p[i + 8];
        if (header.width == 0 || header.height == 0) {
          return Invalid(field, "JPEG header has an invalid size");
        }
        // Truncation check: a complete JPEG ends with EOI (allow a little padding).
        size_t end = n;
        while (end > 2 && n - end < 64 && !(p[end - 2] == 0xff && p[end - 1] == 0xd9)) --end;
        if (!(end >= 2 && p[end - 2] == 0xff && p[end - 1] == 0xd9)) {
          return Invalid(field, "JPEG data is truncated (no end-of-image marker)");
        }
        return header;
      }
      if (marker == 0xda || marker == 0xd9) break;  // scan before any frame header
      i += 2 + length;
    }
    return Invalid(field, "JPEG header is truncated or has no frame header");
  }
  return Invalid(field, "not a JPEG or PNG image");
}

absl::StatusOr<cv::Mat> DecodeImage(absl::string_view field, absl::string_view bytes,
                                    const ImageLimits& limits) {
  if (bytes.empty()) return Invalid(field, "image is empty");
  if (bytes.size() > limits.max_bytes) {
    return Invalid(field, absl::StrCat(bytes.size(), " bytes exceeds the limit of ",
                                       limits.max_bytes, " bytes"));
  }
  absl::StatusOr<ImageHeader> header = ReadImageHeader(field, bytes);
  if (!header.ok()) return header.status();
  if (header->width > limits.max_width || header->height > limits.max_height) {
    return Invalid(field, absl::StrCat(header->width, "x", header->height,
                                       " pixels exceeds the limit of ", limits.max_width, "x",
                                       limits.max_height));
  }
  if (int64_t{header->width} * header->height > limits.max_pixels) {
    return Invalid(field, absl::StrCat(int64_t{header->width} * header->height,
                                       " pixels exceeds the limit of ", limits.max_pixels,
                                       " pixels"));
  }
  cv::Mat image;
  try {
    const cv::Mat raw(1, static_cast<int>(bytes.size()), CV_8UC1,
                      const_cast<char*>(bytes.data()));
    image = cv::imdecode(raw, cv::IMREAD_COLOR | cv::IMREAD_IGNORE_ORIENTATION);
  } catch (const cv::Exception& e) {
    return Invalid(field, absl::StrCat("cannot decode ", header->format, ": ", e.what()));
  }
  if (image.empty()) return Invalid(field, absl::StrCat("cannot decode the ", header->format));
  if (image.cols != header->width || image.rows != header->height) {
    return Invalid(field, absl::StrCat(header->format, " decodes to ", image.cols, "x",
                                       image.rows, " but its header says ", header->width, "x",
                                       header->height));
  }
  return image;
}

}  // namespace captioning
