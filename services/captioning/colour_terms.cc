// The 11 basic colour terms of single pixels: sRGB -> CIELAB, nearest hand-picked
// prototype (lightness down-weighted), with the chroma rules that keep pale and dark
// colours coloured; a 32^3 lookup table for NameBgrPixel.
#include "services/captioning/colour_terms.h"

#include <array>
#include <cmath>
#include <vector>

namespace captioning {
namespace {

float SrgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float LabF(float t) {
  return t > 0.008856f ? std::cbrt(t) : (7.787f * t + 16.0f / 116.0f);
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

// A dark pixel (L* < kDarkLightness) is coloured from a lower chroma when that chroma is
// large for its lightness (CIE saturation C*/L* >= kDarkSaturation): a hedge in shade
// keeps its green, while a black cap's slight blue cast (C*/L* about 0.4) stays black.
// Chosen on the validation photo crops (0.6-0.7 with a floor of 3 equally good; 0.5
// turns the cap blue, a floor of 4 loses the hedge: both are near ties).
constexpr float kDarkLightness = 30.0f;
constexpr float kDarkSaturation = 0.6f;
constexpr float kDarkMinChroma = 3.0f;

}  // namespace

Lab RgbToLab(float r8, float g8, float b8) {
  const float r = SrgbToLinear(r8 / 255.f), g = SrgbToLinear(g8 / 255.f),
              b = SrgbToLinear(b8 / 255.f);
  const float x = (0.4124f * r + 0.3576f * g + 0.1805f * b) / 0.95047f;
  const float y = 0.2126f * r + 0.7152f * g + 0.0722f * b;
  const float z = (0.0193f * r + 0.1192f * g + 0.9505f * b) / 1.08883f;
  const float fx = LabF(x), fy = LabF(y), fz = LabF(z);
  return {116.f * fy - 16.f, 500.f * (fx - fy), 200.f * (fy - fz)};
}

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

namespace {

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

}  // namespace captioning
