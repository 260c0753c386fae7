// ttr-eval over files with good and bad lines: every bad line is reported as
// "<file>:<line>: <field>: <why>", the counts are printed, the good items are
// evaluated and the exit code is 0. Runs build/bin/ttr-eval with the build's models.
#include <cstdlib>
#include <fstream>
#include <string>

#include "absl/time/time.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/common/subprocess.h"

namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::string ModelsDir() {
  const char* build = std::getenv("TTR_BUILD_DIR");
  return std::string(build == nullptr ? "build" : build) + "/models";
}

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// Runs ttr-eval with `args`; returns its output (stdout and stderr) and sets `code`.
std::string RunEval(const std::vector<std::string>& args, int* code) {
  std::vector<std::string> argv = {testing_util::BinaryPath("ttr-eval")};
  argv.insert(argv.end(), args.begin(), args.end());
  auto child = testing_util::Subprocess::Spawn(argv);
  if (!child.ok()) {
    ADD_FAILURE() << child.status();
    return "";
  }
  absl::StatusOr<int> exit = (*child)->WaitForExit(absl::Seconds(120));
  *code = exit.ok() ? *exit : -1;
  return (*child)->Output();
}

constexpr char kCandidates[] =
    R"("candidates": [{"caption": "a red cup", "box": [80, 220, 50, 60]},
                      {"caption": "a white cup", "box": [300, 215, 50, 62]}])";

std::string AnswerLine(const std::string& fields) {
  std::string line = R"({"state": "AA", "argument": "the cup", )" + std::string(kCandidates) +
                     ", " + fields + "}";
  for (char& c : line) {
    if (c == '\n') c = ' ';
  }
  return line + "\n";
}

TEST(EvalAnswersTest, ReportsEachBadLineAndEvaluatesTheGoodOnes) {
  const std::string path = WriteFile(
      "answers_mixed.jsonl",
      AnswerLine(R"("id": "ok-1", "answer": "the white one", "act": "select", "choice": 1)") +
          "{\"state\": \"AA\", \"answer\": \n" +                              // 2: malformed
          AnswerLine(R"("id": 17, "answer": "yes", "act": "affirm")") +        // 3
          AnswerLine(R"("id": "c", "answer": "the red one", "act": "select", "choice": "0")") +
          R"({"state": "AA", "answer": "x", "act": "select", "candidates": [{"caption": "a cup", "box": ["80", 1, 2, 3]}]})"
          "\n" +                                                              // 5
          R"({"state": "AA", "answer": "x", "act": "select", "candidates": [{"caption": "a cup", "box": [1, 1, 0, 3]}]})"
          "\n" +                                                              // 6
          AnswerLine(R"("id": "d", "answer": "yes", "act": "agree")") +       // 7
          AnswerLine(R"("id": "ok-2", "answer": "the red one", "act": "select", "choice": 0)"));
  int code = -1;
  const std::string out = RunEval({"answers", "--data", path, "--split", "all", "--json",
                                   "--models", ModelsDir()},
                                  &code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_THAT(out, HasSubstr(path + ":2: json: malformed ("));
  EXPECT_THAT(out, HasSubstr(path + ":3: id: not a string\n"));
  EXPECT_THAT(out, HasSubstr(path + ":4: choice: not an integer\n"));
  EXPECT_THAT(out, HasSubstr(path + ":5: candidates[0].box[0]: not a number\n"));
  EXPECT_THAT(out, HasSubstr(path + ":6: candidates[0].box: w must be > 0 (got 0)\n"));
  EXPECT_THAT(out, HasSubstr(path + ":7: act: unknown \"agree\"\n"));
  EXPECT_THAT(out, HasSubstr(path + ": 2 of 8 lines read, 6 skipped\n"));
  EXPECT_THAT(out, HasSubstr("\"items\": 2,"));
  EXPECT_THAT(out, HasSubstr("\"skipped_lines\": 6"));
  EXPECT_THAT(out, HasSubstr("\"name\": \"ttr\""));
  EXPECT_THAT(out, HasSubstr("\"name\": \"ttr-raw\""));
  EXPECT_THAT(out, HasSubstr("\"choice_accuracy\": 1.0,"));  // Both good items read right.
  EXPECT_THAT(out, Not(HasSubstr("\"choice_accuracy\": 0.")));
}

TEST(EvalAmbiguityTest, ReportsAWronglyTypedRegionInsteadOfThrowing) {
  const std::string good =
      R"({"id": "k1", "instruction": "bring me the red cup", "task": "bringing", "argument": "the red cup", "state": "NQ", "regions": [{"box": [12, 40, 120, 88], "caption": "a red cup", "score": 0.9}]})";
  const std::string path = WriteFile(
      "ambiguity_mixed.jsonl",
      good + "\n" +
          R"({"id": "k2", "instruction": "bring me the red cup", "state": "NQ", "regions": [{"box": [12, 40, "wide", 88], "caption": "a red cup"}]})"
          "\n" +
          R"({"id": "k3", "instruction": "bring me the red cup", "state": "NQ", "regions": [{"box": [12, 40, 10, 88], "caption": ["a red cup"]}]})"
          "\n" +
          R"({"id": "k4", "instruction": "bring me the red cup", "state": "MAYBE", "regions": []})"
          "\n" + good + "\n");
  int code = -1;
  const std::string out =
      RunEval({"ambiguity", "--data", path, "--models", ModelsDir(), "--eval_grounding_params",
               "data/params/grounding.json"},
              &code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_THAT(out, HasSubstr(path + ":2: regions[0].box[2]: not a number\n"));
  EXPECT_THAT(out, HasSubstr(path + ":3: regions[0].caption: not a string\n"));
  EXPECT_THAT(out, HasSubstr(path + ":4: state: 'MAYBE' is not a state\n"));
  EXPECT_THAT(out, HasSubstr(path + ": 2 of 5 lines read, 3 skipped\n"));
  EXPECT_THAT(out, HasSubstr("items: 2"));
  EXPECT_THAT(out, HasSubstr("lines skipped (reported on stderr): 3"));
}

// The hand-labelled photos with NanoDet: reproducible figures, bad lines skipped.
TEST(EvalDetectionTest, MeasuresTheLabelledPhotosAndSkipsBadLines) {
  const char* build = std::getenv("TTR_BUILD_DIR");
  const std::string dir = build == nullptr ? "build" : build;
  std::ifstream labelled("data/captioning/photo_objects.jsonl");
  std::string first;
  std::getline(labelled, first);  // dog.jpg: dog, bicycle, truck
  const std::string path = WriteFile(
      "detection_mixed.jsonl",
      first + "\n" + R"({"image": "darknet/dog.jpg", "objects": [{"class": "unicorn", "box": [1, 2, 3, 4]}]})" +
          "\n" + R"({"image": "darknet/dog.jpg", "objects": [{"class": "dog", "box": [1, 2]}]})" + "\n");
  int code = -1;
  const std::string out =
      RunEval({"detection", "--data", path, "--models", ModelsDir(), "--detection_photos",
               dir + "/testdata", "--detection_colour_data", ""},
              &code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_THAT(out, HasSubstr(path + ":2: objects[0].class: not a COCO class name\n"));
  EXPECT_THAT(out, HasSubstr(path + ":3: objects[0].box: not four numbers\n"));
  // dog and bicycle found with their class; the truck is called a car.
  EXPECT_THAT(out, HasSubstr("main objects: 3, recall 1.000, label precision 0.667"));
  EXPECT_THAT(out, HasSubstr("lines skipped (reported on stderr): 2"));
}

}  // namespace
