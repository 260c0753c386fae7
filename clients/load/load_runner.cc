#include "clients/load/load_runner.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "absl/synchronization/mutex.h"
#include "clients/grpc_tools.h"
#include "clients/robot_client.h"
#include "clients/scene_io.h"
#include "grpc/health/v1/health.grpc.pb.h"

namespace load {
namespace {

// splitmix64: small, deterministic, good enough for picking words.
uint64_t Mix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::string CodeName(absl::StatusCode code) { return absl::StatusCodeToString(code); }

// Samples and counts one robot thread collects; merged at the end.
struct ThreadStats {
  std::map<std::string, std::vector<double>> rpc_ms;
  std::vector<double> conversation_ms;
  std::vector<double> floor_ms;
  std::map<std::string, int64_t> outcomes;
  std::map<std::string, int64_t> errors;
  int64_t turns = 0;
  int64_t measured_conversations = 0;
  int64_t slots_missed = 0;
  absl::Duration think;  // Think time inside the current conversation (not latency).
};

double Ms(absl::Duration d) { return absl::ToDoubleMilliseconds(d); }

std::shared_ptr<grpc::Channel> ConnectionChannel(const std::string& address, int index) {
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(64 << 20);
  args.SetMaxSendMessageSize(64 << 20);
  args.SetInt("ttr.load.connection", index);  // Distinct args: a connection of its own.
  return grpc::CreateCustomChannel(address, grpc::InsecureChannelCredentials(), args);
}

// One conversation of `robot` on `scenario`; returns the outcome name.
std::string RunConversation(clients::RobotClient& robot, const Scenario& scenario,
                            const LoadOptions& options, bool measured, ThreadStats& stats) {
  int turns = 0;
  size_t next_answer = 0;
  absl::Duration thinking = absl::ZeroDuration();
  auto call = [&](const std::string& kind, auto&& fn) {
    if (turns > 0 && options.think_time > absl::ZeroDuration()) {
      absl::SleepFor(options.think_time);
      thinking += options.think_time;
    }
    const absl::Time start = absl::Now();
    absl::StatusOr<ttr::v1::ResolveResponse> r = fn();
    if (measured) stats.rpc_ms[kind].push_back(Ms(absl::Now() - start));
    ++turns;
    if (!r.ok()) ++stats.errors[CodeName(r.status().code())];
    return r;
  };
  absl::StatusOr<ttr::v1::ResolveResponse> response = call("Instruct", [&] {
    return robot.Instruct(scenario.instruction,
                          scenario.scene_with_instruct ? &scenario.scene : nullptr);
  });
  std::string outcome;
  while (outcome.empty()) {
    if (!response.ok()) {
      outcome = "error";
    } else if (response->session_state() == ttr::v1::SESSION_STATE_AWAITING_SCENE &&
               turns < options.max_turns) {
      // The plan so far is incomplete: the robot "drives there" and looks.
      response = call("Observe", [&] { return robot.Observe(scenario.scene); });
    } else if (response->has_plan()) {
      outcome = "plan";
    } else if (response->has_abort_reason()) {
      outcome = "abort";
    } else if (turns >= options.max_turns) {
      response = call("Cancel", [&] { return robot.Cancel("ttr-load: turn limit"); });
      outcome = response.ok() ? "turn_limit" : "error";
    } else if (response->has_question()) {
      if (next_answer < scenario.answers.size()) {
        const std::string& text = scenario.answers[next_answer++];
        response = call("Answer", [&] { return robot.Answer(text); });
      } else {
        response = call("Cancel", [&] { return robot.Cancel("ttr-load: no more answers"); });
        outcome = response.ok() ? "cancelled" : "error";
      }
    } else {
      outcome = "unexpected_response";
    }
  }
  if (outcome == "error") {
    // The turn number may be out of step now: start afresh.
    (void)robot.EndSession();
    robot.Reset();
  }
  stats.turns += measured ? turns : 0;
  stats.think += thinking;
  return outcome;
}

}  // namespace

absl::StatusOr<std::vector<Scenario>> ParseScenarios(const nlohmann::json& json) {
  auto list = json.is_object() ? json.find("scenarios") : json.end();
  if (list == json.end() || !list->is_array() || list->empty()) {
    return absl::InvalidArgumentError("scenarios: need a non-empty array");
  }
  std::vector<Scenario> out;
  for (size_t i = 0; i < list->size(); ++i) {
    const nlohmann::json& item = (*list)[i];
    const std::string where = absl::StrCat("scenarios[", i, "]");
    if (!item.is_object()) return absl::InvalidArgumentError(where + ": not an object");
    Scenario s;
    auto text = [&](const char* key, std::string* field, bool required) -> absl::Status {
      auto it = item.find(key);
      if (it == item.end()) {
        return required ? absl::InvalidArgumentError(absl::StrCat(where, ".", key, ": missing"))
                        : absl::OkStatus();
      }
      if (!it->is_string()) return absl::InvalidArgumentError(absl::StrCat(where, ".", key, ": need a string"));
      *field = it->get<std::string>();
      return absl::OkStatus();
    };
    if (auto st = text("name", &s.name, false); !st.ok()) return st;
    if (s.name.empty()) s.name = where;
    if (auto st = text("instruction", &s.instruction, true); !st.ok()) return st;
    if (auto st = text("target", &s.target, false); !st.ok()) return st;
    std::string with = "instruct";
    if (auto st = text("scene_with", &with, false); !st.ok()) return st;
    if (with != "instruct" && with != "observe") {
      return absl::InvalidArgumentError(where + ".scene_with: 'instruct' or 'observe'");
    }
    s.scene_with_instruct = with == "instruct";
    absl::StatusOr<ttr::v1::Scene> scene = clients::SceneFromJson(item);
    if (!scene.ok()) return absl::InvalidArgumentError(absl::StrCat(where, ".", scene.status().message()));
    s.scene = *std::move(scene);
    auto answers = item.find("answers");
    if (answers != item.end()) {
      if (!answers->is_array()) return absl::InvalidArgumentError(where + ".answers: need an array");
      for (const auto& a : *answers) {
        if (!a.is_string()) return absl::InvalidArgumentError(where + ".answers: need strings");
        s.answers.push_back(a.get<std::string>());
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

absl::StatusOr<std::vector<Scenario>> LoadScenarioFile(const std::string& path) {
  absl::StatusOr<std::string> bytes = clients::ReadFileBytes(path);
  if (!bytes.ok()) return bytes.status();
  nlohmann::json json = nlohmann::json::parse(*bytes, nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded()) return absl::InvalidArgumentError(absl::StrCat(path, ": not valid JSON"));
  absl::StatusOr<std::vector<Scenario>> scenarios = ParseScenarios(json);
  if (!scenarios.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": ", scenarios.status().message()));
  }
  return scenarios;
}

Scenario PerturbForColdStart(const Scenario& scenario, uint64_t seed) {
  static const char* const kSizes[] = {"", "small", "large", "tiny"};
  static const char* const kColours[] = {"red", "blue", "green", "yellow", "white", "black",
                                         "grey", "orange", "purple", "pink", "brown", "beige",
                                         "silver", "dark blue"};
  static const char* const kMaterials[] = {"", "plastic", "wooden", "metal", "glass",
                                           "ceramic", "paper", "leather"};
  static const char* const kObjects[] = {
      "book", "bottle", "box", "bowl", "plate", "lamp", "chair", "pillow", "towel", "remote",
      "phone", "laptop", "keyboard", "mouse", "plant", "vase", "jar", "can", "bag", "shoe",
      "hat", "jacket", "clock", "candle", "pen", "notebook", "basket", "tray", "spoon", "fork",
      "knife", "pan", "pot", "kettle", "toaster", "speaker", "cushion", "blanket", "folder",
      "stapler"};
  static const char* const kRelations[] = {"on", "near", "next to", "behind", "under", "beside"};
  static const char* const kLandmarks[] = {"the table", "the shelf", "the counter", "the desk",
                                           "the sofa", "the floor", "the bed", "the window",
                                           "the sink", "the cabinet", "the wall", "the door",
                                           "the chair", "the stove", "the fridge"};
  Scenario out = scenario;
  uint64_t state = Mix(seed);
  auto pick = [&](int n) {
    state = Mix(state);
    return static_cast<int>(state % static_cast<uint64_t>(n));
  };
  for (ttr::v1::Region& r : *out.scene.mutable_regions()->mutable_regions()) {
    if (!scenario.target.empty() && absl::StrContains(r.caption(), scenario.target)) continue;
    std::string caption = "a";
    for (const char* word : {kSizes[pick(4)], kColours[pick(14)], kMaterials[pick(8)],
                             kObjects[pick(40)]}) {
      if (*word != '\0') absl::StrAppend(&caption, " ", word);
    }
    absl::StrAppend(&caption, " ", kRelations[pick(6)], " ", kLandmarks[pick(15)]);
    r.set_caption(caption);
    r.mutable_box()->set_x(std::max(0.0f, r.box().x() + static_cast<float>(pick(7) - 3)));
    r.mutable_box()->set_y(std::max(0.0f, r.box().y() + static_cast<float>(pick(7) - 3)));
  }
  return out;
}

LatencySummary Summarize(std::vector<double>& samples_ms) {
  LatencySummary s;
  s.count = static_cast<int64_t>(samples_ms.size());
  if (samples_ms.empty()) return s;
  std::sort(samples_ms.begin(), samples_ms.end());
  auto rank = [&](double q) {
    const size_t n = samples_ms.size();
    size_t k = static_cast<size_t>(std::ceil(q * static_cast<double>(n)));
    return samples_ms[std::clamp<size_t>(k, 1, n) - 1];
  };
  double sum = 0;
  for (double v : samples_ms) sum += v;
  s.mean_ms = sum / static_cast<double>(s.count);
  s.p50_ms = rank(0.50);
  s.p90_ms = rank(0.90);
  s.p99_ms = rank(0.99);
  s.p999_ms = rank(0.999);
  s.max_ms = samples_ms.back();
  return s;
}

absl::StatusOr<LoadReport> RunLoad(const std::string& address,
                                   const std::vector<Scenario>& scenarios,
                                   const LoadOptions& options) {
  if (scenarios.empty()) return absl::InvalidArgumentError("scenarios: none");
  if (options.robots < 1 || options.robots > 2000) {
    return absl::InvalidArgumentError("--robots: must be in [1, 2000]");
  }
  if (options.connections < 1 || options.connections > 64) {
    return absl::InvalidArgumentError("--connections: must be in [1, 64]");
  }
  if (options.duration <= absl::ZeroDuration() || options.duration > absl::Minutes(10) ||
      options.warmup < absl::ZeroDuration() || options.warmup > absl::Minutes(2) ||
      options.floor_duration < absl::ZeroDuration() || options.floor_duration > absl::Minutes(2)) {
    return absl::InvalidArgumentError(
        "--duration: (0, 10m]; --warmup and --floor_duration: [0, 2m]");
  }
  if (!(options.rate >= 0.0) || options.rate > 100000.0) {
    return absl::InvalidArgumentError("--rate: must be in [0, 100000] (0 = closed loop)");
  }
  if (options.think_time < absl::ZeroDuration() || options.think_time > absl::Seconds(60)) {
    return absl::InvalidArgumentError("--think_time: must be in [0, 60s]");
  }
  if (options.max_turns < 1 || options.max_turns > 100) {
    return absl::InvalidArgumentError("--max_turns: must be in [1, 100]");
  }
  if (options.max_conversations < 0) {
    return absl::InvalidArgumentError("--max_conversations: must not be negative");
  }
  std::vector<std::shared_ptr<grpc::Channel>> channels;
  for (int i = 0; i < options.connections; ++i) {
    channels.push_back(ConnectionChannel(address, i));
    if (absl::Status s = clients::WaitUntilServing(*channels.back(), {""}, absl::Seconds(10));
        !s.ok()) {
      return absl::UnavailableError(absl::StrCat(address, ": ", s.message()));
    }
  }
  std::vector<ThreadStats> stats(options.robots);

  // Phase 1: the floor, grpc.health.v1 Check at the same concurrency.
  if (options.floor_duration > absl::ZeroDuration()) {
    const absl::Time floor_end = absl::Now() + options.floor_duration;
    std::vector<std::thread> threads;
    for (int i = 0; i < options.robots; ++i) {
      threads.emplace_back([&, i] {
        auto stub = grpc::health::v1::Health::NewStub(channels[i % channels.size()]);
        while (absl::Now() < floor_end) {
          grpc::ClientContext context;
          context.set_deadline(absl::ToChronoTime(absl::Now() + options.deadline));
          grpc::health::v1::HealthCheckRequest request;
          grpc::health::v1::HealthCheckResponse response;
          const absl::Time start = absl::Now();
          grpc::Status status = stub->Check(&context, request, &response);
          if (status.ok()) {
            stats[i].floor_ms.push_back(Ms(absl::Now() - start));
          } else {
            ++stats[i].errors[CodeName(static_cast<absl::StatusCode>(status.error_code()))];
          }
        }
      });
    }
    for (auto& t : threads) t.join();
  }

  // Phase 2: conversations.
  const absl::Time start = absl::Now();
  const absl::Time measure_from = start + options.warmup;
  const absl::Time stop_starting = measure_from + options.duration;
  std::atomic<int64_t> started{0};
  std::atomic<int64_t> next_slot{0};
  std::vector<std::thread> threads;
  for (int i = 0; i < options.robots; ++i) {
    threads.emplace_back([&, i] {
      ThreadStats& mine = stats[i];
      clients::RobotClientOptions robot_options;
      robot_options.deadline = options.deadline;
      auto robot = clients::RobotClient::Create(absl::StrCat(options.robot_prefix, "-", i),
                                                channels[i % channels.size()], robot_options);
      if (!robot.ok()) {
        ++mine.errors[CodeName(robot.status().code())];
        return;
      }
      while (true) {
        absl::Time begin = absl::Now();
        if (options.rate > 0) {
          const int64_t slot = next_slot.fetch_add(1);
          const absl::Time due = start + absl::Seconds(static_cast<double>(slot) / options.rate);
          if (due >= stop_starting) break;
          if (due > begin) absl::SleepFor(due - begin);
          begin = absl::Now();
          if (begin - due > absl::Milliseconds(100)) ++mine.slots_missed;
        }
        if (begin >= stop_starting) break;
        const int64_t n = started.fetch_add(1);
        if (options.max_conversations > 0 && n >= options.max_conversations) break;
        const Scenario& base = scenarios[static_cast<size_t>(n) % scenarios.size()];
        const bool measured = begin >= measure_from;
        std::string outcome;
        mine.think = absl::ZeroDuration();
        if (options.cold) {
          const Scenario fresh = PerturbForColdStart(base, static_cast<uint64_t>(n) * 7919 + 17);
          outcome = RunConversation(**robot, fresh, options, measured, mine);
        } else {
          outcome = RunConversation(**robot, base, options, measured, mine);
        }
        if (measured) {
          mine.conversation_ms.push_back(Ms(absl::Now() - begin - mine.think));
          ++mine.outcomes[outcome];
          ++mine.measured_conversations;
        }
        if (options.think_time > absl::ZeroDuration() && options.rate <= 0) {
          absl::SleepFor(options.think_time);  // Before this robot's next task.
        }
      }
      (void)(*robot)->EndSession();
    });
  }
  for (auto& t : threads) t.join();
  const absl::Time end = absl::Now();

  LoadReport report;
  report.options = options;
  report.measured_seconds = std::max(0.0, absl::ToDoubleSeconds(std::min(end, stop_starting) - measure_from));
  std::vector<double> floor, conversation;
  std::map<std::string, std::vector<double>> rpcs;
  int64_t turns = 0, conversations = 0;
  for (ThreadStats& s : stats) {
    floor.insert(floor.end(), s.floor_ms.begin(), s.floor_ms.end());
    conversation.insert(conversation.end(), s.conversation_ms.begin(), s.conversation_ms.end());
    for (auto& [kind, v] : s.rpc_ms) rpcs[kind].insert(rpcs[kind].end(), v.begin(), v.end());
    for (auto& [k, v] : s.outcomes) report.outcomes[k] += v;
    for (auto& [k, v] : s.errors) report.errors[k] += v;
    turns += s.turns;
    conversations += s.measured_conversations;
    report.rate_slots_missed += s.slots_missed;
  }
  report.floor = Summarize(floor);
  report.conversation = Summarize(conversation);
  for (auto& [kind, v] : rpcs) report.rpcs[kind] = Summarize(v);
  report.conversations_started = started.load();
  if (options.max_conversations > 0) {
    report.conversations_started = std::min(report.conversations_started, options.max_conversations);
  }
  report.turns_per_conversation =
      conversations > 0 ? static_cast<double>(turns) / static_cast<double>(conversations) : 0.0;
  return report;
}

namespace {

nlohmann::json SummaryJson(const LatencySummary& s, const LatencySummary* floor,
                           double seconds) {
  nlohmann::json j = {{"count", s.count},   {"mean_ms", s.mean_ms}, {"p50_ms", s.p50_ms},
                      {"p90_ms", s.p90_ms}, {"p99_ms", s.p99_ms},   {"p999_ms", s.p999_ms},
                      {"max_ms", s.max_ms}};
  if (seconds > 0) j["per_second"] = static_cast<double>(s.count) / seconds;
  if (floor != nullptr && floor->count > 0 && s.count > 0) {
    j["floor_ratio"] = {{"p50", s.p50_ms / floor->p50_ms},
                        {"p90", s.p90_ms / floor->p90_ms},
                        {"p99", s.p99_ms / floor->p99_ms},
                        {"p999", s.p999_ms / floor->p999_ms}};
  }
  return j;
}

}  // namespace

nlohmann::json ReportToJson(const LoadReport& r) {
  nlohmann::json j;
  j["options"] = {{"robots", r.options.robots},
                  {"connections", r.options.connections},
                  {"rate", r.options.rate},
                  {"warmup_s", absl::ToDoubleSeconds(r.options.warmup)},
                  {"duration_s", absl::ToDoubleSeconds(r.options.duration)},
                  {"floor_duration_s", absl::ToDoubleSeconds(r.options.floor_duration)},
                  {"max_conversations", r.options.max_conversations},
                  {"think_time_s", absl::ToDoubleSeconds(r.options.think_time)},
                  {"mode", r.options.cold ? "cold" : "warm"}};
  j["measured_seconds"] = r.measured_seconds;
  j["floor"] = SummaryJson(r.floor, nullptr, absl::ToDoubleSeconds(r.options.floor_duration));
  j["rpcs"] = nlohmann::json::object();
  for (const auto& [kind, s] : r.rpcs) j["rpcs"][kind] = SummaryJson(s, &r.floor, r.measured_seconds);
  j["conversation"] = SummaryJson(r.conversation, &r.floor, r.measured_seconds);
  j["outcomes"] = r.outcomes;
  j["errors"] = r.errors;
  int64_t total_errors = 0;
  for (const auto& [k, v] : r.errors) total_errors += v;
  j["error_count"] = total_errors;
  j["conversations_started"] = r.conversations_started;
  j["turns_per_conversation"] = r.turns_per_conversation;
  j["rate_slots_missed"] = r.rate_slots_missed;
  return j;
}

std::string ReportToTable(const LoadReport& r) {
  std::string out = absl::StrFormat(
      "ttr-load: %d robots, %d connections, %s, %s mode, measured %.1f s after %.0f s warm-up\n",
      r.options.robots, r.options.connections,
      r.options.rate > 0 ? absl::StrFormat("%.1f conversations/s", r.options.rate)
      : r.options.think_time > absl::ZeroDuration()
          ? absl::StrFormat("closed loop, %s think time", absl::FormatDuration(r.options.think_time))
          : "closed loop",
      r.options.cold ? "cold" : "warm", r.measured_seconds, absl::ToDoubleSeconds(r.options.warmup));
  absl::StrAppend(&out, absl::StrFormat("%-14s %8s %9s %8s %8s %8s %9s %8s | %8s %8s %8s %8s\n",
                                        "call", "count", "per s", "p50 ms", "p90 ms", "p99 ms",
                                        "p99.9 ms", "max ms", "p50/fl", "p90/fl", "p99/fl",
                                        "p99.9/fl"));
  auto row = [&](const std::string& name, const LatencySummary& s, double seconds, bool ratio) {
    absl::StrAppend(&out, absl::StrFormat("%-14s %8d %9.1f %8.3f %8.3f %8.3f %9.3f %8.3f", name,
                                          s.count, seconds > 0 ? s.count / seconds : 0.0, s.p50_ms,
                                          s.p90_ms, s.p99_ms, s.p999_ms, s.max_ms));
    if (ratio && r.floor.count > 0 && s.count > 0) {
      absl::StrAppend(&out, absl::StrFormat(" | %8.1f %8.1f %8.1f %8.1f", s.p50_ms / r.floor.p50_ms,
                                            s.p90_ms / r.floor.p90_ms, s.p99_ms / r.floor.p99_ms,
                                            s.p999_ms / r.floor.p999_ms));
    }
    absl::StrAppend(&out, "\n");
  };
  row("health(floor)", r.floor, absl::ToDoubleSeconds(r.options.floor_duration), false);
  for (const auto& [kind, s] : r.rpcs) row(kind, s, r.measured_seconds, true);
  row("conversation", r.conversation, r.measured_seconds, true);
  std::string outcomes, errors;
  for (const auto& [k, v] : r.outcomes) absl::StrAppend(&outcomes, " ", k, "=", v);
  for (const auto& [k, v] : r.errors) absl::StrAppend(&errors, " ", k, "=", v);
  absl::StrAppend(&out, absl::StrFormat("outcomes:%s\nerrors:%s\nturns per conversation: %.2f\n",
                                        outcomes.empty() ? " none" : outcomes,
                                        errors.empty() ? " none" : errors,
                                        r.turns_per_conversation));
  if (r.options.rate > 0) {
    absl::StrAppend(&out, absl::StrFormat("rate slots started >100 ms late: %d\n", r.rate_slots_missed));
  }
  return out;
}

}  // namespace load
