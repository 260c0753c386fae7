// Where the captioning tests find build artefacts: TTR_BUILD_DIR (set by CTest) or
// "build". Models come from scripts/models/20-detector.sh. Header-only; thread-safe.
#ifndef TTR_TESTS_CAPTIONING_TEST_PATHS_H_
#define TTR_TESTS_CAPTIONING_TEST_PATHS_H_

#include <cstdlib>
#include <string>

namespace captioning_test {

inline std::string BuildDir() {
  const char* dir = std::getenv("TTR_BUILD_DIR");
  return dir != nullptr && *dir != '\0' ? dir : "build";
}
inline std::string ModelPath() { return BuildDir() + "/models/nanodet.onnx"; }
inline std::string TfjsModelJson() { return BuildDir() + "/models/nanodet-tfjs/nanodet.json"; }
inline std::string PhotoPath(const std::string& name) {
  return BuildDir() + "/testdata/darknet/" + name;
}
// A photo under <build>/testdata by its relative path, e.g. "opencv/apple.jpg".
inline std::string TestdataPath(const std::string& relative) {
  return BuildDir() + "/testdata/" + relative;
}
inline const char* kSetupHint = "run TTR_BUILD_DIR=<build> scripts/models/20-detector.sh";

}  // namespace captioning_test

#endif  // TTR_TESTS_CAPTIONING_TEST_PATHS_H_
