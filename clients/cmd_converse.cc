// ttr-client converse --address A --script F [--json]: plays a scripted
// conversation against ttr.v1.SessionService and prints it as a chat
// ("person: ...", "robot: ..."), or with --json one protobuf-JSON ResolveResponse
// per line. Script (JSON):
//   {"robot_id": "r1", "turns": [
//      {"instruct": {"instruction": "bring me the red cup",
//                    "regions": [{"box": [x, y, w, h], "caption": "a red cup", "score": 0.9}],
//                    "image": {"width": 640, "height": 480}}},
//      {"observe": {"regions_file": "scene.json"}},      // or "image_file": "scene.png"
//      {"answer": "the blue one"},
//      {"cancel": "changed my mind"}]}
// "instruct" may also be a plain string (no scene). Relative file paths are read
// from the script's directory. A robot with a live session continues from its turn.
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "absl/flags/declare.h"
#include "absl/flags/flag.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "clients/commands.h"
#include "clients/robot_client.h"
#include "clients/scene_io.h"
#include "common/region_json.h"
#include "nlohmann/json.hpp"

ABSL_FLAG(std::string, script, "", "converse: the conversation script (JSON) to play");
ABSL_DECLARE_FLAG(bool, json);  // clients/cmd_caption.cc: print JSON instead of text.

namespace {

std::string Short(const std::string& name, const std::string& prefix) {
  return name.rfind(prefix, 0) == 0 ? name.substr(prefix.size()) : name;
}

// The scene a turn object describes, or nullopt when it has none.
absl::StatusOr<std::optional<ttr::v1::Scene>> SceneOf(const nlohmann::json& turn,
                                                      const std::string& dir) {
  auto resolve = [&dir](const std::string& path) {
    return path.empty() || path[0] == '/' ? path : absl::StrCat(dir, "/", path);
  };
  if (turn.contains("regions")) {
    auto scene = clients::SceneFromJson(turn);
    if (!scene.ok()) return scene.status();
    return std::optional<ttr::v1::Scene>(*scene);
  }
  for (const char* key : {"regions_file", "image_file"}) {
    if (!turn.contains(key)) continue;
    if (!turn[key].is_string()) {
      return absl::InvalidArgumentError(absl::StrCat(key, ": must be a path string"));
    }
    auto scene = clients::LoadSceneFile(resolve(turn[key].get<std::string>()));
    if (!scene.ok()) return scene.status();
    if (turn.contains("image")) {
      absl::StatusOr<common::JsonImageSize> size = common::ImageSizeField(turn);
      if (!size.ok()) return size.status();
      scene->mutable_image_size()->set_width(size->width);
      scene->mutable_image_size()->set_height(size->height);
    }
    return std::optional<ttr::v1::Scene>(*scene);
  }
  return std::optional<ttr::v1::Scene>();
}

std::string SceneNote(const ttr::v1::Scene& scene) {
  if (scene.has_image()) return absl::StrCat("(shows an image, ", scene.image().size(), " bytes)");
  return absl::StrCat("(shows ", scene.regions().regions_size(), " regions)");
}

void PrintChat(const ttr::v1::ResolveResponse& r) {
  std::printf("robot:  %s\n", r.say().c_str());
  std::string note = absl::StrCat(
      "        [turn ", r.turn(), ", ", Short(ttr::v1::SessionState_Name(r.session_state()), "SESSION_STATE_"));
  if (r.state() != ttr::v1::AMBIGUITY_STATE_UNSPECIFIED) {
    absl::StrAppend(&note, ", ", Short(ttr::v1::AmbiguityState_Name(r.state()), "AMBIGUITY_STATE_"),
                    ", ", r.candidates_size(), " candidate(s)");
  }
  std::printf("%s]\n", note.c_str());
  if (r.has_question() && r.question().options_size() > 0) {
    std::vector<std::string> options;
    for (const auto& o : r.question().options()) options.push_back(o.label());
    std::printf("        options: %s\n", absl::StrJoin(options, " | ").c_str());
  }
  if (r.has_plan()) {
    std::vector<std::string> steps;
    for (const auto& action : r.plan().actions()) {
      std::vector<std::string> args;
      for (const auto& a : action.arguments()) {
        std::string text = a.text();
        if (a.has_object()) {
          text = absl::StrCat("\"", a.object().caption(), "\" @[", static_cast<int>(a.object().box().x()),
                              ",", static_cast<int>(a.object().box().y()), "]");
        } else if (a.has_location()) {
          text = absl::StrCat(a.location().name(), " (", a.location().x(), ", ", a.location().y(), ")");
        } else if (!a.grounded()) {
          absl::StrAppend(&text, "?");
        }
        args.push_back(text);
      }
      steps.push_back(absl::StrCat(Short(ttr::v1::ActionType_Name(action.type()), "ACTION_TYPE_"),
                                   "(", absl::StrJoin(args, ", "), ")"));
    }
    std::printf("        plan%s: %s\n", r.plan().complete() ? "" : " (waiting for the scene)",
                absl::StrJoin(steps, " -> ").c_str());
  }
  if (r.has_abort_reason()) std::printf("        aborted: %s\n", r.abort_reason().c_str());
}

int Converse(const std::vector<char*>&) {
  const std::string path = absl::GetFlag(FLAGS_script);
  if (path.empty()) {
    std::fprintf(stderr, "converse: give --script FILE\n");
    return 2;
  }
  std::ifstream in(path);
  if (!in) return clients::FailWithStatus("converse", absl::NotFoundError(absl::StrCat(path, ": cannot be read")));
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json script = nlohmann::json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  if (script.is_discarded() || !script.is_object() || !script.contains("turns") ||
      !script["turns"].is_array()) {
    return clients::FailWithStatus("converse", absl::InvalidArgumentError(absl::StrCat(path, ": expected {\"robot_id\", \"turns\": [...]}")));
  }
  const std::string dir = path.find('/') == std::string::npos ? "." : path.substr(0, path.rfind('/'));
  const std::string robot_id = script.value("robot_id", absl::GetFlag(FLAGS_robot_id));
  clients::RobotClientOptions options;
  options.deadline = absl::GetFlag(FLAGS_deadline);
  auto robot = clients::RobotClient::Create(robot_id, clients::ChannelFromFlagsOrExit(), options);
  if (!robot.ok()) return clients::FailWithStatus("converse", robot.status());
  if (auto info = (*robot)->GetSession(); info.ok()) (*robot)->SetTurn(info->turn());
  const bool json = absl::GetFlag(FLAGS_json);
  for (size_t i = 0; i < script["turns"].size(); ++i) {
    const nlohmann::json& turn = script["turns"][i];
    const std::string where = absl::StrCat(path, ": turns[", i, "]");
    absl::StatusOr<ttr::v1::ResolveResponse> response;
    if (turn.contains("instruct")) {
      const nlohmann::json& t = turn["instruct"];
      const std::string instruction =
          t.is_string() ? t.get<std::string>() : t.is_object() ? t.value("instruction", "") : "";
      auto scene = t.is_object() ? SceneOf(t, dir) : std::optional<ttr::v1::Scene>();
      if (!scene.ok()) return clients::FailWithStatus("converse", absl::InvalidArgumentError(absl::StrCat(where, ": ", scene.status().message())));
      if (!json) {
        std::printf("person: %s%s\n", instruction.c_str(),
                    *scene ? absl::StrCat("  ", SceneNote(**scene)).c_str() : "");
      }
      response = (*robot)->Instruct(instruction, *scene ? &**scene : nullptr);
    } else if (turn.contains("observe")) {
      auto scene = SceneOf(turn["observe"], dir);
      if (!scene.ok() || !*scene) {
        return clients::FailWithStatus("converse", absl::InvalidArgumentError(absl::StrCat(where, ": observe needs regions, regions_file or image_file")));
      }
      if (!json) std::printf("robot looks around %s\n", SceneNote(**scene).c_str());
      response = (*robot)->Observe(**scene);
    } else if (turn.contains("answer") && turn["answer"].is_string()) {
      if (!json) std::printf("person: %s\n", turn["answer"].get<std::string>().c_str());
      response = (*robot)->Answer(turn["answer"].get<std::string>());
    } else if (turn.contains("cancel")) {
      const std::string reason = turn["cancel"].is_string() ? turn["cancel"].get<std::string>() : "";
      if (!json) std::printf("person: (cancels%s)\n", reason.empty() ? "" : (": " + reason).c_str());
      response = (*robot)->Cancel(reason);
    } else {
      return clients::FailWithStatus("converse", absl::InvalidArgumentError(
          absl::StrCat(where, ": needs one of instruct, observe, answer (a string), cancel")));
    }
    if (!response.ok()) return clients::FailWithStatus("converse", response.status());
    if (json) {
      std::printf("%s\n", clients::ToJson(*response).c_str());
    } else {
      PrintChat(*response);
    }
    std::fflush(stdout);
  }
  return 0;
}

const bool kConverseRegistered = clients::RegisterCommand("converse", &Converse);

}  // namespace
