// ttr-load: load test of the session service with simulated robots.
//   ttr-load --address 127.0.0.1:50051 --scenarios data/load/scenarios.json
//            --robots 100 --duration 30s [--rate 50] [--mode cold] [--report out.json]
// Prints a table (latency per RPC and per conversation, each as a ratio to the
// grpc.health.v1 floor measured first at the same concurrency) and optionally a
// JSON report. Exit status 0 when no RPC failed, 1 otherwise, 2 on bad flags.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "absl/flags/flag.h"
#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "clients/load/load_runner.h"
#include "common/flags.h"

ABSL_FLAG(std::string, address, "127.0.0.1:50051", "Session service HOST:PORT. Env: TTR_ADDRESS");
ABSL_FLAG(std::string, scenarios, "data/load/scenarios.json", "Scenario file (data/load/README.md)");
ABSL_FLAG(int, robots, 100, "Simulated robots (concurrent conversations), 1-2000");
ABSL_FLAG(int, connections, 4, "gRPC connections the robots share, 1-64");
ABSL_FLAG(double, rate, 0, "Conversations started per second; 0 = closed loop");
ABSL_FLAG(absl::Duration, warmup, absl::Seconds(5), "Unmeasured warm-up, at most 2m");
ABSL_FLAG(absl::Duration, duration, absl::Seconds(30), "Measured period, at most 10m");
ABSL_FLAG(int64_t, max_conversations, 0, "Stop after this many conversations; 0 = no bound");
ABSL_FLAG(absl::Duration, floor_duration, absl::Seconds(5), "Health-check floor phase; 0 = skip");
ABSL_FLAG(absl::Duration, deadline, absl::Seconds(10), "Deadline of each RPC");
ABSL_FLAG(absl::Duration, think_time, absl::ZeroDuration(),
          "Pause before each later turn and between conversations (not measured)");
ABSL_FLAG(int, max_turns, 8, "Turns after which a conversation is cancelled");
ABSL_FLAG(std::string, mode, "warm", "warm (scenes repeat) or cold (captions never seen before)");
ABSL_FLAG(std::string, report, "", "Also write the JSON report to this file");
ABSL_FLAG(std::string, robot_prefix, "", "Robot id prefix; \"\" = load-<pid>-<time>");

int main(int argc, char** argv) {
  common::ParseFlagsWithEnvironment(argc, argv, "ttr-load --address=HOST:PORT --scenarios=F");
  load::LoadOptions options;
  options.robots = absl::GetFlag(FLAGS_robots);
  options.connections = absl::GetFlag(FLAGS_connections);
  options.rate = absl::GetFlag(FLAGS_rate);
  options.warmup = absl::GetFlag(FLAGS_warmup);
  options.duration = absl::GetFlag(FLAGS_duration);
  options.max_conversations = absl::GetFlag(FLAGS_max_conversations);
  options.floor_duration = absl::GetFlag(FLAGS_floor_duration);
  options.deadline = absl::GetFlag(FLAGS_deadline);
  options.max_turns = absl::GetFlag(FLAGS_max_turns);
  options.think_time = absl::GetFlag(FLAGS_think_time);
  const std::string mode = absl::GetFlag(FLAGS_mode);
  if (mode != "warm" && mode != "cold") {
    std::fprintf(stderr, "--mode: 'warm' or 'cold', not '%s'\n", mode.c_str());
    return 2;
  }
  options.cold = mode == "cold";
  options.robot_prefix = absl::GetFlag(FLAGS_robot_prefix);
  if (options.robot_prefix.empty()) {
    options.robot_prefix = absl::StrCat("load-", getpid(), "-", absl::ToUnixSeconds(absl::Now()) % 100000);
  }
  auto scenarios = load::LoadScenarioFile(absl::GetFlag(FLAGS_scenarios));
  if (!scenarios.ok()) {
    std::fprintf(stderr, "--scenarios: %s\n", std::string(scenarios.status().message()).c_str());
    return 2;
  }
  auto report = load::RunLoad(absl::GetFlag(FLAGS_address), *scenarios, options);
  if (!report.ok()) {
    std::fprintf(stderr, "%s\n", report.status().ToString().c_str());
    return report.status().code() == absl::StatusCode::kInvalidArgument ? 2 : 1;
  }
  std::printf("%s", load::ReportToTable(*report).c_str());
  nlohmann::json json = load::ReportToJson(*report);
  json["address"] = absl::GetFlag(FLAGS_address);
  json["scenarios"] = absl::GetFlag(FLAGS_scenarios);
  if (!absl::GetFlag(FLAGS_report).empty()) {
    std::ofstream out(absl::GetFlag(FLAGS_report));
    out << json.dump(2) << "\n";
    if (!out) {
      std::fprintf(stderr, "--report: cannot write %s\n", absl::GetFlag(FLAGS_report).c_str());
      return 1;
    }
  }
  return json["error_count"].get<int64_t>() == 0 ? 0 : 1;
}
