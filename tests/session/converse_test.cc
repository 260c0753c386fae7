// `ttr-client converse` (a real child process) plays a script against a session
// service with scripted fake backends: the chat output, --json output, scene
// files relative to the script, and a malformed script.
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/common/subprocess.h"
#include "tests/session/fake_backends.h"

namespace {

using ::testing::HasSubstr;
using testing_util::MakeCandidate;
using testing_util::Meaning;
using namespace ttr::v1;  // NOLINT

class ConverseTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(h_.start_status.ok());
    Task task;
    task.set_type(TASK_TYPE_BRINGING);
    task.add_arguments()->set_role(ROLE_OBJECT);
    task.mutable_arguments(0)->set_text("the cup");
    h_.language.tasks["bring me the cup"] = task;
    GroundResponse g;
    g.set_state(AMBIGUITY_STATE_AA);
    *g.add_candidates() = MakeCandidate("red cup", 10);
    *g.add_candidates() = MakeCandidate("white cup", 300);
    g.set_grounded_index(-1);
    h_.grounding.scripts["the cup"] = g;
    h_.dialogue.meanings["the white one"] = Meaning(ANSWER_ACT_SELECT, 1);
    // A directory of this process's own: other test runs on the machine write
    // their scripts too.
    dir_ = ::testing::TempDir() + "converse-" + std::to_string(::getpid());
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ + "/scene.json")
        << R"({"image": {"width": 640, "height": 480}, "regions": [
              {"box": [10, 10, 40, 50], "caption": "a red cup", "score": 0.9},
              {"box": [300, 10, 40, 50], "caption": "a white cup", "score": 0.8}]})";
  }
  // Runs ttr-client converse on `script` (written to a file) and returns its output.
  std::string Converse(const std::string& script, const std::vector<std::string>& extra, int* code) {
    const std::string path = dir_ + "/script.json";
    std::ofstream(path) << script;
    std::vector<std::string> argv = {testing_util::BinaryPath("ttr-client"), "converse",
                                     "--address=" + h_.server->bound_address(), "--script=" + path};
    argv.insert(argv.end(), extra.begin(), extra.end());
    auto p = testing_util::Subprocess::Spawn(argv);
    EXPECT_TRUE(p.ok()) << p.status();
    auto exit = (*p)->WaitForExit(absl::Seconds(30));
    EXPECT_TRUE(exit.ok()) << exit.status();
    *code = exit.ok() ? *exit : -1;
    return (*p)->Output();
  }
  testing_util::SessionHarness h_;
  std::string dir_;
};

constexpr char kScript[] = R"({"robot_id": "c1", "turns": [
    {"instruct": "bring me the cup"},
    {"observe": {"regions_file": "scene.json"}},
    {"answer": "the white one"}]})";

TEST_F(ConverseTest, PrintsTheConversationAsAChat) {
  int code = 0;
  std::string out = Converse(kScript, {}, &code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_THAT(out, HasSubstr("person: bring me the cup\n"));
  EXPECT_THAT(out, HasSubstr("robot:  OK, I'll look for the cup."));
  EXPECT_THAT(out, HasSubstr("robot looks around (shows 2 regions)"));
  EXPECT_THAT(out, HasSubstr("robot:  AA question, attempt 0"));
  EXPECT_THAT(out, HasSubstr("options: red cup | white cup"));
  EXPECT_THAT(out, HasSubstr("person: the white one\n"));
  EXPECT_THAT(out, HasSubstr("robot:  OK, I'll take the white cup."));
  EXPECT_THAT(out, HasSubstr("GROUNDED"));
}

TEST_F(ConverseTest, JsonPrintsOneResolveResponsePerLine) {
  int code = 0;
  std::string out = Converse(kScript, {"--json"}, &code);
  EXPECT_EQ(code, 0) << out;
  std::vector<std::string> lines = absl::StrSplit(out, '\n', absl::SkipEmpty());
  ASSERT_EQ(lines.size(), 3u) << out;
  EXPECT_THAT(lines[0], HasSubstr("\"sessionState\":\"SESSION_STATE_AWAITING_SCENE\""));
  EXPECT_THAT(lines[1], HasSubstr("\"question\""));
  EXPECT_THAT(lines[2], HasSubstr("\"turn\":\"3\""));
}

TEST_F(ConverseTest, AMalformedTurnIsReportedWithItsIndex) {
  int code = 0;
  std::string out = Converse(R"({"robot_id": "c2", "turns": [{"instruct": "bring me the cup"}, {"shout": 1}]})",
                             {}, &code);
  EXPECT_EQ(code, 1);
  EXPECT_THAT(out, HasSubstr("turns[1]"));
}

}  // namespace
