// Speed of the captioning path on 2 cores: Caption of a 640x480 JPEG (decode,
// detector, attributes, captions) per call with each detector backend, model load, and
// colour measurement alone.
// Needs the converted model and darknet photos (scripts/models/20-detector.sh).
//   build/bench/captioning_benchmark   (run from the repository root)
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "benchmark/benchmark.h"
#include "opencv2/imgcodecs.hpp"
#include "opencv2/imgproc.hpp"
#include "services/captioning/captioner.h"
#include "services/captioning/detector.h"
#include "tests/captioning/test_paths.h"

namespace {

std::string Jpeg640x480() {
  cv::Mat photo = cv::imread(captioning_test::PhotoPath("dog.jpg"));
  if (photo.empty()) return "";
  cv::Mat resized;
  cv::resize(photo, resized, cv::Size(640, 480), 0, 0, cv::INTER_AREA);
  std::vector<unsigned char> jpeg;
  cv::imencode(".jpg", resized, jpeg, {cv::IMWRITE_JPEG_QUALITY, 90});
  return std::string(jpeg.begin(), jpeg.end());
}

void BM_CaptionJpeg640x480(benchmark::State& state, const std::string& kind) {
  captioning::DetectorOptions options;
  options.kind = kind;
  options.model_path = captioning_test::BuildDir() + "/models/" + kind + ".onnx";
  auto detector = captioning::NewDetector(options);
  const std::string jpeg = Jpeg640x480();
  if (!detector.ok() || jpeg.empty()) {
    state.SkipWithError("model or photo missing; run scripts/models/20-detector.sh");
    return;
  }
  captioning::Captioner captioner(detector->get(), captioning::CaptionerOptions());
  (void)captioner.CaptionImage("scene.image", jpeg, 0);  // first call allocates
  size_t regions = 0;
  for (auto _ : state) {
    auto result = captioner.CaptionImage("scene.image", jpeg, 0);
    if (!result.ok()) {
      state.SkipWithError(std::string(result.status().message()).c_str());
      return;
    }
    regions = result->regions.size();
    benchmark::DoNotOptimize(result);
  }
  state.counters["regions"] = static_cast<double>(regions);
}
// Wall-clock per call (the target: the default nanodet), with CPU time summed over all
// threads of the process (OpenCV DNN runs on its own pool) alongside; centernet (the
// second backend) for comparison.
const int kCaptionBenchmarks = [] {
  for (const auto& [kind, repetitions] : {std::pair<const char*, int>{"nanodet", 30},
                                          std::pair<const char*, int>{"centernet", 15}}) {
    benchmark::RegisterBenchmark((std::string("BM_CaptionJpeg640x480/") + kind).c_str(),
                                 BM_CaptionJpeg640x480, std::string(kind))
        ->Unit(benchmark::kMillisecond)
        ->MeasureProcessCPUTime()
        ->UseRealTime()
        ->Iterations(1)
        ->Repetitions(repetitions)
        ->ReportAggregatesOnly(true);
  }
  return 0;
}();

void BM_ModelLoad(benchmark::State& state) {
  captioning::DetectorOptions options;
  options.model_path = captioning_test::ModelPath();
  for (auto _ : state) {
    auto detector = captioning::NewDetector(options);
    if (!detector.ok()) {
      state.SkipWithError("model missing; run scripts/models/20-detector.sh");
      return;
    }
    benchmark::DoNotOptimize(detector);
  }
}
BENCHMARK(BM_ModelLoad)
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1)->Repetitions(5)
    ->ReportAggregatesOnly(true);

void BM_DescribeColour(benchmark::State& state) {
  cv::Mat photo = cv::imread(captioning_test::PhotoPath("dog.jpg"));
  if (photo.empty()) {
    state.SkipWithError("photo missing");
    return;
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(captioning::DescribeColour(photo, cv::Rect2f(131, 208, 204, 335)));
  }
}
BENCHMARK(BM_DescribeColour)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
