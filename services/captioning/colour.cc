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

// Typical sRGB instances of each basic colour term (several shades each).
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
    {ColourTerm::kBlue, 0, 0, 255},      {ColourTerm::kBlue, 30, 80, 200},
    {ColourTerm::kBlue, 70, 130, 180},   {ColourTerm::kBlue, 20, 40, 120},
    {ColourTerm::kBlue, 100, 160, 230},  {ColourTerm::kBlue, 0, 150, 220},
    {ColourTerm::kBlue, 10, 20, 70},     {ColourTerm::kPurple, 128, 0, 128},
    {ColourTerm::kPurple, 120, 60, 170}, {ColourTerm::kPurple, 80, 30, 110},
    {ColourTerm::kPurple, 160, 100, 200}, {ColourTerm::kPurple, 180, 0, 180},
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

ColourTerm NearestTerm(const Lab& p) {
  static const std::vector<Lab> kLabs = [] {
    std::vector<Lab> labs;
    for (const Prototype& q : kPrototypes) labs.push_back(RgbToLab(q.r, q.g, q.b));
    return labs;
  }();
  float best = 1e30f;
  ColourTerm term = ColourTerm::kGray;
  for (size_t i = 0; i < kLabs.size(); ++i) {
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

float ImageGain(const cv::Mat& bgr, const ColourOptions& options) {
  if (bgr.empty() || bgr.type() != CV_8UC3) return 1.0f;
  cv::Mat small;
  const double scale = std::min(1.0, 96.0 / std::max(bgr.cols, bgr.rows));
  cv::resize(bgr, small, cv::Size(), scale, scale, cv::INTER_AREA);
  std::array<int, 256> histogram{};
  for (int y = 0; y < small.rows; ++y) {
    const cv::Vec3b* row = small.ptr<cv::Vec3b>(y);
    for (int x = 0; x < small.cols; ++x) {
      ++histogram[std::max({row[x][0], row[x][1], row[x][2]})];
    }
  }
  const double target = options.white_percentile * small.total();
  double seen = 0;
  int level = 255;
  for (int v = 0; v < 256; ++v) {
    seen += histogram[v];
    if (seen >= target) {
      level = v;
      break;
    }
  }
  return std::clamp(options.white_level / std::max(1, level), 1.0f, options.max_gain);
}

ColourDescription DescribeColour(const cv::Mat& bgr, const cv::Rect2f& box,
                                 const ColourOptions& options, float gain) {
  ColourDescription out;
  const cv::Rect image(0, 0, bgr.cols, bgr.rows);
  const cv::Rect inner = cv::Rect(cv::Point(static_cast<int>(std::floor(box.x)),
                                            static_cast<int>(std::floor(box.y))),
                                  cv::Point(static_cast<int>(std::ceil(box.x + box.width)),
                                            static_cast<int>(std::ceil(box.y + box.height)))) &
                         image;
  if (bgr.empty() || bgr.type() != CV_8UC3 || inner.area() <= 0) return out;
  const int ring = std::max(
      1, static_cast<int>(options.ring_fraction * std::max(inner.width, inner.height)));
  const cv::Rect outer = cv::Rect(inner.x - ring, inner.y - ring, inner.width + 2 * ring,
                                  inner.height + 2 * ring) & image;
  // Resample the outer region so the cost does not grow with the box.
  const double scale = std::min(
      1.0, options.sample_side / static_cast<double>(std::max(inner.width, inner.height)));
  cv::Mat small;
  cv::resize(bgr(outer), small, cv::Size(), scale, scale, cv::INTER_AREA);
  if (small.empty()) return out;
  if (gain != 1.0f) small.convertTo(small, CV_8UC3, gain);
  const double sx = static_cast<double>(small.cols) / outer.width;
  const double sy = static_cast<double>(small.rows) / outer.height;
  const double ix0 = (inner.x - outer.x) * sx, iy0 = (inner.y - outer.y) * sy;
  const double ix1 = ix0 + inner.width * sx, iy1 = iy0 + inner.height * sy;
  const double cx = (ix0 + ix1) / 2, cy = (iy0 + iy1) / 2;
  const double sgx = std::max(0.5, options.centre_sigma * (ix1 - ix0));
  const double sgy = std::max(0.5, options.centre_sigma * (iy1 - iy0));
  std::array<double, kNumColourTerms> inside{}, background{}, band{};
  double inside_total = 0, background_total = 0, band_total = 0;
  for (int y = 0; y < small.rows; ++y) {
    const cv::Vec3b* row = small.ptr<cv::Vec3b>(y);
    for (int x = 0; x < small.cols; ++x) {
      const int t = static_cast<int>(NameBgrPixel(row[x][0], row[x][1], row[x][2]));
      const double px = x + 0.5, py = y + 0.5;
      if (px >= ix0 && px < ix1 && py >= iy0 && py < iy1) {
        const double dx = (px - cx) / sgx, dy = (py - cy) / sgy;
        const double w = std::exp(-0.5 * (dx * dx + dy * dy));
        inside[t] += w;
        inside_total += w;
        const double edge = std::min({px - ix0, ix1 - px, py - iy0, iy1 - py});
        if (edge < 0.08 * std::max(ix1 - ix0, iy1 - iy0)) {
          band[t] += 1;
          band_total += 1;
        }
      } else {
        background[t] += 1;
        background_total += 1;
      }
    }
  }
  if (inside_total <= 0) return out;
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
