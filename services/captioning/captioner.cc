#include "services/captioning/captioner.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "services/captioning/coco_classes.h"

namespace captioning {
namespace {

float UsualAreaFraction(UsualSize size) {
  switch (size) {
    case UsualSize::kSmall:
      return 0.02f;
    case UsualSize::kMedium:
      return 0.08f;
    case UsualSize::kLarge:
      return 0.25f;
  }
  return 0.08f;
}

float VerticalOverlap(const cv::Rect2f& a, const cv::Rect2f& b) {
  const float top = std::max(a.y, b.y), bottom = std::min(a.y + a.height, b.y + b.height);
  return std::max(0.0f, bottom - top) / std::max(1e-3f, std::min(a.height, b.height));
}

// "on the <landmark>" when `a` rests on a surface or rides something; else "".
bool RestsOn(const Detection& a, const Detection& b) {
  const CocoClass& lc = CocoClassAt(b.class_id);
  if (lc.support == Support::kNone || a.box.area() >= b.box.area()) return false;
  const float cx = a.box.x + a.box.width / 2;
  if (cx < b.box.x || cx > b.box.x + b.box.width) return false;
  const float bottom = a.box.y + a.box.height;
  if (lc.support == Support::kSurface) {
    // The object's base lies in the upper part of the surface's box.
    return bottom >= b.box.y && bottom <= b.box.y + 0.7f * b.box.height &&
           a.box.y < b.box.y + 0.3f * b.box.height;
  }
  // Rideable: only people ride; the rider's top is above the mount's.
  return a.class_id == 0 && a.box.y < b.box.y && bottom > b.box.y &&
         bottom <= b.box.y + b.box.height;
}

cv::Rect2f Jitter(const cv::Rect2f& box, int variant, float amount, const cv::Size& image) {
  // Deterministic variants: 0 as detected, 1 grown, 2 shrunk, 3 shifted right and down.
  float scale = 1.0f, shift = 0.0f;
  switch (variant % 4) {
    case 1: scale = 1.0f + amount; break;
    case 2: scale = 1.0f - amount; break;
    case 3: shift = 0.5f * amount; break;
    default: return box;
  }
  const float w = box.width * scale, h = box.height * scale;
  cv::Rect2f out(box.x + (box.width - w) / 2 + shift * box.width,
                 box.y + (box.height - h) / 2 + shift * box.height, w, h);
  out &= cv::Rect2f(0, 0, static_cast<float>(image.width), static_cast<float>(image.height));
  return out.area() > 0 ? out : box;
}

}  // namespace

const char* Article(absl::string_view next_word) {
  if (next_word.empty()) return "a";
  switch (next_word[0]) {
    case 'a': case 'e': case 'i': case 'o': case 'u':
      return "an";
    default:
      return "a";
  }
}

std::vector<LikelyName> LikelyOtherNames(const Detection& d, const CaptionerOptions& options) {
  const float ratio = d.score < options.uncertain_score ? options.low_score_ratio
                                                        : options.close_ratio;
  std::vector<LikelyName> out;
  for (const ClassScore& a : d.alternatives) {
    if (static_cast<int>(out.size()) >= options.max_alternatives) break;
    if (a.class_id == d.class_id || a.class_id < 0 || a.class_id >= kNumCocoClasses) continue;
    if (a.score < ratio * d.score) continue;
    out.push_back({CocoClassAt(a.class_id).name, a.score});
  }
  return out;
}

std::vector<ObjectDescription> DescribeObjects(const cv::Mat& bgr,
                                               absl::Span<const Detection> detections,
                                               const CaptionerOptions& options) {
  std::vector<ObjectDescription> out;
  const float image_area = static_cast<float>(bgr.cols) * static_cast<float>(bgr.rows);
  const cv::Vec3f gain = detections.empty() ? cv::Vec3f(1, 1, 1) : ImageGain(bgr, options.colour);
  for (size_t i = 0; i < detections.size(); ++i) {
    const Detection& d = detections[i];
    const CocoClass& cls = CocoClassAt(d.class_id);
    ObjectDescription o;
    o.detection = d;
    o.name = cls.name;
    o.other_names = LikelyOtherNames(d, options);
    if (cls.describe_colour) o.colour = DescribeColour(bgr, d.box, options.colour, gain).text;
    // Size: against the other objects of the class when there are several, else
    // against the class's usual share of the image.
    float smallest = d.box.area(), largest = d.box.area();
    int same_class = 0;
    for (const Detection& other : detections) {
      if (other.class_id != d.class_id) continue;
      ++same_class;
      smallest = std::min(smallest, other.box.area());
      largest = std::max(largest, other.box.area());
    }
    if (same_class > 1) {
      if (largest >= options.relative_size_factor * smallest) {
        if (d.box.area() == largest) o.size = "large";
        if (d.box.area() == smallest) o.size = "small";
      }
    } else if (image_area > 0) {
      const float ratio = d.box.area() / image_area / UsualAreaFraction(cls.usual_size);
      if (ratio < options.small_ratio) o.size = "small";
      if (ratio > options.large_ratio) o.size = "large";
    }
    // Relation: the support it rests on, else the closest neighbour side by side.
    float best_support = 0, best_gap = 1e30f;
    std::string support, neighbour;
    for (size_t j = 0; j < detections.size(); ++j) {
      if (j == i) continue;
      const Detection& b = detections[j];
      if (RestsOn(d, b) && b.score > best_support) {
        best_support = b.score;
        support = CocoClassAt(b.class_id).name;
      }
      if (b.class_id == d.class_id || VerticalOverlap(d.box, b.box) < 0.3f) continue;
      const float gap = std::max(0.0f, std::max(b.box.x - (d.box.x + d.box.width),
                                                d.box.x - (b.box.x + b.box.width)));
      if (gap < 0.5f * std::max(d.box.width, b.box.width) && gap < best_gap &&
          BoxIou(d.box, b.box) < 0.5f) {
        best_gap = gap;
        neighbour = CocoClassAt(b.class_id).name;
      }
    }
    if (!support.empty()) {
      o.relation = "on the " + support;
    } else if (!neighbour.empty()) {
      o.relation = "next to the " + neighbour;
    }
    const float cx = (d.box.x + d.box.width / 2) / std::max(1, bgr.cols);
    if (cx < 1.0f / 3) o.side = "on the left";
    if (cx > 2.0f / 3) o.side = "on the right";
    out.push_back(std::move(o));
  }
  return out;
}

std::vector<DenseRegion> ComposeCaptions(const ObjectDescription& o, const cv::Size& image_size,
                                         const CaptionerOptions& options) {
  std::vector<std::string> texts;
  const std::string colour_name = o.colour.empty() ? o.name : o.colour + " " + o.name;
  const std::string sized = o.size.empty() ? colour_name : o.size + " " + colour_name;
  const std::string where = !o.relation.empty() ? o.relation : o.side;
  // 1: the full description.
  texts.push_back(absl::StrCat(Article(sized), " ", sized, where.empty() ? "" : " ", where));
  // 2: a predicate caption about the colour, or the bare phrase.
  if (!o.colour.empty()) {
    texts.push_back(absl::StrCat("the ", o.name, " is ", o.colour));
  }
  // 3: the short noun phrase.
  texts.push_back(colour_name);
  // 4: the other place words (side when a relation was used, size otherwise).
  if (!o.relation.empty() && !o.side.empty()) {
    texts.push_back(absl::StrCat("the ", o.name, " ", o.side));
  } else if (!o.size.empty()) {
    texts.push_back(absl::StrCat("the ", o.name, " is ", o.size));
  } else if (!where.empty()) {
    texts.push_back(absl::StrCat(o.name, " ", where));
  }
  if (o.colour.empty() && where.empty() && o.size.empty()) {
    texts.push_back(absl::StrCat("the ", o.name));
  }
  std::vector<DenseRegion> out;
  for (size_t k = 0; k < texts.size() && static_cast<int>(k) < options.captions_per_object; ++k) {
    DenseRegion r;
    r.caption = texts[k];
    r.box = Jitter(o.detection.box, static_cast<int>(k), options.box_jitter, image_size);
    r.score = o.detection.score * (1.0f - 0.06f * static_cast<float>(k));
    out.push_back(std::move(r));
  }
  // The other likely names: the full description and the noun phrase, on the same box.
  for (const LikelyName& other : o.other_names) {
    const std::string coloured = o.colour.empty() ? other.name : o.colour + " " + other.name;
    const std::string phrase = o.size.empty() ? coloured : o.size + " " + coloured;
    // "a white cow next to the cow" says nothing: the side then stands for the place.
    const std::string place =
        absl::StrContains(where, " " + other.name) ? o.side : where;
    const std::string full =
        absl::StrCat(Article(phrase), " ", phrase, place.empty() ? "" : " ", place);
    out.push_back({o.detection.box, full, other.score});
    if (coloured != full) out.push_back({o.detection.box, coloured, other.score * 0.94f});
  }
  return out;
}

Captioner::Captioner(const Detector* detector, CaptionerOptions options,
                     std::string detector_error)
    : detector_(detector), options_(std::move(options)),
      detector_error_(std::move(detector_error)) {}

std::string Captioner::Name() const {
  return detector_ == nullptr ? "unavailable" : detector_->Name() + "+attributes";
}

absl::StatusOr<int> Captioner::EffectiveMaxRegions(int max_regions) const {
  if (max_regions < 0 || max_regions > options_.max_regions_limit) {
    return absl::InvalidArgumentError(absl::StrCat("max_regions: ", max_regions,
                                                   " is outside [0, ",
                                                   options_.max_regions_limit, "]"));
  }
  return max_regions == 0 ? options_.default_max_regions : max_regions;
}

absl::StatusOr<CaptionResult> Captioner::CaptionImage(absl::string_view field,
                                                      absl::string_view bytes,
                                                      int max_regions) const {
  absl::StatusOr<int> limit = EffectiveMaxRegions(max_regions);
  if (!limit.ok()) return limit.status();
  if (detector_ == nullptr) {
    return absl::FailedPreconditionError(
        absl::StrCat("image captioning is unavailable: ", detector_error_,
                     " (send scene.regions instead)"));
  }
  absl::StatusOr<cv::Mat> image = DecodeImage(field, bytes, options_.limits);
  if (!image.ok()) return image.status();
  return CaptionDecoded(*image, *limit);
}

absl::StatusOr<CaptionResult> Captioner::CaptionDecoded(const cv::Mat& bgr,
                                                        int max_regions) const {
  absl::StatusOr<int> limit = EffectiveMaxRegions(max_regions);
  if (!limit.ok()) return limit.status();
  if (detector_ == nullptr) {
    return absl::FailedPreconditionError(
        absl::StrCat("image captioning is unavailable: ", detector_error_));
  }
  absl::StatusOr<std::vector<Detection>> detections = detector_->Detect(bgr);
  if (!detections.ok()) return detections.status();
  detections->erase(std::remove_if(detections->begin(), detections->end(),
                                   [this](const Detection& d) {
                                     return d.score < options_.min_caption_score;
                                   }),
                    detections->end());
  CaptionResult result;
  result.width = bgr.cols;
  result.height = bgr.rows;
  for (const ObjectDescription& o : DescribeObjects(bgr, *detections, options_)) {
    for (DenseRegion& r : ComposeCaptions(o, bgr.size(), options_)) {
      result.regions.push_back(std::move(r));
    }
  }
  std::stable_sort(result.regions.begin(), result.regions.end(),
                   [](const DenseRegion& a, const DenseRegion& b) { return a.score > b.score; });
  if (static_cast<int>(result.regions.size()) > *limit) result.regions.resize(*limit);
  return result;
}

}  // namespace captioning
