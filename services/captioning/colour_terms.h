// Basic colour terms of single pixels (part of colour.h's interface; the CIELAB helpers
// are shared with colour.cc). Pure functions; thread-safe (the lookup table is built
// once, on first use).
#ifndef TTR_SERVICES_CAPTIONING_COLOUR_TERMS_H_
#define TTR_SERVICES_CAPTIONING_COLOUR_TERMS_H_

namespace captioning {

enum class ColourTerm {
  kRed, kOrange, kYellow, kGreen, kBlue, kPurple, kPink, kBrown, kBlack, kWhite, kGray
};
inline constexpr int kNumColourTerms = 11;

// "red", "orange", ..., "gray".
const char* ColourTermName(ColourTerm term);

// The basic colour term of one 8-bit sRGB pixel given as B, G, R.
ColourTerm NameBgrPixel(unsigned char b, unsigned char g, unsigned char r);

// CIELAB (D65) of an 8-bit sRGB colour.
struct Lab {
  float l, a, b;
};
Lab RgbToLab(float r8, float g8, float b8);

// The nearest prototype's term; the chroma rules below decide whether white, gray and
// black may be chosen at all.
ColourTerm NearestTerm(const Lab& p);

bool IsAchromaticTerm(ColourTerm t);

// CIELAB chroma from which a pixel is seen as coloured, never white, gray or black:
// a pale blue sky or a pale kite is coloured though near a gray prototype (chosen on
// the validation photo crops: 11-13 equally good).
constexpr float kMinChroma = 12.0f;

}  // namespace captioning

#endif  // TTR_SERVICES_CAPTIONING_COLOUR_TERMS_H_
