// The ttr-load engine: simulated robots running whole Resolve conversations
// (instruct -> question -> answer ... -> plan) from scenarios, closed-loop or at a
// target conversation rate, after a transport-floor phase of grpc.health.v1 Check
// calls at the same concurrency; exact latency percentiles per RPC and per
// conversation, errors by status code, a JSON report. Bounded in time and count.
// RunLoad is thread-safe (it owns its threads); a LoadReport is a plain value.
#ifndef TTR_CLIENTS_LOAD_LOAD_RUNNER_H_
#define TTR_CLIENTS_LOAD_LOAD_RUNNER_H_

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <grpcpp/grpcpp.h>
#include <nlohmann/json.hpp>

#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "ttr/v1/common.pb.h"

namespace load {

// One conversation script: what to say, what the robot sees, how to answer.
struct Scenario {
  std::string name;
  std::string instruction;
  ttr::v1::Scene scene;          // Regions (or an image).
  bool scene_with_instruct = true;  // false: Instruct without a scene, then Observe.
  std::vector<std::string> answers;  // Replies to successive questions, in order.
  std::string target;            // Object word of the wanted thing; cold mode keeps
                                 // captions that contain it and rewrites the others.
};

// Parses a scenario file ({"scenarios": [...]}, see data/load/README.md).
// INVALID_ARGUMENT names the scenario and field.
absl::StatusOr<std::vector<Scenario>> ParseScenarios(const nlohmann::json& json);
absl::StatusOr<std::vector<Scenario>> LoadScenarioFile(const std::string& path);

// Cold mode: a copy of `scenario` whose distractor captions (those without the
// target word) are freshly generated from `seed` (size, colour, material, object,
// relation, landmark: ~1.6 million combinations) and whose boxes move by up to 3 px.
Scenario PerturbForColdStart(const Scenario& scenario, uint64_t seed);

struct LoadOptions {
  // Simulated robots (threads), each with its own id and conversation. Default 100.
  int robots = 100;
  // gRPC connections the robots are spread over. Default 4.
  int connections = 4;
  // Conversations started per second over all robots; 0 = closed loop (each robot
  // starts its next conversation as soon as one ends). Default 0.
  double rate = 0.0;
  // Conversations that start during the warm-up are run but not measured. Default 5 s.
  absl::Duration warmup = absl::Seconds(5);
  // Measured period after warm-up; no conversation starts after it. Default 30 s.
  absl::Duration duration = absl::Seconds(30);
  // Stop starting conversations after this many (0 = no bound). Default 0.
  int64_t max_conversations = 0;
  // Health-check floor phase before the load, same concurrency. Default 5 s; 0 = skip.
  absl::Duration floor_duration = absl::Seconds(5);
  // Deadline of each RPC. Default 10 s.
  absl::Duration deadline = absl::Seconds(10);
  // Pause before each turn after the first and between a robot's conversations
  // (a person answering, the robot driving); not part of any latency. Default 0.
  absl::Duration think_time = absl::ZeroDuration();
  // Turns after which a conversation is cancelled. Default 8.
  int max_turns = 8;
  // true = cold (captions never seen before, PerturbForColdStart per conversation).
  bool cold = false;
  // Prefix of robot ids; each run should use a fresh one. Default "load".
  std::string robot_prefix = "load";
};

// Latency summary of one kind of call, milliseconds.
struct LatencySummary {
  int64_t count = 0;
  double mean_ms = 0, p50_ms = 0, p90_ms = 0, p99_ms = 0, p999_ms = 0, max_ms = 0;
};

// Nearest-rank percentiles of `samples_ms` (sorted in place).
LatencySummary Summarize(std::vector<double>& samples_ms);

struct LoadReport {
  LoadOptions options;
  double measured_seconds = 0;                  // Length of the measured period.
  LatencySummary floor;                         // grpc.health.v1 Check.
  std::map<std::string, LatencySummary> rpcs;   // "Instruct", "Observe", "Answer", "Cancel".
  LatencySummary conversation;                  // Whole conversations, first turn to last.
  std::map<std::string, int64_t> outcomes;      // "plan", "abort", "cancelled", "error"...
  std::map<std::string, int64_t> errors;        // Status code name -> count (all RPCs).
  int64_t conversations_started = 0;            // Including warm-up.
  double turns_per_conversation = 0;
  int64_t rate_slots_missed = 0;                // Rate mode: starts later than 100 ms.
};

// Runs the floor phase and the load against `address` (plaintext loopback or a
// private network). INVALID_ARGUMENT for bad options (robots 1-2000, duration at
// most 10 minutes, ...) or no scenarios.
absl::StatusOr<LoadReport> RunLoad(const std::string& address,
                                   const std::vector<Scenario>& scenarios,
                                   const LoadOptions& options);

// The report as JSON (see docs/performance.md) and as a readable table with each
// latency's ratio to the floor at the same percentile.
nlohmann::json ReportToJson(const LoadReport& report);
std::string ReportToTable(const LoadReport& report);

}  // namespace load

#endif  // TTR_CLIENTS_LOAD_LOAD_RUNNER_H_
