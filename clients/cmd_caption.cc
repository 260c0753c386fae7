// ttr-client caption --address A --image IN [--annotate OUT.png] [--json]
// Sends the image to CaptioningService/Caption and prints the dense regions (one per
// line: box, score, caption), or with --json one object in DESIGN.md's region layout:
//   {"image": {"width": W, "height": H}, "regions": [{"box": [x, y, w, h], "caption": "...", "score": s}]}
// --annotate writes the image with every region's box and the best caption of each
// object drawn on it.
#include <cstdio>
#include <string>
#include <vector>

#include "absl/flags/declare.h"
#include "absl/flags/flag.h"
#include "absl/time/clock.h"
#include "clients/commands.h"
#include "clients/scene_io.h"
#include "nlohmann/json.hpp"
#include "opencv2/imgcodecs.hpp"
#include "opencv2/imgproc.hpp"
#include "ttr/v1/captioning.grpc.pb.h"

ABSL_FLAG(std::string, image, "", "caption: the JPEG/PNG image to caption");
ABSL_FLAG(bool, json, false, "caption: print the regions as one JSON object");

namespace {

int Fail(const std::string& what) {
  std::fprintf(stderr, "caption: %s\n", what.c_str());
  return 1;
}

float Iou(const ttr::v1::Box& a, const ttr::v1::Box& b) {
  const cv::Rect2f ra(a.x(), a.y(), a.w(), a.h()), rb(b.x(), b.y(), b.w(), b.h());
  const float inter = (ra & rb).area();
  const float uni = ra.area() + rb.area() - inter;
  return uni > 0 ? inter / uni : 0.0f;
}

// Boxes of every region (thin), and the top-scoring caption of each object (regions
// overlapping a labelled one by IoU > 0.6 count as the same object).
absl::Status WriteAnnotated(const std::string& bytes, const ttr::v1::CaptionResponse& response,
                            const std::string& path) {
  std::vector<unsigned char> buffer(bytes.begin(), bytes.end());
  cv::Mat image = cv::imdecode(buffer, cv::IMREAD_COLOR | cv::IMREAD_IGNORE_ORIENTATION);
  if (image.empty()) return absl::InvalidArgumentError("cannot decode " + path);
  static const cv::Scalar kColours[] = {{40, 40, 230}, {40, 180, 40}, {230, 120, 30},
                                        {0, 200, 230}, {200, 60, 200}, {230, 200, 40}};
  std::vector<const ttr::v1::Region*> labelled;
  for (const ttr::v1::Region& r : response.regions()) {
    const cv::Rect box(cv::Point(static_cast<int>(r.box().x()), static_cast<int>(r.box().y())),
                       cv::Size(static_cast<int>(r.box().w()), static_cast<int>(r.box().h())));
    bool same = false;
    size_t object = labelled.size();
    for (size_t i = 0; i < labelled.size(); ++i) {
      if (Iou(labelled[i]->box(), r.box()) > 0.6f) {
        same = true;
        object = i;
        break;
      }
    }
    const cv::Scalar colour = kColours[object % 6];
    cv::rectangle(image, box, colour, same ? 1 : 2);
    if (same) continue;
    labelled.push_back(&r);
    char label[600];
    std::snprintf(label, sizeof(label), "%s (%.2f)", r.caption().c_str(), r.score());
    int baseline = 0;
    const cv::Size text = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.5, 1, &baseline);
    const cv::Point origin(std::max(0, box.x), std::max(text.height + 4, box.y));
    cv::rectangle(image, cv::Rect(origin.x, origin.y - text.height - 4, text.width + 4,
                                  text.height + 6), colour, cv::FILLED);
    cv::putText(image, label, cv::Point(origin.x + 2, origin.y - 2), cv::FONT_HERSHEY_SIMPLEX,
                0.5, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  if (!cv::imwrite(path, image)) return absl::InvalidArgumentError("cannot write " + path);
  return absl::OkStatus();
}

int Caption(const std::vector<char*>&) {
  const std::string path = absl::GetFlag(FLAGS_image);
  if (path.empty()) return Fail("--image is required");
  absl::StatusOr<std::string> bytes = clients::ReadFileBytes(path);
  if (!bytes.ok()) return Fail(std::string(bytes.status().message()));
  ttr::v1::CaptionRequest request;
  request.mutable_scene()->set_image(*bytes);
  ttr::v1::CaptionResponse response;
  auto stub = ttr::v1::CaptioningService::NewStub(clients::ChannelFromFlagsOrExit());
  grpc::ClientContext context;
  context.set_deadline(absl::ToChronoTime(absl::Now() + absl::GetFlag(FLAGS_deadline)));
  grpc::Status status = stub->Caption(&context, request, &response);
  if (!status.ok()) {
    std::fprintf(stderr, "caption: %d %s\n", static_cast<int>(status.error_code()),
                 status.error_message().c_str());
    return 1;
  }
  if (absl::GetFlag(FLAGS_json)) {
    nlohmann::json out;
    out["image"] = {{"width", response.image_size().width()},
                    {"height", response.image_size().height()}};
    out["regions"] = nlohmann::json::array();
    for (const ttr::v1::Region& r : response.regions()) {
      out["regions"].push_back({{"box", {r.box().x(), r.box().y(), r.box().w(), r.box().h()}},
                                {"caption", r.caption()},
                                {"score", r.score()}});
    }
    std::printf("%s\n", out.dump().c_str());
  } else {
    std::printf("%d regions from %s (%dx%d)\n", response.regions_size(),
                response.captioner().c_str(), response.image_size().width(),
                response.image_size().height());
    for (const ttr::v1::Region& r : response.regions()) {
      std::printf("  [%.0f, %.0f, %.0f, %.0f]  %.2f  %s\n", r.box().x(), r.box().y(), r.box().w(),
                  r.box().h(), r.score(), r.caption().c_str());
    }
  }
  const std::string annotate = absl::GetFlag(FLAGS_annotate);
  if (!annotate.empty()) {
    if (absl::Status s = WriteAnnotated(*bytes, response, annotate); !s.ok()) {
      return Fail(std::string(s.message()));
    }
  }
  return 0;
}

const bool kCaptionRegistered = clients::RegisterCommand("caption", &Caption);

}  // namespace
