// Colour naming: exact terms for unambiguous pixels, background discounting, two-colour
// objects, and the accuracy over the hand-labelled rendered crops in
// data/captioning/colour_crops.jsonl (test split; >= 80% required).
#include "services/captioning/colour.h"

#include <fstream>
#include <string>

#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "opencv2/imgcodecs.hpp"
#include "tests/captioning/render.h"
#include "tests/captioning/test_paths.h"

namespace captioning {
namespace {

TEST(NameBgrPixelTest, NamesUnambiguousColours) {
  EXPECT_STREQ(ColourTermName(NameBgrPixel(0, 0, 255)), "red");
  EXPECT_STREQ(ColourTermName(NameBgrPixel(0, 165, 255)), "orange");
  EXPECT_STREQ(ColourTermName(NameBgrPixel(0, 255, 255)), "yellow");
  EXPECT_STREQ(ColourTermName(NameBgrPixel(0, 160, 0)), "green");
  EXPECT_STREQ(ColourTermName(NameBgrPixel(255, 0, 0)), "blue");
  EXPECT_STREQ(ColourTermName(NameBgrPixel(128, 0, 128)), "purple");
  EXPECT_STREQ(ColourTermName(NameBgrPixel(180, 105, 255)), "pink");
  EXPECT_STREQ(ColourTermName(NameBgrPixel(19, 69, 139)), "brown");
  EXPECT_STREQ(ColourTermName(NameBgrPixel(5, 5, 5)), "black");
  EXPECT_STREQ(ColourTermName(NameBgrPixel(250, 250, 250)), "white");
  EXPECT_STREQ(ColourTermName(NameBgrPixel(128, 128, 128)), "gray");
}

TEST(NameBgrPixelTest, DarkShadesKeepTheirHueAndNearNeutralDarkIsBlack) {
  // Dark greens of a hedge in shade (L* 9-15, C*/L* 0.8-1.0) are green, not brown or
  // black; a red cabbage's dark purple is purple, not blue. Dark pixels with only a
  // slight cast (C*/L* below 0.6) stay black.
  struct Case {
    unsigned char b, g, r;
    const char* name;
  };
  for (const Case& c : {Case{20, 35, 25, "green"}, Case{16, 28, 20, "green"},
                        Case{55, 20, 60, "purple"}, Case{40, 15, 45, "purple"},
                        Case{36, 28, 28, "black"}, Case{30, 33, 35, "black"}}) {
    EXPECT_STREQ(ColourTermName(NameBgrPixel(c.b, c.g, c.r)), c.name)
        << int(c.r) << "," << int(c.g) << "," << int(c.b);
  }
}

TEST(DescribeColourTest, EmptyBoxGivesNoColour) {
  cv::Mat image(50, 50, CV_8UC3, cv::Scalar(0, 0, 255));
  EXPECT_EQ(DescribeColour(image, cv::Rect2f(60, 60, 10, 10)).text, "");
  EXPECT_TRUE(DescribeColour(image, cv::Rect2f(60, 60, 10, 10)).shares.empty());
}

TEST(DescribeColourTest, NoColourFromFewerPixelsThanTheMinimum) {
  // A 15 x 15 px dark bird against a blue sky, its box a little loose: no colour at all
  // (neither the bird's nor the sky's), as 225 px < min_pixels (400).
  cv::Mat image(200, 300, CV_8UC3, cv::Scalar(200, 120, 40));
  cv::rectangle(image, cv::Rect(140, 90, 15, 15), cv::Scalar(30, 30, 30), cv::FILLED);
  const ColourDescription d = DescribeColour(image, cv::Rect2f(138, 88, 19, 19));
  EXPECT_EQ(d.text, "");
  EXPECT_TRUE(d.shares.empty());
  EXPECT_LT(d.pixels, ColourOptions().min_pixels);
  // The same bird at 30 x 30 px is named.
  cv::rectangle(image, cv::Rect(140, 90, 30, 30), cv::Scalar(30, 30, 30), cv::FILLED);
  const ColourDescription big = DescribeColour(image, cv::Rect2f(137, 87, 36, 36));
  EXPECT_EQ(big.text, "black");
  EXPECT_GE(big.pixels, ColourOptions().min_pixels);
}

TEST(DescribeColourTest, ForegroundMaskKeepsTheObjectNotTheBackground) {
  // A red disc filling ~35% of a loose box on a textured green background.
  cv::Mat image(200, 200, CV_8UC3, cv::Scalar(40, 140, 40));
  cv::randn(image, cv::Scalar(40, 140, 40), cv::Scalar(12, 12, 12));
  cv::circle(image, cv::Point(100, 100), 34, cv::Scalar(30, 30, 200), cv::FILLED);
  const ColourDescription d = DescribeColour(image, cv::Rect2f(45, 45, 110, 110));
  EXPECT_EQ(d.text, "red");
  // About the disc's area (3,630 px), not the box's (12,100).
  EXPECT_GT(d.pixels, 2500);
  EXPECT_LT(d.pixels, 7000);
}

TEST(DescribeColourTest, AWhiteObjectInShadeIsWhiteAndAGrayOneGray) {
  // Dull light: the image's brightest is 200. A white box lit on one half (190) and in
  // shade on the other (120) is white; a uniformly mid-gray one (120) is gray.
  cv::Mat image(200, 300, CV_8UC3, cv::Scalar(60, 90, 70));
  cv::rectangle(image, cv::Rect(20, 50, 50, 100), cv::Scalar(190, 190, 190), cv::FILLED);
  cv::rectangle(image, cv::Rect(70, 50, 50, 100), cv::Scalar(120, 120, 120), cv::FILLED);
  cv::rectangle(image, cv::Rect(180, 50, 100, 100), cv::Scalar(120, 120, 120), cv::FILLED);
  cv::rectangle(image, cv::Rect(0, 0, 10, 10), cv::Scalar(200, 200, 200), cv::FILLED);
  const cv::Vec3f gain = ImageGain(image);
  EXPECT_EQ(DescribeColour(image, cv::Rect2f(15, 45, 110, 110), ColourOptions(), gain).text,
            "white");
  EXPECT_EQ(DescribeColour(image, cv::Rect2f(175, 45, 110, 110), ColourOptions(), gain).text,
            "gray");
}

TEST(DescribeColourTest, DiscountsTheBackgroundAroundALooseBox) {
  // A blue disc filling ~45% of its box on a white table: blue, not white.
  captioning_test::RenderSpec spec;
  spec.object_rgb = {30, 70, 190};
  spec.object_area = {55, 55, 50, 50};
  cv::Rect tight;
  cv::Mat image = captioning_test::RenderObject(spec, &tight);
  const cv::Rect2f loose(40, 40, 80, 80);
  EXPECT_EQ(DescribeColour(image, loose).text, "blue");
}

TEST(DescribeColourTest, HazyGrayGreenIsGreenAndNeutralGrayStaysGray) {
  // Trees in haze: bands of clear green (about a third of the votes), the rest a grayish
  // green whose chroma (about 11) is below that of a colour but whose tint is green:
  // green (gray without TintedGray). The same bands on a neutral gray object: gray.
  cv::Mat image(200, 300, CV_8UC3, cv::Scalar(150, 60, 40));
  for (int i = 0; i < 2; ++i) {
    const cv::Rect object(30 + 150 * i, 50, 100, 100);
    const cv::Scalar rest = i == 0 ? cv::Scalar(115, 135, 125) : cv::Scalar(128, 128, 128);
    cv::rectangle(image, object, rest, cv::FILLED);
    for (int y = object.y; y < object.y + object.height; y += 30) {
      cv::rectangle(image, cv::Rect(object.x, y, object.width, 8), cv::Scalar(50, 120, 50),
                    cv::FILLED);
    }
  }
  EXPECT_EQ(ColourTermName(NameBgrPixel(115, 135, 125)), std::string("gray"));
  const ColourDescription hazy = DescribeColour(image, cv::Rect2f(25, 45, 110, 110));
  ASSERT_FALSE(hazy.shares.empty());
  EXPECT_EQ(hazy.shares[0].term, ColourTerm::kGreen) << hazy.text;
  const ColourDescription gray = DescribeColour(image, cv::Rect2f(175, 45, 110, 110));
  ASSERT_FALSE(gray.shares.empty());
  EXPECT_EQ(gray.shares[0].term, ColourTerm::kGray) << gray.text;
}

TEST(DescribeColourTest, NamesTwoColourObjects) {
  // Left half red, right half white, on a dark background.
  cv::Mat image(120, 120, CV_8UC3, cv::Scalar(40, 40, 40));
  cv::rectangle(image, cv::Rect(20, 20, 40, 80), cv::Scalar(30, 30, 220), cv::FILLED);
  cv::rectangle(image, cv::Rect(60, 20, 40, 80), cv::Scalar(245, 245, 245), cv::FILLED);
  const ColourDescription d = DescribeColour(image, cv::Rect2f(20, 20, 80, 80));
  EXPECT_TRUE(d.text == "red and white" || d.text == "white and red") << d.text;
}

TEST(DescribeColourTest, SmallSecondColourIsNotNamed) {
  // 10% white stripe on a red object: just red.
  cv::Mat image(120, 120, CV_8UC3, cv::Scalar(40, 40, 40));
  cv::rectangle(image, cv::Rect(20, 20, 80, 80), cv::Scalar(30, 30, 220), cv::FILLED);
  cv::rectangle(image, cv::Rect(20, 56, 80, 8), cv::Scalar(245, 245, 245), cv::FILLED);
  EXPECT_EQ(DescribeColour(image, cv::Rect2f(20, 20, 80, 80)).text, "red");
}

cv::Vec3b Rgb(const nlohmann::json& j) {
  return cv::Vec3b(j[0].get<int>(), j[1].get<int>(), j[2].get<int>());
}

// Counts one labelled crop: right when the dominant colour term is the label;
// a miss is printed with what was named instead.
void CountCrop(const nlohmann::json& item, const ColourDescription& d, int* right, int* total) {
  const std::string dominant = d.shares.empty() ? "" : ColourTermName(d.shares[0].term);
  ++*total;
  if (dominant == item["label"]) {
    ++*right;
  } else {
    std::cout << "  " << item["id"] << ": labelled " << item["label"] << ", named " << dominant
              << " (" << d.text << ")\n";
  }
}

double CropAccuracy(const std::string& split, int* items) {
  std::ifstream in("data/captioning/colour_crops.jsonl");
  EXPECT_TRUE(in.good()) << "run from the repository root";
  std::string line;
  int right = 0, total = 0;
  unsigned seed = 100;
  while (std::getline(in, line)) {
    const nlohmann::json item = nlohmann::json::parse(line);
    if (item["split"] != split) continue;
    captioning_test::RenderSpec spec;
    spec.object_rgb = Rgb(item["rgb"]);
    spec.shape = item["shape"];
    spec.background = item["background"]["kind"];
    spec.background_rgb = Rgb(item["background"]["rgb"]);
    if (item["background"].contains("rgb2")) spec.background_rgb2 = Rgb(item["background"]["rgb2"]);
    spec.shading = item["shading"];
    spec.noise = item["noise"];
    spec.highlight = item["highlight"];
    spec.seed = seed++;
    cv::Rect object;
    cv::Mat image = captioning_test::RenderObject(spec, &object);
    // A detector-like box: 10% larger than the object on each side.
    const float mx = 0.1f * object.width, my = 0.1f * object.height;
    const cv::Rect2f box(object.x - mx, object.y - my, object.width + 2 * mx,
                         object.height + 2 * my);
    const ColourDescription d = DescribeColour(image, box);
    CountCrop(item, d, &right, &total);
  }
  *items = total;
  return total > 0 ? static_cast<double>(right) / total : 0.0;
}

TEST(ColourCropsTest, DominantColourRightOnAtLeast80PercentOfLabelledCrops) {
  int items = 0;
  const double accuracy = CropAccuracy("test", &items);
  std::cout << "colour crops (test split): " << items << " items, accuracy " << accuracy << "\n";
  EXPECT_GE(items, 30);
  EXPECT_GE(accuracy, 0.8);
}

// Crops of Debian's darknet photos, labelled by hand (data/captioning/photo_colour_crops.jsonl).
double PhotoCropAccuracy(const std::string& split, int* items) {
  std::ifstream in("data/captioning/photo_colour_crops.jsonl");
  EXPECT_TRUE(in.good()) << "run from the repository root";
  std::string line;
  int right = 0, total = 0;
  while (std::getline(in, line)) {
    const nlohmann::json item = nlohmann::json::parse(line);
    if (item["split"] != split) continue;
    const cv::Mat image = cv::imread(captioning_test::TestdataPath(item["image"]));
    EXPECT_FALSE(image.empty()) << item["image"] << "; " << captioning_test::kSetupHint;
    if (image.empty()) continue;
    const auto& b = item["box"];
    const ColourDescription d = DescribeColour(image, cv::Rect2f(b[0], b[1], b[2], b[3]),
                                               ColourOptions(), ImageGain(image));
    CountCrop(item, d, &right, &total);
  }
  *items = total;
  return total > 0 ? static_cast<double>(right) / total : 0.0;
}

// Rendered and photo crops are reported apart (docs/captioning.md has the figures).
TEST(ColourCropsTest, RenderedCropsAtLeast95PercentAndPhotoCropsReportedApart) {
  int rendered = 0, photo = 0;
  const double rendered_accuracy = CropAccuracy("test", &rendered);
  const double photo_accuracy = PhotoCropAccuracy("test", &photo);
  std::cout << "colour crops (test): rendered " << rendered << " items, accuracy "
            << rendered_accuracy << "; photo " << photo << " items, accuracy " << photo_accuracy
            << "\n";
  EXPECT_GE(photo, 30);
  EXPECT_GE(rendered_accuracy, 0.95);
  EXPECT_GE(photo_accuracy, 0.6);  // real photos are harder: shade, thin objects
}

TEST(ColourCropsTest, ValidationSplitsAreReported) {
  int rendered = 0, photo = 0;
  const double rendered_accuracy = CropAccuracy("val", &rendered);
  const double photo_accuracy = PhotoCropAccuracy("val", &photo);
  std::cout << "colour crops (val): rendered " << rendered << " items, accuracy "
            << rendered_accuracy << "; photo " << photo << " items, accuracy " << photo_accuracy
            << "\n";
  EXPECT_GE(rendered, 10);
  EXPECT_GE(photo, 25);
  EXPECT_GE(rendered_accuracy, 0.95);
  EXPECT_GE(photo_accuracy, 0.7);
}

}  // namespace
}  // namespace captioning
