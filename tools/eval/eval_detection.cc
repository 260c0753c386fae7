// ttr-eval detection --data F [--split S] [--detection_detector nanodet|centernet]
//   [--detection_photos D] [--detection_colour_data C] [--detection_min_score X]
//   [--detection_letterbox auto|true|false] [--json]:
// the captioner's detector on hand-labelled photos (data/captioning/photo_objects.jsonl:
// {"image": "opencv/apple.jpg", "split", "objects": [{"class", "box": [x, y, w, h]}]},
// images under --detection_photos, default build/testdata, put there by
// scripts/models/20-detector.sh). Detections scoring below the captioner's
// min_caption_score (or --detection_min_score) are dropped, as the captioner drops
// them. Reports, at IoU >= 0.5 (greedy one-to-one matching, best score first):
//  - per class: precision (detections of the class that match an object of the class;
//    unlabelled background objects count against it) and recall;
//  - main objects: recall (an object found by a box of any class), label precision
//    (of the detections on a labelled object, the share whose top class is right) and
//    how often the right class is among the captioner's likely names (uncertain labels);
//  - a score calibration table: label precision of the matched detections by score;
//  - colour accuracy on the labelled photo crops (--detection_colour_data, default
//    data/captioning/photo_colour_crops.jsonl, same --split) and how often no colour was
//    claimed;
//  - median detector time on the photos resized to 640x480.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "nlohmann/json.hpp"
#include "opencv2/imgcodecs.hpp"
#include "opencv2/imgproc.hpp"
#include "services/captioning/captioner.h"
#include "services/captioning/coco_classes.h"
#include "services/captioning/colour.h"
#include "services/captioning/detector.h"
#include "tools/eval/eval_flags.h"
#include "tools/eval/eval_tasks.h"

ABSL_FLAG(std::string, detection_detector, "nanodet", "detection: backend (nanodet, centernet)");
ABSL_FLAG(std::string, detection_photos, "build/testdata", "detection: folder the images are in");
ABSL_FLAG(std::string, detection_colour_data, "data/captioning/photo_colour_crops.jsonl",
          "detection: labelled photo colour crops (\"\" = skip colour)");
ABSL_FLAG(std::string, detection_letterbox, "auto",
          "detection: true = letterbox, false = stretch, auto = the backend's own");
ABSL_FLAG(double, detection_min_score, -1,
          "detection: drop detections below this score (< 0: the captioner's min_caption_score)");

namespace eval {
namespace {

struct Truth {
  int class_id;
  cv::Rect2f box;
};

struct Counts {
  int tp = 0, detections = 0, objects = 0;
};

struct Totals {
  std::map<int, Counts> per_class;
  int objects = 0, found = 0, label_right = 0, likely_right = 0;
  std::vector<std::pair<float, bool>> scored;  // (score, top class right) of matched detections
  std::vector<float> unmatched;                // Scores of detections on no labelled object.
  std::vector<double> ms;
};

cv::Rect2f BoxOf(const nlohmann::json& b) {
  return cv::Rect2f(b[0].get<float>(), b[1].get<float>(), b[2].get<float>(), b[3].get<float>());
}

// Greedy one-to-one matching at IoU >= 0.5, detections best first; `same_class`
// requires the detection's top class to be the object's. Returns object -> detection.
std::vector<int> Match(const std::vector<captioning::Detection>& d, const std::vector<Truth>& t,
                       bool same_class) {
  std::vector<int> of_object(t.size(), -1);
  std::vector<bool> used(d.size(), false);
  for (size_t i = 0; i < d.size(); ++i) {
    int best = -1;
    float best_iou = 0.5f;
    for (size_t k = 0; k < t.size(); ++k) {
      if (of_object[k] >= 0 || (same_class && t[k].class_id != d[i].class_id)) continue;
      const float iou = captioning::BoxIou(d[i].box, t[k].box);
      if (iou >= best_iou) {
        best_iou = iou;
        best = static_cast<int>(k);
      }
    }
    if (best >= 0 && !used[i]) {
      of_object[best] = static_cast<int>(i);
      used[i] = true;
    }
  }
  return of_object;
}

void CountPhoto(const std::vector<captioning::Detection>& d, const std::vector<Truth>& t,
                const captioning::CaptionerOptions& options, Totals* totals) {
  for (const captioning::Detection& x : d) ++totals->per_class[x.class_id].detections;
  for (const Truth& x : t) ++totals->per_class[x.class_id].objects;
  for (int det : Match(d, t, true)) {
    if (det >= 0) ++totals->per_class[d[det].class_id].tp;
  }
  const std::vector<int> any = Match(d, t, false);
  totals->objects += static_cast<int>(t.size());
  for (size_t k = 0; k < t.size(); ++k) {
    if (any[k] < 0) continue;
    const captioning::Detection& x = d[any[k]];
    ++totals->found;
    const bool right = x.class_id == t[k].class_id;
    totals->label_right += right;
    bool likely = right;
    for (const captioning::LikelyName& n : captioning::LikelyOtherNames(x, options)) {
      likely = likely || n.name == captioning::CocoClassAt(t[k].class_id).name;
    }
    totals->likely_right += likely;
  }
}

// The calibration counts, on every detection the detector returned (no min score).
void CountCalibration(const std::vector<captioning::Detection>& d, const std::vector<Truth>& t,
                      Totals* totals) {
  const std::vector<int> any = Match(d, t, false);
  std::vector<bool> on_object(d.size(), false);
  for (size_t k = 0; k < t.size(); ++k) {
    if (any[k] < 0) continue;
    on_object[any[k]] = true;
    totals->scored.push_back({d[any[k]].score, d[any[k]].class_id == t[k].class_id});
  }
  for (size_t i = 0; i < d.size(); ++i) {
    if (!on_object[i]) totals->unmatched.push_back(d[i].score);
  }
}

// Median detector time in ms on `bgr` resized to 640x480 (first call excluded).
double TimeAt640(const captioning::Detector& detector, const cv::Mat& bgr) {
  cv::Mat vga;
  cv::resize(bgr, vga, cv::Size(640, 480));
  std::vector<double> ms;
  for (int i = 0; i < 4; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    (void)detector.Detect(vga);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                     .count());
  }
  std::sort(ms.begin() + 1, ms.end());
  return ms[2];
}

struct ColourTotals {
  int items = 0, right = 0, unnamed = 0;
};

ColourTotals ColourAccuracy(const std::string& path, const std::string& photos,
                            const std::string& split, const captioning::ColourOptions& options) {
  ColourTotals c;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const nlohmann::json item = nlohmann::json::parse(line);
    if (!split.empty() && item.value("split", "") != split) continue;
    const cv::Mat image = cv::imread(photos + "/" + item["image"].get<std::string>());
    if (image.empty()) continue;
    const captioning::ColourDescription d = captioning::DescribeColour(
        image, BoxOf(item["box"]), options, captioning::ImageGain(image, options));
    ++c.items;
    if (d.text.empty()) ++c.unnamed;
    if (!d.shares.empty() && !d.text.empty() &&
        captioning::ColourTermName(d.shares[0].term) == item["label"].get<std::string>()) {
      ++c.right;
    }
  }
  return c;
}

double Ratio(int a, int b) { return b > 0 ? static_cast<double>(a) / b : 0.0; }

// For each score threshold: the matched detections at or above it (and the share
// with the right top class) and the detections on no labelled object.
nlohmann::json Calibration(const Totals& totals) {
  nlohmann::json rows = nlohmann::json::array();
  for (float th : {0.25f, 0.3f, 0.35f, 0.4f, 0.45f, 0.5f, 0.55f, 0.6f}) {
    int n = 0, right = 0, off = 0;
    for (const auto& [s, r] : totals.scored) {
      if (s < th) continue;
      ++n;
      right += r;
    }
    for (float s : totals.unmatched) off += s >= th;
    rows.push_back({{"min_score", th}, {"matched", n}, {"label_precision", Ratio(right, n)},
                    {"unmatched", off}});
  }
  return rows;
}

void Print(const nlohmann::json& j) {
  std::printf("task: detection   detector: %s   data: %s   split: %s   photos: %d\n\n",
              j["detector"].get<std::string>().c_str(), j["data"].get<std::string>().c_str(),
              j["split"].get<std::string>().c_str(), j["photos"].get<int>());
  std::printf("%-14s | %-9s | %-6s | %-10s | %s\n", "class", "precision", "recall", "detections",
              "objects");
  for (const auto& c : j["per_class"]) {
    std::printf("%-14s | %-9.3f | %-6.3f | %-10d | %d\n", c["class"].get<std::string>().c_str(),
                c["precision"].get<double>(), c["recall"].get<double>(),
                c["detections"].get<int>(), c["objects"].get<int>());
  }
  const auto& m = j["main_objects"];
  std::printf("\nmain objects: %d, recall %.3f, label precision %.3f, right class among likely "
              "names %.3f\n", m["objects"].get<int>(), m["recall"].get<double>(),
              m["label_precision"].get<double>(), m["likely_name_recall"].get<double>());
  std::printf("min score %.2f; calibration, detections >= score:\n", j["min_score"].get<double>());
  std::printf("  %-9s | %-22s | %-15s | %s\n", "min score", "on a labelled object",
              "label precision", "on no labelled object");
  for (const auto& r : j["calibration"]) {
    std::printf("  %-9.2f | %-22d | %-15.3f | %d\n", r["min_score"].get<double>(),
                r["matched"].get<int>(), r["label_precision"].get<double>(),
                r["unmatched"].get<int>());
  }
  std::printf("\ncolour (photo crops, the claimed colour's first term): %d items, accuracy %.3f, "
              "no colour claimed %d\n",
              j["colour"]["items"].get<int>(), j["colour"]["accuracy"].get<double>(),
              j["colour"]["unnamed"].get<int>());
  std::printf("detector time per 640x480: median %.1f ms\n", j["ms_per_640x480"].get<double>());
  std::printf("lines skipped (reported on stderr): %d\n", j["lines_skipped"].get<int>());
}

captioning::DetectorOptions OptionsFor(const std::string& kind) {
  captioning::DetectorOptions o;
  o.kind = kind;
  o.model_path = absl::GetFlag(FLAGS_models) + "/" + kind + ".onnx";
  o.score_threshold = 0.25f;  // The calibration table starts there; --detection_min_score cuts.
  const std::string fit = absl::GetFlag(FLAGS_detection_letterbox);
  if (fit == "true" || fit == "false") o.letterbox = fit == "true";
  return o;
}

nlohmann::json Summary(const Totals& totals, const std::string& kind, const std::string& data,
                       const std::string& split, int photo_count, float min_score) {
  nlohmann::json j = {{"task", "detection"}, {"detector", kind}, {"data", data},
                      {"split", split.empty() ? "all" : split}, {"photos", photo_count},
                      {"min_score", min_score}};
  j["per_class"] = nlohmann::json::array();
  for (const auto& [id, c] : totals.per_class) {
    if (c.objects == 0 && c.detections == 0) continue;
    j["per_class"].push_back({{"class", captioning::CocoClassAt(id).name},
                              {"precision", Ratio(c.tp, c.detections)},
                              {"recall", Ratio(c.tp, c.objects)},
                              {"detections", c.detections}, {"objects", c.objects}});
  }
  j["main_objects"] = {{"objects", totals.objects},
                       {"recall", Ratio(totals.found, totals.objects)},
                       {"label_precision", Ratio(totals.label_right, totals.found)},
                       {"likely_name_recall", Ratio(totals.likely_right, totals.found)}};
  j["calibration"] = Calibration(totals);
  std::vector<double> ms = totals.ms;
  std::sort(ms.begin(), ms.end());
  j["ms_per_640x480"] = ms.empty() ? 0.0 : ms[ms.size() / 2];
  return j;
}

// Reads one line of --data: the photo (under `photos`) and its labelled objects.
// Returns "" or why the line is bad; `in_split` false when the line is another split's.
std::string ReadPhoto(const std::string& line, const std::string& photos, const std::string& split,
                      cv::Mat* image, std::vector<Truth>* truth, bool* in_split) {
  try {
    const nlohmann::json item = nlohmann::json::parse(line);
    if (!item.is_object() || !item.contains("image") || !item["image"].is_string()) {
      return "image: missing or not a string";
    }
    *in_split = split.empty() || item.value("split", "") == split;
    if (!*in_split) return "";
    if (!item.contains("objects") || !item["objects"].is_array()) {
      return "objects: missing or not an array";
    }
    for (size_t k = 0; k < item["objects"].size(); ++k) {
      const nlohmann::json& o = item["objects"][k];
      const std::string where = "objects[" + std::to_string(k) + "]";
      if (!o.contains("class") || !o["class"].is_string() ||
          captioning::CocoClassId(o["class"].get<std::string>()) < 0) {
        return where + ".class: not a COCO class name";
      }
      const nlohmann::json& b = o.value("box", nlohmann::json());
      if (!b.is_array() || b.size() != 4 || !b[0].is_number() || !b[1].is_number() ||
          !b[2].is_number() || !b[3].is_number()) {
        return where + ".box: not four numbers";
      }
      truth->push_back({captioning::CocoClassId(o["class"].get<std::string>()), BoxOf(b)});
    }
    const std::string path = photos + "/" + item["image"].get<std::string>();
    *image = cv::imread(path);
    if (image->empty()) return "cannot read " + path + " (run scripts/models/20-detector.sh)";
  } catch (const nlohmann::json::exception& e) {
    return std::string("not JSON: ") + e.what();
  }
  return "";
}

int RunDetection() {
  const std::string data = absl::GetFlag(FLAGS_data), split = absl::GetFlag(FLAGS_split);
  const std::string photos = absl::GetFlag(FLAGS_detection_photos);
  const std::string kind = absl::GetFlag(FLAGS_detection_detector);
  std::ifstream in(data);
  if (data.empty() || !in.good()) {
    std::fprintf(stderr, "detection: --data %s is not readable\n", data.c_str());
    return 2;
  }
  auto detector = captioning::NewDetector(OptionsFor(kind));
  if (!detector.ok()) {
    std::fprintf(stderr, "detection: %s\n", std::string(detector.status().message()).c_str());
    return 1;
  }
  captioning::CaptionerOptions options;
  const double flag_min = absl::GetFlag(FLAGS_detection_min_score);
  const float min_score = flag_min >= 0 ? static_cast<float>(flag_min) : options.min_caption_score;
  Totals totals;
  int photo_count = 0;
  std::string line;
  int line_number = 0, skipped = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    cv::Mat image;
    std::vector<Truth> truth;
    bool in_split = true;
    const std::string error = ReadPhoto(line, photos, split, &image, &truth, &in_split);
    if (!error.empty()) {
      std::fprintf(stderr, "%s:%d: %s\n", data.c_str(), line_number, error.c_str());
      ++skipped;
      continue;
    }
    if (!in_split) continue;
    auto found = (*detector)->Detect(image);
    if (!found.ok()) {
      std::fprintf(stderr, "detection: %s\n", std::string(found.status().message()).c_str());
      return 1;
    }
    std::vector<captioning::Detection> kept;
    for (const captioning::Detection& d : *found) {
      if (d.score >= min_score) kept.push_back(d);
    }
    CountPhoto(kept, truth, options, &totals);
    CountCalibration(*found, truth, &totals);
    totals.ms.push_back(TimeAt640(**detector, image));
    ++photo_count;
  }
  nlohmann::json j = Summary(totals, kind, data, split, photo_count, min_score);
  j["lines_skipped"] = skipped;
  const std::string colour_data = absl::GetFlag(FLAGS_detection_colour_data);
  const ColourTotals colour = colour_data.empty()
                                  ? ColourTotals()
                                  : ColourAccuracy(colour_data, photos, split == "dev" ? "val" : split,
                                                   options.colour);
  j["colour"] = {{"items", colour.items}, {"accuracy", Ratio(colour.right, colour.items)},
                 {"unnamed", colour.unnamed}};
  if (absl::GetFlag(FLAGS_json)) {
    std::cout << j.dump() << "\n";
  } else {
    Print(j);
  }
  return 0;
}

const bool kRegistered = RegisterTask("detection", &RunDetection);

}  // namespace
}  // namespace eval
