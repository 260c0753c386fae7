// Colour attributes measured from pixels: the object's pixels (a contrast mask against
// a ring just outside the box) after a per-image exposure gain and a per-object white
// patch; each gets one of the 11 basic colour terms (colour_terms.h), votes are
// weighted towards the box centre, shading and haze are allowed for (a white object's
// shaded side, a hazy green), and terms that also dominate the ring (the background)
// are discounted. The result is the dominant term, or two terms ("red and white") when
// a second one holds a large share. Pure functions; thread-safe.
#ifndef TTR_SERVICES_CAPTIONING_COLOUR_H_
#define TTR_SERVICES_CAPTIONING_COLOUR_H_

#include <string>
#include <vector>

#include "opencv2/core.hpp"
#include "services/captioning/colour_terms.h"

namespace captioning {

struct ColourOptions {
  float centre_sigma = 0.3f;         // Gaussian centre weight, as a fraction of box w/h.
  float ring_fraction = 0.12f;       // Background ring width outside the box (of max(w,h)).
  float background_discount = 0.8f;  // How much a term's background share damps it (0..1).
  float second_min_share = 0.28f;    // A second colour needs at least this share...
  float second_min_ratio = 0.45f;    // ...and at least this fraction of the first's.
  float min_share = 0.3f;            // Below this the dominant colour is not named.
  int sample_side = 48;              // Region resampled to about this many pixels a side.
  float white_percentile = 0.99f;    // ImageGain: which bright pixel counts as white...
  float white_level = 245.0f;        // ...the level it is brought to...
  float max_gain = 1.5f;             // ...and the largest gain applied.
  // White balance: a channel whose bright end is below the brightest channel's is
  // raised towards it, by at most this factor (1 = no white balance).
  float max_balance = 1.0f;  // Off: 1.15 cost 1-3 of 29 validation photo crops.
  // Foreground mask: box pixels whose CIELAB colour is farther than contrast_distance
  // from every background ring pixel (0 = no mask), or GrabCut seeded by the box
  // (grabcut_iterations > 0: about ten times the cost, no better on the photo crops).
  float contrast_distance = 10.0f;
  int grabcut_iterations = 0;
  float min_ring_share = 0.15f;       // GrabCut only when this much of the sample is ring.
  float min_foreground_share = 0.25f;  // A mask keeping less of the box is not trusted.
  // An object in shade is brightened before its pixels are named (hue words: a lemon
  // in shade is yellow, not olive) so that object_white_percentile of its max(R, G, B)
  // reaches object_white_level, by at most max_object_gain (1 = off). The white /
  // gray / black decision below uses the lightness before this gain.
  float object_white_percentile = 0.9f;
  float object_white_level = 230.0f;
  float max_object_gain = 2.0f;
  // Shading (white vs gray vs black): the lightness (L*) below which shade_quantile of
  // the object's achromatic pixels lie; at or above white_lightness its gray pixels
  // count as white, below black_lightness as black (0 = off).
  float shade_quantile = 0.75f;
  int white_lightness = 80;
  int black_lightness = 30;
  // Tinted grays: the object's gray pixels count as a hue when their mean colour has at
  // least tint_chroma of it (0 = off) and that hue already holds tint_min_share of the
  // object's votes (hazy trees are green).
  float tint_chroma = 5.0f;
  float tint_min_share = 0.2f;
  // No colour is claimed from fewer object pixels (in image pixels; 20 x 20).
  int min_pixels = 400;
};

struct ColourShare {
  ColourTerm term;
  float share;  // Fraction of the adjusted vote mass, in [0, 1].
};

struct ColourDescription {
  std::vector<ColourShare> shares;  // All terms with votes, largest first.
  std::string text;                 // "red", "red and white", or "" when unsure.
  int pixels = 0;                   // Object (foreground) pixels, in image pixels.
};

// Describes the colour of the object in `box` of `bgr` (8-bit, 3 channels), its pixels
// first multiplied by the per-channel `gain` (B, G, R; see ImageGain). Only the
// object's pixels vote (ForegroundMask in colour.cc); fewer than options.min_pixels of
// them, or an empty intersection of box and image, give an empty description.
ColourDescription DescribeColour(const cv::Mat& bgr, const cv::Rect2f& box,
                                 const ColourOptions& options = ColourOptions(),
                                 const cv::Vec3f& gain = cv::Vec3f(1, 1, 1));

// White-patch correction for a whole image, per channel (B, G, R): exposure brings the
// bright end (options.white_percentile of max(R, G, B)) to options.white_level, and a
// channel whose own bright end falls short is raised towards the others' (a colour
// cast; at most options.max_balance); each gain in [1, options.max_gain] (only
// brightens; 1 for an empty image). Compute once per image.
cv::Vec3f ImageGain(const cv::Mat& bgr, const ColourOptions& options = ColourOptions());

}  // namespace captioning

#endif  // TTR_SERVICES_CAPTIONING_COLOUR_H_
