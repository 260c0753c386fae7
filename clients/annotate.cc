#include "clients/annotate.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "ttr/v1/common.pb.h"

namespace clients {
namespace {

constexpr int kHeaderHeight = 48;

cv::Rect ToRect(const ttr::v1::Box& box, int dy) {
  return cv::Rect(static_cast<int>(std::lround(box.x())), static_cast<int>(std::lround(box.y())) + dy,
                  std::max(1, static_cast<int>(std::lround(box.w()))),
                  std::max(1, static_cast<int>(std::lround(box.h()))));
}

// Text with a filled background so it stays readable over any image. Labels
// already placed in `taken` are avoided by moving this one down.
void Label(cv::Mat& image, const std::string& text, cv::Point at, const cv::Scalar& colour,
           std::vector<cv::Rect>& taken, double scale = 0.45) {
  int baseline = 0;
  cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
  at.x = std::clamp(at.x, 0, std::max(0, image.cols - size.width - 4));
  at.y = std::clamp(at.y, kHeaderHeight + size.height + 4, image.rows - 2);
  cv::Rect band(at.x, at.y - size.height - 4, size.width + 4, size.height + 4 + baseline);
  for (int tries = 0; tries < 20; ++tries) {
    bool clash = false;
    for (const cv::Rect& r : taken) clash = clash || (r & band).area() > 0;
    if (!clash || band.y + 2 * band.height >= image.rows) break;
    band.y += band.height + 1;
  }
  taken.push_back(band);
  cv::rectangle(image, band, colour, cv::FILLED);
  cv::putText(image, text, cv::Point(band.x + 2, band.y + size.height + 1),
              cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

}  // namespace

std::optional<ttr::v1::Candidate> ChosenObject(const ttr::v1::ResolveResponse& response) {
  if (!response.has_plan()) return std::nullopt;
  for (const auto& action : response.plan().actions()) {
    for (const auto& argument : action.arguments()) {
      if (argument.has_object()) return argument.object();
    }
  }
  return std::nullopt;
}

absl::StatusOr<cv::Mat> RenderAnnotation(const ttr::v1::Scene& scene,
                                         const ttr::v1::ResolveResponse& response) {
  cv::Mat picture;
  if (scene.has_image()) {
    std::vector<uchar> bytes(scene.image().begin(), scene.image().end());
    picture = cv::imdecode(bytes, cv::IMREAD_COLOR);
    if (picture.empty()) return absl::InvalidArgumentError("scene.image: cannot decode");
  } else {
    // Regions only: a white canvas of the image size, or one that holds every box.
    int w = scene.image_size().width(), h = scene.image_size().height();
    for (const auto& r : scene.regions().regions()) {
      w = std::max(w, static_cast<int>(std::ceil(r.box().x() + r.box().w())));
      h = std::max(h, static_cast<int>(std::ceil(r.box().y() + r.box().h())));
    }
    for (const auto& c : response.candidates()) {
      w = std::max(w, static_cast<int>(std::ceil(c.box().x() + c.box().w())));
      h = std::max(h, static_cast<int>(std::ceil(c.box().y() + c.box().h())));
    }
    w = std::clamp(w, 320, 4096);
    h = std::clamp(h, 240, 4096);
    picture = cv::Mat(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  }
  cv::Mat canvas(picture.rows + kHeaderHeight, std::max(picture.cols, 480), CV_8UC3,
                 cv::Scalar(40, 40, 40));
  picture.copyTo(canvas(cv::Rect(0, kHeaderHeight, picture.cols, picture.rows)));

  // Input regions: thin grey, with their captions when the scene has no image.
  for (const auto& r : scene.regions().regions()) {
    cv::Rect rect = ToRect(r.box(), kHeaderHeight);
    cv::rectangle(canvas, rect, cv::Scalar(170, 170, 170), 1);
    cv::putText(canvas, r.caption(), cv::Point(rect.x + 2, rect.y + 11),
                cv::FONT_HERSHEY_SIMPLEX, 0.33, cv::Scalar(120, 120, 120), 1, cv::LINE_AA);
  }
  // Candidates: distinct colours (BGR), labelled with the merged caption and score.
  static const cv::Scalar kColours[] = {{200, 80, 0},  {0, 120, 255}, {180, 0, 180},
                                        {0, 160, 160}, {120, 60, 200}, {60, 60, 200}};
  const std::optional<ttr::v1::Candidate> chosen = ChosenObject(response);
  std::vector<cv::Rect> taken;
  for (int i = 0; i < response.candidates_size(); ++i) {
    const auto& c = response.candidates(i);
    const cv::Scalar colour = kColours[i % 6];
    cv::Rect rect = ToRect(c.box(), kHeaderHeight);
    cv::rectangle(canvas, rect, colour, 2);
    Label(canvas, absl::StrFormat("#%d %s (%.2f)", i, c.caption(), c.score()),
          cv::Point(rect.x, rect.y - 2), colour, taken);
  }
  if (chosen.has_value()) {
    cv::Rect rect = ToRect(chosen->box(), kHeaderHeight);
    cv::rectangle(canvas, rect, cv::Scalar(0, 170, 0), 4);
    Label(canvas, absl::StrCat("CHOSEN: ", chosen->caption()),
          cv::Point(rect.x, rect.y + rect.height + 18), cv::Scalar(0, 150, 0), taken, 0.5);
  }
  const std::string state =
      ttr::v1::AmbiguityState_Name(response.state()).substr(std::string("AMBIGUITY_STATE_").size());
  const std::string outcome = response.has_plan()       ? "plan"
                              : response.has_question() ? "question"
                              : response.has_abort_reason() ? "aborted"
                                                            : "-";
  cv::putText(canvas, absl::StrCat("state ", state, " | ", outcome, " | turn ", response.turn()),
              cv::Point(8, 18), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1,
              cv::LINE_AA);
  cv::putText(canvas, response.say().substr(0, 110), cv::Point(8, 40), cv::FONT_HERSHEY_SIMPLEX,
              0.45, cv::Scalar(200, 230, 255), 1, cv::LINE_AA);
  return canvas;
}

absl::Status WriteAnnotation(const ttr::v1::Scene& scene, const ttr::v1::ResolveResponse& response,
                             const std::string& path) {
  absl::StatusOr<cv::Mat> canvas = RenderAnnotation(scene, response);
  if (!canvas.ok()) return canvas.status();
  bool written = false;
  try {  // OpenCV reports an unknown extension by exception; turn it into a status.
    written = cv::imwrite(path, *canvas);
  } catch (const cv::Exception& e) {
    return absl::InvalidArgumentError(absl::StrCat("--annotate: ", path, ": ", e.what()));
  }
  if (!written) return absl::InvalidArgumentError(absl::StrCat("--annotate: cannot write ", path));
  return absl::OkStatus();
}

}  // namespace clients
