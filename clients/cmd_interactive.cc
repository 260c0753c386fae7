// ttr-client interactive: holds one robot's conversation in the terminal.
//   ttr-client interactive --robot_id R [--scene scene.json|photo.png] [--annotate out.png]
// Prompts "instruction> " for a task, sends it (with the scene when one is set),
// prints the state, the candidates and what the robot says; on a question prompts
// "answer> " until a plan or an abort. Lines starting with ':' are commands:
//   :scene FILE   use another scene (sent with the next instruction, or as Observe
//                 when the robot waits for a scene)
//   :cancel       cancel the task        :session   print GetSession as JSON
//   :quit         leave (so does end of input)
// Every prompt is flushed, so a script can drive it through a pipe.
#include <cstdio>
#include <iostream>
#include <string>

#include "absl/flags/flag.h"
#include "absl/strings/str_format.h"
#include "absl/strings/strip.h"
#include "clients/annotate.h"
#include "clients/commands.h"
#include "clients/robot_client.h"
#include "clients/scene_io.h"

namespace {

std::string StripPrefix(const std::string& name, const std::string& prefix) {
  return name.rfind(prefix, 0) == 0 ? name.substr(prefix.size()) : name;
}

std::string BoxText(const ttr::v1::Box& b) {
  return absl::StrFormat("[%.0f, %.0f, %.0f, %.0f]", b.x(), b.y(), b.w(), b.h());
}

void PrintResponse(const ttr::v1::ResolveResponse& r) {
  std::printf("[turn %lld] %s, state %s\n", static_cast<long long>(r.turn()),
              StripPrefix(ttr::v1::SessionState_Name(r.session_state()), "SESSION_STATE_").c_str(),
              StripPrefix(ttr::v1::AmbiguityState_Name(r.state()), "AMBIGUITY_STATE_").c_str());
  if (r.candidates_size() > 0) std::printf("  candidates:\n");
  for (int i = 0; i < r.candidates_size(); ++i) {
    const auto& c = r.candidates(i);
    std::printf("    #%d %s (%.2f) at %s\n", i, c.caption().c_str(), c.score(),
                BoxText(c.box()).c_str());
  }
  if (r.has_plan()) {
    std::printf("  plan (%s):\n", r.plan().complete() ? "complete" : "incomplete");
    for (const auto& action : r.plan().actions()) {
      std::string line = StripPrefix(ttr::v1::ActionType_Name(action.type()), "ACTION_TYPE_");
      for (const auto& arg : action.arguments()) {
        line += " " + StripPrefix(ttr::v1::Role_Name(arg.role()), "ROLE_") + "=\"" + arg.text() + "\"";
        if (arg.has_object()) line += " -> \"" + arg.object().caption() + "\" " + BoxText(arg.object().box());
        if (arg.has_location()) line += " -> " + arg.location().name();
        if (!arg.grounded()) line += " (ungrounded)";
      }
      std::printf("    %s\n", line.c_str());
    }
  }
  if (r.has_question()) {
    for (const auto& option : r.question().options()) {
      std::printf("  option: %s (#%d)\n", option.label().c_str(), option.candidate_index());
    }
  }
  if (r.has_abort_reason()) std::printf("  aborted: %s\n", r.abort_reason().c_str());
  if (!r.say().empty()) std::printf("robot: %s\n", r.say().c_str());
  std::fflush(stdout);
}

bool Prompt(const char* prompt, std::string* line) {
  std::printf("%s", prompt);
  std::fflush(stdout);
  if (!std::getline(std::cin, *line)) return false;
  *line = std::string(absl::StripAsciiWhitespace(*line));
  return true;
}

int Interactive(const std::vector<char*>&) {
  clients::RobotClientOptions options;
  options.deadline = absl::GetFlag(FLAGS_deadline);
  auto robot = clients::RobotClient::Create(absl::GetFlag(FLAGS_robot_id),
                                            clients::ChannelFromFlagsOrExit(), options);
  if (!robot.ok()) {
    std::fprintf(stderr, "%s\n", std::string(robot.status().message()).c_str());
    return 2;
  }
  absl::StatusOr<ttr::v1::SessionInfo> info = (*robot)->GetSession();
  if (info.ok()) (*robot)->SetTurn(info->turn());
  ttr::v1::Scene scene;
  bool have_scene = false;
  auto load_scene = [&](const std::string& path) {
    absl::StatusOr<ttr::v1::Scene> loaded = clients::LoadSceneFile(path);
    if (!loaded.ok()) {
      std::printf("error: %s\n", std::string(loaded.status().message()).c_str());
      return false;
    }
    scene = *std::move(loaded);
    have_scene = true;
    std::printf("scene: %s (%d regions%s)\n", path.c_str(), scene.regions().regions_size(),
                scene.has_image() ? ", image" : "");
    return true;
  };
  if (!absl::GetFlag(FLAGS_scene).empty() && !load_scene(absl::GetFlag(FLAGS_scene))) return 1;

  int errors = 0;
  bool in_task = false;  // A question or a scene is awaited.
  ttr::v1::ResolveResponse last;
  std::string line;
  while (Prompt(in_task && last.has_question() ? "answer> " : "instruction> ", &line)) {
    if (line.empty()) continue;
    absl::StatusOr<ttr::v1::ResolveResponse> response;
    if (line == ":quit") break;
    if (line == ":session") {
      absl::StatusOr<ttr::v1::SessionInfo> s = (*robot)->GetSession();
      std::printf("%s\n", s.ok() ? clients::ToJson(*s).c_str()
                                 : std::string(s.status().message()).c_str());
      continue;
    }
    if (line.rfind(":scene ", 0) == 0) {
      if (!load_scene(std::string(absl::StripAsciiWhitespace(line.substr(7))))) continue;
      if (!in_task || last.has_question()) continue;
      response = (*robot)->Observe(scene);  // The robot was waiting for a scene.
    } else if (line == ":cancel") {
      response = (*robot)->Cancel("operator cancelled");
    } else if (line[0] == ':') {
      std::printf("unknown command %s (:scene FILE, :cancel, :session, :quit)\n", line.c_str());
      continue;
    } else if (in_task && last.has_question()) {
      response = (*robot)->Answer(line);
    } else {
      response = (*robot)->Instruct(line, have_scene ? &scene : nullptr);
    }
    if (!response.ok()) {
      ++errors;
      std::printf("error: %s: %s\n", absl::StatusCodeToString(response.status().code()).c_str(),
                  std::string(response.status().message()).c_str());
      std::fflush(stdout);
      continue;
    }
    last = *response;
    PrintResponse(last);
    in_task = last.has_question() ||
              last.session_state() == ttr::v1::SESSION_STATE_AWAITING_SCENE;
    if (last.session_state() == ttr::v1::SESSION_STATE_AWAITING_SCENE && !last.has_question()) {
      std::printf("(the robot waits for a scene: :scene FILE)\n");
    }
    if (!absl::GetFlag(FLAGS_annotate).empty() && have_scene) {
      absl::Status s = clients::WriteAnnotation(scene, last, absl::GetFlag(FLAGS_annotate));
      std::printf("%s\n", s.ok() ? ("annotated: " + absl::GetFlag(FLAGS_annotate)).c_str()
                                 : std::string(s.message()).c_str());
    }
    std::fflush(stdout);
  }
  std::printf("\nbye\n");
  return errors == 0 ? 0 : 1;
}

const bool kInteractive = clients::RegisterCommand("interactive", &Interactive);

}  // namespace
