// Colour attributes measured from pixels: each pixel gets one of the 11 basic colour
// terms (nearest hand-picked prototype in CIELAB, lightness down-weighted so shading
// keeps the hue), votes are weighted towards the box centre, and terms that also
// dominate a ring just outside the box (the background) are discounted. The result is
// the dominant term, or two terms ("red and white") when a second one holds a large
// share. Pure functions; thread-safe (the lookup table is built once, on first use).
#ifndef TTR_SERVICES_CAPTIONING_COLOUR_H_
#define TTR_SERVICES_CAPTIONING_COLOUR_H_

#include <string>
#include <vector>

#include "opencv2/core.hpp"

namespace captioning {

enum class ColourTerm {
  kRed, kOrange, kYellow, kGreen, kBlue, kPurple, kPink, kBrown, kBlack, kWhite, kGray
};
inline constexpr int kNumColourTerms = 11;

// "red", "orange", ..., "gray".
const char* ColourTermName(ColourTerm term);

// The basic colour term of one 8-bit sRGB pixel given as B, G, R.
ColourTerm NameBgrPixel(unsigned char b, unsigned char g, unsigned char r);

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
};

struct ColourShare {
  ColourTerm term;
  float share;  // Fraction of the adjusted vote mass, in [0, 1].
};

struct ColourDescription {
  std::vector<ColourShare> shares;  // All terms with votes, largest first.
  std::string text;                 // "red", "red and white", or "" when unsure.
};

// Describes the colour of the object in `box` of `bgr` (8-bit, 3 channels), its pixels
// first multiplied by `gain` (see ImageGain). An empty intersection of box and image
// gives an empty description.
ColourDescription DescribeColour(const cv::Mat& bgr, const cv::Rect2f& box,
                                 const ColourOptions& options = ColourOptions(),
                                 float gain = 1.0f);

// White-patch exposure correction for a whole image: the gain that brings its bright
// end (options.white_percentile of max(R, G, B)) to options.white_level, clamped to
// [1, options.max_gain] (only brightens; 1 for an empty image). Compute once per image.
float ImageGain(const cv::Mat& bgr, const ColourOptions& options = ColourOptions());

}  // namespace captioning

#endif  // TTR_SERVICES_CAPTIONING_COLOUR_H_
