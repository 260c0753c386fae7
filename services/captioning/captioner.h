// Dense captions from an image: detections (Detector) -> per-object attributes (colour
// measured from pixels, a size word relative to the class's usual size, a spatial
// relation to a supporting or nearby landmark, or the image side) -> several Visual
// Genome style captions per object ("a red cup on the dining table", "the cup is red",
// "red cup"), each on a slightly different box and with its own score, the way a dense
// captioner answers. Captioner is thread-safe when its Detector is (all built-in ones).
//
//   captioning::Captioner captioner(detector.get(), captioning::CaptionerOptions());
//   absl::StatusOr<captioning::CaptionResult> r = captioner.CaptionImage("scene.image", bytes, 0);
#ifndef TTR_SERVICES_CAPTIONING_CAPTIONER_H_
#define TTR_SERVICES_CAPTIONING_CAPTIONER_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "absl/types/span.h"
#include "opencv2/core.hpp"
#include "services/captioning/colour.h"
#include "services/captioning/detector.h"
#include "services/captioning/image_decode.h"

namespace captioning {

struct CaptionerOptions {
  int default_max_regions = 64;   // Regions returned when the request says 0.
  int max_regions_limit = 10000;  // Largest max_regions a request may ask for.
  int captions_per_object = 4;    // Captions (with jittered boxes) per detected object.
  float box_jitter = 0.04f;       // Relative box change between an object's captions.
  // Size words. A lone object of its class: area / the class's usual area below
  // small_ratio -> "small", above large_ratio -> "large". Several of a class: the
  // largest is "large" and the smallest "small" when they differ by relative_size_factor.
  float small_ratio = 0.1f;
  float large_ratio = 4.0f;
  float relative_size_factor = 2.0f;
  // Honest labels. No caption for a detection scoring below min_caption_score
  // (calibrated on the labelled photos: docs/captioning.md). A runner-up class is a
  // likely name too when its score is at least close_ratio of the top class's, or
  // low_score_ratio of it when the top class scores below uncertain_score; each likely
  // name gets its own captions on the detection's box (a dense captioner's
  // alternatives), at most max_alternatives of them.
  float min_caption_score = 0.40f;
  float close_ratio = 0.6f;
  float uncertain_score = 0.45f;
  float low_score_ratio = 0.35f;
  int max_alternatives = 2;
  ImageLimits limits;             // Encoded/decoded image limits.
  ColourOptions colour;           // Colour measurement.
};

// Another name an object may have, and the detector's score for it.
struct LikelyName {
  std::string name;
  float score = 0;
};

// What was measured about one detected object.
struct ObjectDescription {
  Detection detection;
  std::string name;      // Everyday class name, e.g. "dining table".
  std::vector<LikelyName> other_names;  // Likely runner-up names, best first (uncertain label).
  std::string colour;    // "red", "red and white" or "".
  std::string size;      // "small", "large" or "".
  std::string relation;  // "on the dining table", "next to the bed" or "".
  std::string side;      // "on the left", "on the right" or "".
};

// A dense-caption region, DenseCap layout.
struct DenseRegion {
  cv::Rect2f box;       // [x, y, w, h] in pixels.
  std::string caption;  // e.g. "a red cup on the dining table".
  float score = 0;      // Detector confidence scaled per caption variant.
};

struct CaptionResult {
  std::vector<DenseRegion> regions;  // Best score first.
  int width = 0;                     // Decoded image size.
  int height = 0;
};

// Attributes for each detection (same order). Pure.
std::vector<ObjectDescription> DescribeObjects(const cv::Mat& bgr,
                                               absl::Span<const Detection> detections,
                                               const CaptionerOptions& options);

// The runner-up classes of `d` likely enough to be named (see CaptionerOptions). Pure.
std::vector<LikelyName> LikelyOtherNames(const Detection& d, const CaptionerOptions& options);

// The captions of one object, best first: at most options.captions_per_object for its
// name, then two for each of its other likely names on the detection's own box. Pure.
std::vector<DenseRegion> ComposeCaptions(const ObjectDescription& object,
                                         const cv::Size& image_size,
                                         const CaptionerOptions& options);

// "a" or "an" for the word that follows.
const char* Article(absl::string_view next_word);

class Captioner {
 public:
  // `detector` may be null when it failed to load: image requests then fail with
  // FAILED_PRECONDITION carrying `detector_error`. Does not take ownership.
  Captioner(const Detector* detector, CaptionerOptions options,
            std::string detector_error = "");

  // Decodes `bytes` (errors name `field`), detects and captions. `max_regions` 0 means
  // options.default_max_regions; negative or above the limit -> INVALID_ARGUMENT.
  absl::StatusOr<CaptionResult> CaptionImage(absl::string_view field, absl::string_view bytes,
                                             int max_regions) const;
  // Same on an already decoded BGR image.
  absl::StatusOr<CaptionResult> CaptionDecoded(const cv::Mat& bgr, int max_regions) const;

  // Checks a request's max_regions; returns the effective count.
  absl::StatusOr<int> EffectiveMaxRegions(int max_regions) const;

  // "nanodet+attributes", or "unavailable".
  std::string Name() const;

 private:
  const Detector* detector_;
  CaptionerOptions options_;
  std::string detector_error_;
};

}  // namespace captioning

#endif  // TTR_SERVICES_CAPTIONING_CAPTIONER_H_
