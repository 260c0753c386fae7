#include "services/captioning/colour.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "opencv2/imgproc.hpp"
#include "services/captioning/colour_terms.h"

namespace captioning {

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
  const Lab saturated{static_cast<float>(tint.l / tint.weight), static_cast<float>(k * a),
                      static_cast<float>(k * b)};
  const int hue = static_cast<int>(NearestTerm(saturated));
  double total = 0;
  for (double v : *votes) total += v;
  if (IsAchromaticTerm(static_cast<ColourTerm>(hue)) ||
      (*votes)[hue] < options.tint_min_share * total) {
    return;
  }
  (*votes)[hue] += (*votes)[gray];
  (*votes)[gray] = 0;
}

// The votes of a sample's pixels: inside the box (object pixels only, weighted towards
// the centre), in the background ring, and in the box's own edge band.
struct Votes {
  std::array<double, kNumColourTerms> inside{}, background{}, band{};
  double inside_total = 0, background_total = 0, band_total = 0;
  std::array<double, 101> achromatic_lightness{};  // Weighted L* histogram of white/gray/black.
  Tint tint;                                       // The gray pixels' mean colour.
};

// `small` is the sample after ObjectWhitePatch, `original` before it: white, gray and
// black are told from the pixel as it was, hues after the gain.
Votes CountVotes(const Sample& sample, const cv::Mat& original, const cv::Mat1b& fg,
                 const ColourOptions& options) {
  Votes v;
  const double ix0 = sample.ix0, iy0 = sample.iy0, ix1 = sample.ix1, iy1 = sample.iy1;
  const double cx = (ix0 + ix1) / 2, cy = (iy0 + iy1) / 2;
  const double sgx = std::max(0.5, options.centre_sigma * (ix1 - ix0));
  const double sgy = std::max(0.5, options.centre_sigma * (iy1 - iy0));
  const cv::Mat& small = sample.small;
  for (int y = 0; y < small.rows; ++y) {
    const cv::Vec3b* row = small.ptr<cv::Vec3b>(y);
    const cv::Vec3b* before = original.ptr<cv::Vec3b>(y);
    for (int x = 0; x < small.cols; ++x) {
      const ColourTerm t0 = NameBgrPixel(before[x][0], before[x][1], before[x][2]);
      const int t = static_cast<int>(
          IsAchromaticTerm(t0) ? t0 : NameBgrPixel(row[x][0], row[x][1], row[x][2]));
      const double px = x + 0.5, py = y + 0.5;
      if (!(px >= ix0 && px < ix1 && py >= iy0 && py < iy1)) {
        v.background[t] += 1;
        v.background_total += 1;
        continue;
      }
      const double edge = std::min({px - ix0, ix1 - px, py - iy0, iy1 - py});
      if (edge < 0.08 * std::max(ix1 - ix0, iy1 - iy0)) {
        v.band[t] += 1;
        v.band_total += 1;
      }
      if (!fg(y, x)) continue;
      const double dx = (px - cx) / sgx, dy = (py - cy) / sgy;
      const double w = std::exp(-0.5 * (dx * dx + dy * dy));
      v.inside[t] += w;
      v.inside_total += w;
      if (IsAchromaticTerm(static_cast<ColourTerm>(t))) {
        const Lab lab = RgbToLab(before[x][2], before[x][1], before[x][0]);
        v.achromatic_lightness[std::clamp(static_cast<int>(lab.l), 0, 100)] += w;
        if (t == static_cast<int>(ColourTerm::kGray)) v.tint.Add(lab, w);
      }
    }
  }
  return v;
}

// The object's votes as shares, each damped by its share of the background, largest
// first; the text names the dominant term and a large second one.
void NameFromVotes(const Votes& v, const ColourOptions& options, ColourDescription* out) {
  // No usable ring (box at the image border): the box's own edge band stands in.
  const bool use_band = v.background_total < 0.5 * v.band_total;
  const auto& bg = use_band ? v.band : v.background;
  const double bg_total = use_band ? v.band_total : v.background_total;
  std::array<double, kNumColourTerms> adjusted{};
  double adjusted_total = 0;
  for (int t = 0; t < kNumColourTerms; ++t) {
    const double bg_share = bg_total > 0 ? bg[t] / bg_total : 0.0;
    adjusted[t] = v.inside[t] / v.inside_total * (1.0 - options.background_discount * bg_share);
    adjusted_total += adjusted[t];
  }
  if (adjusted_total <= 0) return;
  for (int t = 0; t < kNumColourTerms; ++t) {
    if (adjusted[t] > 0) {
      out->shares.push_back({static_cast<ColourTerm>(t),
                             static_cast<float>(adjusted[t] / adjusted_total)});
    }
  }
  std::stable_sort(out->shares.begin(), out->shares.end(),
                   [](const ColourShare& a, const ColourShare& b) { return a.share > b.share; });
  if (out->shares.empty() || out->shares[0].share < options.min_share) return;
  out->text = ColourTermName(out->shares[0].term);
  if (out->shares.size() > 1 && out->shares[1].share >= options.second_min_share &&
      out->shares[1].share >= options.second_min_ratio * out->shares[0].share) {
    out->text += std::string(" and ") + ColourTermName(out->shares[1].term);
  }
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
  Votes votes = CountVotes(sample, original, fg, options);
  if (votes.inside_total <= 0) return out;
  ShadeGray(votes.achromatic_lightness, options, &votes.inside);
  TintedGray(votes.tint, options, &votes.inside);
  NameFromVotes(votes, options, &out);
  return out;
}

}  // namespace captioning
