// Renders test scenes for the captioning tests: an object of a known sRGB colour
// (ellipse, rectangle, cup with handle, bottle) on a background (solid, gradient,
// noise, stripes, wood grain) with left-to-right shading, an optional specular
// highlight, sensor noise and a slight blur; deterministic per seed. Header-only.
#ifndef TTR_TESTS_CAPTIONING_RENDER_H_
#define TTR_TESTS_CAPTIONING_RENDER_H_

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "opencv2/core.hpp"
#include "opencv2/imgproc.hpp"

namespace captioning_test {

struct RenderSpec {
  cv::Vec3b object_rgb{200, 30, 30};
  std::string shape = "ellipse";      // ellipse | rect | cup | bottle
  std::string background = "solid";   // solid | gradient | noise | stripes | wood
  cv::Vec3b background_rgb{240, 240, 240};
  cv::Vec3b background_rgb2{200, 200, 200};
  double shading = 0.3;  // brightness range across the object
  double noise = 6;      // Gaussian sigma, 8-bit levels
  bool highlight = false;
  cv::Rect object_area{40, 40, 80, 80};  // where the shape is drawn
  cv::Size size{160, 160};
  unsigned seed = 1;
};

inline cv::Scalar Bgr(const cv::Vec3b& rgb) { return cv::Scalar(rgb[2], rgb[1], rgb[0]); }

// Returns the BGR image; `*object_box` gets the drawn shape's bounding box.
inline cv::Mat RenderObject(const RenderSpec& s, cv::Rect* object_box) {
  std::mt19937 rng(s.seed);
  cv::Mat image(s.size, CV_8UC3, Bgr(s.background_rgb));
  if (s.background == "gradient") {
    for (int y = 0; y < image.rows; ++y) {
      const double t = static_cast<double>(y) / std::max(1, image.rows - 1);
      cv::Scalar c = Bgr(s.background_rgb) * (1 - t) + Bgr(s.background_rgb2) * t;
      image.row(y).setTo(c);
    }
  } else if (s.background == "stripes") {
    for (int x = 0; x < image.cols; x += 20) {
      cv::rectangle(image, cv::Rect(x, 0, 10, image.rows), Bgr(s.background_rgb2), cv::FILLED);
    }
  } else if (s.background == "wood") {
    for (int y = 0; y < image.rows; ++y) {
      const double f = 0.85 + 0.15 * std::sin(y * 0.35 + 2 * std::sin(y * 0.05));
      image.row(y).setTo(Bgr(s.background_rgb) * f);
    }
  }
  cv::Mat bg_noise(image.size(), CV_16SC3);
  cv::randn(bg_noise, 0, s.background == "noise" ? 25 : 0);
  cv::Mat tmp;
  image.convertTo(tmp, CV_16SC3);
  tmp += bg_noise;
  tmp.convertTo(image, CV_8UC3);

  cv::Mat mask(s.size, CV_8UC1, cv::Scalar(0));
  const cv::Rect& a = s.object_area;
  const cv::Point c(a.x + a.width / 2, a.y + a.height / 2);
  if (s.shape == "ellipse") {
    cv::ellipse(mask, c, cv::Size(a.width / 2, a.height / 2), 0, 0, 360, 255, cv::FILLED);
  } else if (s.shape == "rect") {
    cv::rectangle(mask, a, 255, cv::FILLED);
  } else if (s.shape == "cup") {
    cv::Rect body(a.x, a.y + a.height / 6, a.width * 3 / 4, a.height * 5 / 6);
    cv::rectangle(mask, body, 255, cv::FILLED);
    cv::ellipse(mask, cv::Point(body.x + body.width, body.y + body.height / 2),
                cv::Size(a.width / 4, a.height / 5), 0, -90, 90, 255, a.width / 12 + 1);
  } else {  // bottle
    cv::Rect body(a.x + a.width / 4, a.y + a.height / 3, a.width / 2, a.height * 2 / 3);
    cv::Rect neck(a.x + a.width * 2 / 5, a.y, a.width / 5, a.height / 3);
    cv::rectangle(mask, body, 255, cv::FILLED);
    cv::rectangle(mask, neck, 255, cv::FILLED);
  }
  *object_box = cv::boundingRect(mask);
  std::normal_distribution<double> normal(0.0, s.noise);
  const cv::Scalar base = Bgr(s.object_rgb);
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      if (!mask.at<unsigned char>(y, x)) continue;
      const double t = (x - object_box->x) / std::max(1.0, double(object_box->width));
      const double light = 1.0 + s.shading * (0.5 - t);
      cv::Vec3b& px = image.at<cv::Vec3b>(y, x);
      for (int k = 0; k < 3; ++k) {
        px[k] = cv::saturate_cast<unsigned char>(base[k] * light + normal(rng));
      }
    }
  }
  if (s.highlight) {
    cv::Mat hl(s.size, CV_8UC1, cv::Scalar(0));
    cv::ellipse(hl, cv::Point(object_box->x + object_box->width / 4, c.y),
                cv::Size(std::max(1, object_box->width / 14), std::max(1, object_box->height / 4)),
                0, 0, 360, 255, cv::FILLED);
    hl &= mask;
    image.setTo(cv::Scalar(250, 250, 250), hl);
  }
  cv::GaussianBlur(image, image, cv::Size(3, 3), 0.8);
  return image;
}

}  // namespace captioning_test

#endif  // TTR_TESTS_CAPTIONING_RENDER_H_
