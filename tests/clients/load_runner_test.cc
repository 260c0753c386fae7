// ttr-load's engine: percentiles, scenario files, cold-start perturbation, and
// short bounded runs against a scripted in-process session service.
#include "clients/load/load_runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/clients/fake_session.h"

namespace {

using ::testing::HasSubstr;

TEST(SummarizeTest, UsesNearestRankPercentiles) {
  std::vector<double> samples;
  for (int i = 1000; i >= 1; --i) samples.push_back(i);
  const load::LatencySummary s = load::Summarize(samples);
  EXPECT_EQ(s.count, 1000);
  EXPECT_DOUBLE_EQ(s.p50_ms, 500);
  EXPECT_DOUBLE_EQ(s.p90_ms, 900);
  EXPECT_DOUBLE_EQ(s.p99_ms, 990);
  EXPECT_DOUBLE_EQ(s.p999_ms, 999);
  EXPECT_DOUBLE_EQ(s.max_ms, 1000);
  EXPECT_DOUBLE_EQ(s.mean_ms, 500.5);
  std::vector<double> one = {7};
  EXPECT_DOUBLE_EQ(load::Summarize(one).p999_ms, 7);
  std::vector<double> none;
  EXPECT_EQ(load::Summarize(none).count, 0);
}

TEST(ScenarioTest, TheShippedFileParsesAndHasSixtyRegionScenes) {
  auto scenarios = load::LoadScenarioFile("data/load/scenarios.json");
  ASSERT_TRUE(scenarios.ok()) << scenarios.status();
  int big = 0;
  for (const load::Scenario& s : *scenarios) {
    EXPECT_FALSE(s.instruction.empty()) << s.name;
    if (s.scene.regions().regions_size() == 60) ++big;
  }
  EXPECT_GE(big, 4);
}

TEST(ScenarioTest, NamesTheBadField) {
  auto missing = load::ParseScenarios(nlohmann::json::parse(R"({"scenarios": [{"regions": []}]})"));
  EXPECT_EQ(missing.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(missing.status().message()), HasSubstr("scenarios[0].instruction"));
  auto with = load::ParseScenarios(nlohmann::json::parse(
      R"({"scenarios": [{"instruction": "x", "regions": [], "scene_with": "later"}]})"));
  EXPECT_THAT(std::string(with.status().message()), HasSubstr("scene_with"));
  auto answers = load::ParseScenarios(nlohmann::json::parse(
      R"({"scenarios": [{"instruction": "x", "regions": [], "answers": [1]}]})"));
  EXPECT_THAT(std::string(answers.status().message()), HasSubstr("answers"));
  EXPECT_EQ(load::ParseScenarios(nlohmann::json::parse(R"({"scenarios": []})")).status().code(),
            absl::StatusCode::kInvalidArgument);
}

load::Scenario TwoCups() {
  auto parsed = load::ParseScenarios(nlohmann::json::parse(R"({"scenarios": [{
      "name": "two", "instruction": "bring me the red cup", "target": "cup",
      "regions": [{"box": [10, 10, 20, 20], "caption": "a red cup"},
                  {"box": [50, 10, 20, 20], "caption": "a red cup on the shelf"},
                  {"box": [90, 10, 20, 20], "caption": "a wooden shelf"}],
      "answers": ["the left one"]}]})"));
  return (*parsed)[0];
}

TEST(PerturbTest, RewritesOnlyDistractorsAndIsDeterministic) {
  const load::Scenario base = TwoCups();
  const load::Scenario a = load::PerturbForColdStart(base, 1);
  const load::Scenario b = load::PerturbForColdStart(base, 1);
  const load::Scenario c = load::PerturbForColdStart(base, 2);
  EXPECT_EQ(a.scene.regions().regions(0).caption(), "a red cup");
  EXPECT_EQ(a.scene.regions().regions(1).caption(), "a red cup on the shelf");
  EXPECT_NE(a.scene.regions().regions(2).caption(), "a wooden shelf");
  EXPECT_EQ(a.scene.regions().regions(2).caption(), b.scene.regions().regions(2).caption());
  EXPECT_NE(a.scene.regions().regions(2).caption(), c.scene.regions().regions(2).caption());
  EXPECT_NEAR(a.scene.regions().regions(2).box().x(), 90, 3.0);
}

class RunLoadTest : public ::testing::Test {
 protected:
  void SetUp() override {
    grpc::EnableDefaultHealthCheckService(true);
    grpc::ServerBuilder builder;
    builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port_);
    builder.RegisterService(&fake_);
    server_ = builder.BuildAndStart();
    options_.robots = 4;
    options_.connections = 2;
    options_.warmup = absl::ZeroDuration();
    options_.duration = absl::Milliseconds(300);
    options_.floor_duration = absl::Milliseconds(100);
  }
  void TearDown() override { server_->Shutdown(); }
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }

  testing_util::FakeSessionService fake_;
  std::unique_ptr<grpc::Server> server_;
  int port_ = 0;
  load::LoadOptions options_;
};

TEST_F(RunLoadTest, RunsWholeConversationsWithoutErrors) {
  auto report = load::RunLoad(address(), {TwoCups()}, options_);
  ASSERT_TRUE(report.ok()) << report.status();
  EXPECT_TRUE(report->errors.empty());
  ASSERT_EQ(report->outcomes.size(), 1u);
  EXPECT_GT(report->outcomes.at("plan"), 0);
  EXPECT_GT(report->floor.count, 0);
  // Every conversation: Instruct (question) then Answer (plan).
  EXPECT_EQ(report->rpcs.at("Instruct").count, report->rpcs.at("Answer").count);
  EXPECT_EQ(report->conversation.count, report->outcomes.at("plan"));
  EXPECT_DOUBLE_EQ(report->turns_per_conversation, 2.0);
  const nlohmann::json json = load::ReportToJson(*report);
  EXPECT_EQ(json["error_count"], 0);
  EXPECT_TRUE(json["rpcs"]["Answer"].contains("floor_ratio"));
  EXPECT_THAT(load::ReportToTable(*report), HasSubstr("health(floor)"));
}

TEST_F(RunLoadTest, ColdModeObservesAndStopsAtTheConversationBound) {
  load::Scenario observe = TwoCups();
  observe.scene_with_instruct = false;
  options_.cold = true;
  options_.max_conversations = 10;
  options_.duration = absl::Seconds(20);  // The count bound ends the run first.
  options_.floor_duration = absl::ZeroDuration();
  auto report = load::RunLoad(address(), {observe}, options_);
  ASSERT_TRUE(report.ok()) << report.status();
  EXPECT_EQ(report->conversations_started, 10);
  EXPECT_EQ(report->outcomes.at("plan"), 10);
  EXPECT_EQ(report->rpcs.at("Observe").count, 10);
  EXPECT_EQ(report->floor.count, 0);
  EXPECT_LT(report->measured_seconds, 20.0);
}

TEST_F(RunLoadTest, CancelsWhenTheScenarioRunsOutOfAnswers) {
  load::Scenario silent = TwoCups();
  silent.answers.clear();
  options_.max_conversations = 3;
  auto report = load::RunLoad(address(), {silent}, options_);
  ASSERT_TRUE(report.ok());
  EXPECT_EQ(report->outcomes.at("cancelled"), 3);
  EXPECT_EQ(report->rpcs.at("Cancel").count, 3);
}

TEST_F(RunLoadTest, CountsErrorsByStatusCode) {
  options_.max_conversations = 4;
  options_.floor_duration = absl::ZeroDuration();
  fake_.FailNext(1000);  // Each turn fails after the client's retries.
  options_.deadline = absl::Seconds(2);
  auto report = load::RunLoad(address(), {TwoCups()}, options_);
  ASSERT_TRUE(report.ok());
  EXPECT_EQ(report->errors.at("UNAVAILABLE"), 4);
  EXPECT_EQ(report->outcomes.at("error"), 4);
}

TEST_F(RunLoadTest, ThinkTimeIsNotCountedAsLatency) {
  options_.think_time = absl::Milliseconds(200);
  options_.max_conversations = 4;
  options_.floor_duration = absl::ZeroDuration();
  const absl::Time start = absl::Now();
  auto report = load::RunLoad(address(), {TwoCups()}, options_);
  ASSERT_TRUE(report.ok());
  EXPECT_EQ(report->outcomes.at("plan"), 4);
  // Each conversation thinks 200 ms before its answer, yet its latency is the two turns.
  EXPECT_GE(absl::Now() - start, absl::Milliseconds(200));
  EXPECT_LT(report->conversation.p50_ms, 200.0);
}

TEST_F(RunLoadTest, RejectsOptionsOutsideTheBounds) {
  load::LoadOptions bad = options_;
  bad.robots = 0;
  EXPECT_EQ(load::RunLoad(address(), {TwoCups()}, bad).status().code(),
            absl::StatusCode::kInvalidArgument);
  bad = options_;
  bad.robots = 2001;
  EXPECT_EQ(load::RunLoad(address(), {TwoCups()}, bad).status().code(),
            absl::StatusCode::kInvalidArgument);
  bad = options_;
  bad.duration = absl::Minutes(10) + absl::Seconds(1);
  EXPECT_EQ(load::RunLoad(address(), {TwoCups()}, bad).status().code(),
            absl::StatusCode::kInvalidArgument);
  bad = options_;
  bad.rate = -1;
  EXPECT_EQ(load::RunLoad(address(), {TwoCups()}, bad).status().code(),
            absl::StatusCode::kInvalidArgument);
  bad = options_;
  bad.think_time = absl::Seconds(61);
  EXPECT_EQ(load::RunLoad(address(), {TwoCups()}, bad).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(load::RunLoad(address(), {}, options_).status().code(),
            absl::StatusCode::kInvalidArgument);
}

}  // namespace
