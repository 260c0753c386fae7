#include "services/captioning/colour.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "opencv2/imgproc.hpp"

namespace captioning {
namespace {

struct Lab {
  float l, a, b;
};

float SrgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float LabF(float t) {
  return t > 0.008856f ? std::cbrt(t) : (7.787f * t + 16.0f / 116.0f);
}

Lab RgbToLab(float r8, float g8, float b8) {
  const float r = SrgbToLinear(r8 / 255.f), g = SrgbToLinear(g8 / 255.f),
              b = SrgbToLinear(b8 / 255.f);
  const float x = (0.4124f * r + 0.3576f * g + 0.1805f * b) / 0.95047f;
  const float y = 0.2126f * r + 0.7152f * g + 0.0722f * b;
  const float z = (0.0193f * r + 0.1192f * g + 0.9505f * b) / 1.08883f;
  const float fx = LabF(x), fy = LabF(y), fz = LabF(z);
  return {116.f * fy - 16.f, 500.f * (fx - fy), 200.f * (fy - fz)};
}

struct Prototype {
  ColourTerm term;
  unsigned char r, g, b;
};

// Typical sRGB instances of each basic colour term (several shades each, down to the
// dark shades of green and purple that objects in shade show: a hedge, a red cabbage).
constexpr Prototype kPrototypes[] = {
    {ColourTerm::kRed, 255, 0, 0},       {ColourTerm::kRed, 200, 30, 30},
    {ColourTerm::kRed, 140, 15, 20},     {ColourTerm::kRed, 220, 20, 60},
    {ColourTerm::kRed, 100, 10, 15},     {ColourTerm::kOrange, 255, 165, 0},
    {ColourTerm::kOrange, 255, 130, 30}, {ColourTerm::kOrange, 230, 110, 20},
    {ColourTerm::kOrange, 250, 150, 80}, {ColourTerm::kYellow, 255, 255, 0},
    {ColourTerm::kYellow, 240, 220, 60}, {ColourTerm::kYellow, 250, 235, 130},
    {ColourTerm::kYellow, 210, 190, 40}, {ColourTerm::kGreen, 0, 128, 0},
    {ColourTerm::kGreen, 0, 200, 0},     {ColourTerm::kGreen, 100, 180, 80},
    {ColourTerm::kGreen, 30, 90, 40},    {ColourTerm::kGreen, 150, 200, 60},
    {ColourTerm::kGreen, 0, 160, 120},   {ColourTerm::kGreen, 100, 120, 40},
    {ColourTerm::kGreen, 20, 50, 25},
    {ColourTerm::kBlue, 0, 0, 255},      {ColourTerm::kBlue, 30, 80, 200},
    {ColourTerm::kBlue, 70, 130, 180},   {ColourTerm::kBlue, 20, 40, 120},
    {ColourTerm::kBlue, 100, 160, 230},  {ColourTerm::kBlue, 0, 150, 220},
    {ColourTerm::kBlue, 10, 20, 70},     {ColourTerm::kPurple, 128, 0, 128},
    {ColourTerm::kPurple, 120, 60, 170}, {ColourTerm::kPurple, 80, 30, 110},
    {ColourTerm::kPurple, 160, 100, 200}, {ColourTerm::kPurple, 180, 0, 180},
    {ColourTerm::kPurple, 70, 20, 70},   {ColourTerm::kPurple, 50, 15, 55},
    {ColourTerm::kPink, 255, 192, 203},  {ColourTerm::kPink, 255, 105, 180},
    {ColourTerm::kPink, 230, 140, 170},  {ColourTerm::kPink, 220, 60, 140},
    {ColourTerm::kBrown, 139, 69, 19},   {ColourTerm::kBrown, 110, 70, 40},
    {ColourTerm::kBrown, 160, 110, 60},  {ColourTerm::kBrown, 90, 55, 30},
    {ColourTerm::kBrown, 70, 40, 25},    {ColourTerm::kBrown, 180, 130, 80},
    {ColourTerm::kBlack, 0, 0, 0},       {ColourTerm::kBlack, 30, 30, 30},
    {ColourTerm::kBlack, 25, 25, 40},    {ColourTerm::kWhite, 255, 255, 255},
    {ColourTerm::kWhite, 235, 235, 235}, {ColourTerm::kWhite, 220, 225, 230},
    {ColourTerm::kGray, 128, 128, 128},  {ColourTerm::kGray, 90, 90, 90},
    {ColourTerm::kGray, 170, 170, 170},  {ColourTerm::kGray, 110, 115, 125},
    {ColourTerm::kGray, 60, 60, 60},
};

constexpr float kLightnessWeight = 0.6f;  // Shading moves lightness more than hue.

// CIELAB chroma from which a pixel is seen as coloured, never white, gray or black:
// a pale blue sky or a pale kite is coloured though near a gray prototype (chosen on
// the validation photo crops: 11-13 equally good).
constexpr float kMinChroma = 12.0f;

// A dark pixel (L* < kDarkLightness) is coloured from a lower chroma when that chroma is
// large for its lightness (CIE saturation C*/L* >= kDarkSaturation): a hedge in shade
// keeps its green, while a black cap's slight blue cast (C*/L* about 0.4) stays black.
// Chosen on the validation photo crops (0.6-0.7 with a floor of 3 equally good; 0.5
// turns the cap blue, a floor of 4 loses the hedge: both are near ties).
constexpr float kDarkLightness = 30.0f;
constexpr float kDarkSaturation = 0.6f;
constexpr float kDarkMinChroma = 3.0f;

bool IsAchromaticTerm(ColourTerm t) {
  return t == ColourTerm::kWhite || t == ColourTerm::kGray || t == ColourTerm::kBlack;
}

ColourTerm NearestTerm(const Lab& p) {
  static const std::vector<Lab> kLabs = [] {
    std::vector<Lab> labs;
    for (const Prototype& q : kPrototypes) labs.push_back(RgbToLab(q.r, q.g, q.b));
    return labs;
  }();
  float best = 1e30f;
  ColourTerm term = ColourTerm::kGray;
  const float chroma = std::sqrt(p.a * p.a + p.b * p.b);
  const bool coloured = chroma >= kMinChroma ||
                        (p.l < kDarkLightness && chroma >= kDarkMinChroma &&
                         chroma >= kDarkSaturation * p.l);
  for (size_t i = 0; i < kLabs.size(); ++i) {
    if (coloured && IsAchromaticTerm(kPrototypes[i].term)) continue;
    const float dl = kLightnessWeight * (p.l - kLabs[i].l), da = p.a - kLabs[i].a,
                db = p.b - kLabs[i].b;
    const float d = dl * dl + da * da + db * db;
    if (d < best) {
      best = d;
      term = kPrototypes[i].term;
    }
  }
  return term;
}

// 32 levels per channel -> term, built once.
const std::array<unsigned char, 32 * 32 * 32>& TermTable() {
  static const auto* table = [] {
    auto* t = new std::array<unsigned char, 32 * 32 * 32>();
    for (int b = 0; b < 32; ++b)
      for (int g = 0; g < 32; ++g)
        for (int r = 0; r < 32; ++r)
          (*t)[(b * 32 + g) * 32 + r] = static_cast<unsigned char>(
              NearestTerm(RgbToLab(r * 8 + 4.f, g * 8 + 4.f, b * 8 + 4.f)));
    return t;
  }();
  return *table;
}

}  // namespace

const char* ColourTermName(ColourTerm term) {
  static const char* const kNames[kNumColourTerms] = {
      "red", "orange", "yellow", "green", "blue", "purple",
      "pink", "brown", "black", "white", "gray"};
  return kNames[static_cast<int>(term)];
}

ColourTerm NameBgrPixel(unsigned char b, unsigned char g, unsigned char r) {
  return static_cast<ColourTerm>(TermTable()[((b >> 3) * 32 + (g >> 3)) * 32 + (r >> 3)]);
}

cv::Vec3f ImageGain(const cv::Mat& bgr, const ColourOptions& options) {
  if (bgr.empty() || bgr.type() != CV_8UC3) return cv::Vec3f(1, 1, 1);
  cv::Mat small;
  const double scale = std::min(1.0, 96.0 / std::max(bgr.cols, bgr.rows));
  cv::resize(bgr, small, cv::Size(), scale, scale, cv::INTER_AREA);
  // Histograms of max(B, G, R) (exposure) and of each channel (white balance).
  std::array<std::array<int, 256>, 4> histogram{};
  for (int y = 0; y < small.rows; ++y) {
    const cv::Vec3b* row = small.ptr<cv::Vec3b>(y);
    for (int x = 0; x < small.cols; ++x) {
      ++histogram[3][std::max({row[x][0], row[x][1], row[x][2]})];
      for (int c = 0; c < 3; ++c) ++histogram[c][row[x][c]];
    }
  }
  const double target = options.white_percentile * small.total();
  std::array<int, 4> level{255, 255, 255, 255};
  for (int c = 0; c < 4; ++c) {
    double seen = 0;
    for (int v = 0; v < 256; ++v) {
      seen += histogram[c][v];
      if (seen >= target) {
        level[c] = v;
        break;
      }
    }
  }
  const float exposure =
      std::clamp(options.white_level / std::max(1, level[3]), 1.0f, options.max_gain);
  cv::Vec3f gain;
  for (int c = 0; c < 3; ++c) {
    // A channel whose bright end falls short of the brightest's is a colour cast.
    const float balance = std::clamp(static_cast<float>(level[3]) / std::max(1, level[c]), 1.0f,
                                     options.max_balance);
    gain[c] = std::min(exposure * balance, options.max_gain);
  }
  return gain;
}

namespace {

// The region around a box, resampled to about options.sample_side pixels a side and
// corrected by `gain`, with the box's place in it.
struct Sample {
  cv::Mat small;                         // Box plus background ring, 8-bit BGR.
  double ix0 = 0, iy0 = 0, ix1 = 0, iy1 = 0;  // The box in `small`.
  double pixel_area = 1;                 // Image pixels per sample pixel.
};

bool SampleBox(const cv::Mat& bgr, const cv::Rect2f& box, const ColourOptions& options,
               const cv::Vec3f& gain, Sample* out) {
  const cv::Rect image(0, 0, bgr.cols, bgr.rows);
  const cv::Rect inner = cv::Rect(cv::Point(static_cast<int>(std::floor(box.x)),
                                            static_cast<int>(std::floor(box.y))),
                                  cv::Point(static_cast<int>(std::ceil(box.x + box.width)),
                                            static_cast<int>(std::ceil(box.y + box.height)))) &
                         image;
  if (bgr.empty() || bgr.type() != CV_8UC3 || inner.area() <= 0) return false;
  const int ring = std::max(
      1, static_cast<int>(options.ring_fraction * std::max(inner.width, inner.height)));
  const cv::Rect outer = cv::Rect(inner.x - ring, inner.y - ring, inner.width + 2 * ring,
                                  inner.height + 2 * ring) & image;
  // Resample the outer region so the cost does not grow with the box.
  const double scale = std::min(
      1.0, options.sample_side / static_cast<double>(std::max(inner.width, inner.height)));
  cv::resize(bgr(outer), out->small, cv::Size(), scale, scale, cv::INTER_AREA);
  if (out->small.empty()) return false;
  if (gain != cv::Vec3f(1, 1, 1)) {
    cv::multiply(out->small, cv::Scalar(gain[0], gain[1], gain[2]), out->small);
  }
  const double sx = static_cast<double>(out->small.cols) / outer.width;
  const double sy = static_cast<double>(out->small.rows) / outer.height;
  out->ix0 = (inner.x - outer.x) * sx;
  out->iy0 = (inner.y - outer.y) * sy;
  out->ix1 = out->ix0 + inner.width * sx;
  out->iy1 = out->iy0 + inner.height * sy;
  out->pixel_area = 1.0 / (sx * sy);
  return true;
}

cv::Rect BoxInSample(const Sample& s) {
  return cv::Rect(cv::Point(static_cast<int>(std::lround(s.ix0)),
                            static_cast<int>(std::lround(s.iy0))),
                  cv::Point(static_cast<int>(std::lround(s.ix1)),
                            static_cast<int>(std::lround(s.iy1)))) &
         cv::Rect(0, 0, s.small.cols, s.small.rows);
}

// Contrast mask: a box pixel is the object's when its CIELAB colour is farther than
// options.contrast_distance from every one of (up to 48) background ring pixels.
cv::Mat1b ContrastMask(const Sample& s, const cv::Rect& box, const ColourOptions& options) {
  cv::Mat lab;  // 8-bit: L* x 2.55, a* + 128, b* + 128.
  cv::cvtColor(s.small, lab, cv::COLOR_BGR2Lab);
  std::vector<cv::Vec3i> ring;
  for (int y = 0; y < lab.rows; ++y) {
    const cv::Vec3b* row = lab.ptr<cv::Vec3b>(y);
    for (int x = 0; x < lab.cols; ++x) {
      if (!box.contains(cv::Point(x, y))) ring.emplace_back(row[x][0], row[x][1], row[x][2]);
    }
  }
  const size_t step = std::max<size_t>(1, ring.size() / 48);
  std::vector<cv::Vec3i> bg;
  for (size_t i = 0; i < ring.size(); i += step) bg.push_back(ring[i]);
  // Squared distance in L* units, with L stored x 2.55: (dL / 2.55)^2 ~ dL^2 * 0.154.
  const int limit = static_cast<int>(options.contrast_distance * options.contrast_distance * 100);
  cv::Mat1b fg(s.small.size(), static_cast<unsigned char>(0));
  for (int y = box.y; y < box.y + box.height; ++y) {
    const cv::Vec3b* row = lab.ptr<cv::Vec3b>(y);
    for (int x = box.x; x < box.x + box.width; ++x) {
      bool far = true;
      for (const cv::Vec3i& q : bg) {
        const int dl = row[x][0] - q[0], da = row[x][1] - q[1], db = row[x][2] - q[2];
        if (dl * dl * 15 + (da * da + db * db) * 100 <= limit) {
          far = false;
          break;
        }
      }
      fg(y, x) = far ? 1 : 0;
    }
  }
  return fg;
}

// The object's pixels in the sample, when the ring around the box is wide enough to
// learn the background from and the mask keeps a plausible share of the box: GrabCut
// seeded by the box (options.grabcut_iterations > 0; about 10x the cost) or the
// contrast mask; otherwise the whole box.
cv::Mat1b ForegroundMask(const Sample& s, const ColourOptions& options) {
  cv::Mat1b mask(s.small.size(), static_cast<unsigned char>(0));
  const cv::Rect box = BoxInSample(s);
  if (box.area() <= 0) return mask;
  const double outside = static_cast<double>(s.small.total() - box.area());
  if (box.width >= 4 && box.height >= 4 && outside >= options.min_ring_share * s.small.total()) {
    cv::Mat1b fg;
    if (options.grabcut_iterations > 0) {
      cv::Mat cut(s.small.size(), CV_8U, cv::Scalar(cv::GC_BGD)), bgd, fgd;
      try {
        cv::grabCut(s.small, cut, box, bgd, fgd, options.grabcut_iterations,
                    cv::GC_INIT_WITH_RECT);
        fg = ((cut == cv::GC_FGD) | (cut == cv::GC_PR_FGD)) / 255;
      } catch (const cv::Exception&) {
        // Degenerate colour models (a flat region): fall back to the box.
      }
    } else if (options.contrast_distance > 0) {
      fg = ContrastMask(s, box, options);
    }
    if (!fg.empty() && cv::countNonZero(fg) >= options.min_foreground_share * box.area()) {
      return fg;
    }

  }
  mask(box).setTo(1);
  return mask;
}

// An object in shade: its pixels are brightened so that its own bright end
// (options.object_white_percentile of max(B, G, R) over the foreground) reaches
// options.object_white_level, by at most options.max_object_gain, before naming.
void ObjectWhitePatch(const cv::Mat1b& fg, const ColourOptions& options, cv::Mat* small) {
  if (options.max_object_gain <= 1.0f) return;
  std::array<int, 256> histogram{};
  int n = 0;
  for (int y = 0; y < small->rows; ++y) {
    const cv::Vec3b* row = small->ptr<cv::Vec3b>(y);
    for (int x = 0; x < small->cols; ++x) {
      if (!fg(y, x)) continue;
      ++histogram[std::max({row[x][0], row[x][1], row[x][2]})];
      ++n;
    }
  }
  int level = 255;
  double seen = 0;
  for (int v = 0; v < 256 && n > 0; ++v) {
    seen += histogram[v];
    if (seen >= options.object_white_percentile * n) {
      level = v;
      break;
    }
  }
  const float gain =
      std::clamp(options.object_white_level / std::max(1, level), 1.0f, options.max_object_gain);
  if (gain > 1.0f) small->convertTo(*small, CV_8UC3, gain);
}

// Shading: a white object's shaded side reads gray, and so does a black object's lit
// side under dull light. Of the object's white, gray and black pixels, the lightness
// below which options.shade_quantile of them lie tells what surface it is: at or above
// options.white_lightness the gray votes are white, below options.black_lightness black.
void ShadeGray(const std::array<double, 101>& lightness, const ColourOptions& options,
               std::array<double, kNumColourTerms>* votes) {
  double total = 0;
  for (double w : lightness) total += w;
  if (total <= 0 || options.shade_quantile <= 0) return;
  double seen = 0;
  int q = 100;
  for (int l = 0; l <= 100; ++l) {
    seen += lightness[l];
    if (seen >= options.shade_quantile * total) {
      q = l;
      break;
    }
  }
  const int gray = static_cast<int>(ColourTerm::kGray);
  int into = -1;
  if (q >= options.white_lightness) into = static_cast<int>(ColourTerm::kWhite);
  if (q < options.black_lightness) into = static_cast<int>(ColourTerm::kBlack);
  if (into < 0) return;
  (*votes)[into] += (*votes)[gray];
  (*votes)[gray] = 0;
}

// The weighted mean CIELAB colour of some pixels.
struct Tint {
  double l = 0, a = 0, b = 0, weight = 0;
  void Add(const Lab& p, double w) {
    l += w * p.l;
    a += w * p.a;
    b += w * p.b;
    weight += w;
  }
};

// Haze and shade take the chroma out of a coloured surface pixel by pixel, but not its
// hue: gray pixels whose mean colour has a consistent tint (mean chroma >=
// options.tint_chroma; noise averages out) of a hue the object also shows outright
// (that term holds >= options.tint_min_share of the votes) count as that hue (hazy
// trees are green, not gray).
void TintedGray(const Tint& tint, const ColourOptions& options,
                std::array<double, kNumColourTerms>* votes) {
  const int gray = static_cast<int>(ColourTerm::kGray);
  if (options.tint_chroma <= 0 || tint.weight <= 0 || (*votes)[gray] <= 0) return;
  const double a = tint.a / tint.weight, b = tint.b / tint.weight;
  const double chroma = std::hypot(a, b);
  if (chroma < options.tint_chroma) return;
  // The same lightness and hue, just saturated enough to be named as a colour.
  const double k = (kMinChroma + 1.0) / chroma;
  const int hue = static_cast<int>(NearestTerm(
      {static_cast<float>(tint.l / tint.weight), static_cast<float>(k * a), static_cast<float>(k * b)}));
  double total = 0;
  for (double v : *votes) total += v;
  if (IsAchromaticTerm(static_cast<ColourTerm>(hue)) ||
      (*votes)[hue] < options.tint_min_share * total) {
    return;
  }
  (*votes)[hue] += (*votes)[gray];
  (*votes)[gray] = 0;
}

}  // namespace

ColourDescription DescribeColour(const cv::Mat& bgr, const cv::Rect2f& box,
                                 const ColourOptions& options, const cv::Vec3f& gain) {
  ColourDescription out;
  Sample sample;
  if (!SampleBox(bgr, box, options, gain, &sample)) return out;
  const cv::Mat1b fg = ForegroundMask(sample, options);
  const cv::Mat original = sample.small.clone();
  out.pixels = static_cast<int>(cv::countNonZero(fg) * sample.pixel_area);
  if (out.pixels < options.min_pixels) return out;  // Too few pixels to tell a colour.
  ObjectWhitePatch(fg, options, &sample.small);
  const double ix0 = sample.ix0, iy0 = sample.iy0, ix1 = sample.ix1, iy1 = sample.iy1;
  const double cx = (ix0 + ix1) / 2, cy = (iy0 + iy1) / 2;
  const double sgx = std::max(0.5, options.centre_sigma * (ix1 - ix0));
  const double sgy = std::max(0.5, options.centre_sigma * (iy1 - iy0));
  std::array<double, kNumColourTerms> inside{}, background{}, band{};
  double inside_total = 0, background_total = 0, band_total = 0;
  std::array<double, 101> achromatic_lightness{};  // Weighted L* histogram of white/gray/black.
  Tint tint;  // The gray pixels' mean colour.
  const cv::Mat& small = sample.small;
  for (int y = 0; y < small.rows; ++y) {
    const cv::Vec3b* row = small.ptr<cv::Vec3b>(y);
    const cv::Vec3b* before = original.ptr<cv::Vec3b>(y);
    for (int x = 0; x < small.cols; ++x) {
      // White, gray and black are told from the pixel as it was; hues after the gain.
      const ColourTerm t0 = NameBgrPixel(before[x][0], before[x][1], before[x][2]);
      const int t = static_cast<int>(IsAchromaticTerm(t0) ? t0
                                                      : NameBgrPixel(row[x][0], row[x][1], row[x][2]));
      const double px = x + 0.5, py = y + 0.5;
      if (px >= ix0 && px < ix1 && py >= iy0 && py < iy1) {
        const double edge = std::min({px - ix0, ix1 - px, py - iy0, iy1 - py});
        if (edge < 0.08 * std::max(ix1 - ix0, iy1 - iy0)) {
          band[t] += 1;
          band_total += 1;
        }
        if (!fg(y, x)) continue;
        const double dx = (px - cx) / sgx, dy = (py - cy) / sgy;
        const double w = std::exp(-0.5 * (dx * dx + dy * dy));
        inside[t] += w;
        inside_total += w;
        if (IsAchromaticTerm(static_cast<ColourTerm>(t))) {
          const Lab lab = RgbToLab(before[x][2], before[x][1], before[x][0]);
          achromatic_lightness[std::clamp(static_cast<int>(lab.l), 0, 100)] += w;
          if (t == static_cast<int>(ColourTerm::kGray)) tint.Add(lab, w);
        }
      } else {
        background[t] += 1;
        background_total += 1;
      }
    }
  }
  if (inside_total <= 0) return out;
  ShadeGray(achromatic_lightness, options, &inside);
  TintedGray(tint, options, &inside);
  // No usable ring (box at the image border): the box's own edge band stands in.
  const bool use_band = background_total < 0.5 * band_total;
  const auto& bg = use_band ? band : background;
  const double bg_total = use_band ? band_total : background_total;
  std::array<double, kNumColourTerms> adjusted{};
  double adjusted_total = 0;
  for (int t = 0; t < kNumColourTerms; ++t) {
    const double bg_share = bg_total > 0 ? bg[t] / bg_total : 0.0;
    adjusted[t] = inside[t] / inside_total * (1.0 - options.background_discount * bg_share);
    adjusted_total += adjusted[t];
  }
  if (adjusted_total <= 0) return out;
  for (int t = 0; t < kNumColourTerms; ++t) {
    if (adjusted[t] > 0) {
      out.shares.push_back({static_cast<ColourTerm>(t),
                            static_cast<float>(adjusted[t] / adjusted_total)});
    }
  }
  std::stable_sort(out.shares.begin(), out.shares.end(),
                   [](const ColourShare& a, const ColourShare& b) { return a.share > b.share; });
  if (out.shares.empty() || out.shares[0].share < options.min_share) return out;
  out.text = ColourTermName(out.shares[0].term);
  if (out.shares.size() > 1 && out.shares[1].share >= options.second_min_share &&
      out.shares[1].share >= options.second_min_ratio * out.shares[0].share) {
    out.text += std::string(" and ") + ColourTermName(out.shares[1].term);
  }
  return out;
}

}  // namespace captioning
