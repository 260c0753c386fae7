// One-shot ttr-client commands, JSON out (protobuf JSON, one line) for scripting:
//   resolve --robot_id R (--instruction T [--scene F] | --observe --scene F |
//           --answer T | --cancel | --request JSON) [--turn N] [--annotate out.png]
//   parse "bring me the red cup"            LanguageService/ParseInstruction
//   ground JSON|@file                       GroundingService/Ground (GroundRequest JSON)
//   call SERVICE/METHOD [JSON|@file]        any unary method, through reflection
#include <cstdio>
#include <string>

#include "absl/flags/flag.h"
#include "clients/annotate.h"
#include "clients/commands.h"
#include "clients/grpc_tools.h"
#include "clients/robot_client.h"
#include "clients/scene_io.h"
#include "common/grpc_status.h"
#include "ttr/v1/grounding.grpc.pb.h"
#include "ttr/v1/language.grpc.pb.h"

ABSL_FLAG(std::string, instruction, "", "resolve: send an Instruct turn with this text");
ABSL_FLAG(bool, observe, false, "resolve: send an Observe turn with --scene");
ABSL_FLAG(std::string, answer, "", "resolve: send an Answer turn with this text");
ABSL_FLAG(bool, cancel, false, "resolve: send a Cancel turn");
ABSL_FLAG(std::string, request, "", "resolve: a whole ResolveRequest as JSON or @file");
ABSL_FLAG(int64_t, turn, -1, "resolve: turn number to send; -1 = ask GetSession (0 if none)");

namespace {

int Resolve(const std::vector<char*>&) {
  ttr::v1::ResolveRequest request;
  ttr::v1::Scene scene;
  const std::string scene_path = absl::GetFlag(FLAGS_scene);
  if (!scene_path.empty()) {
    absl::StatusOr<ttr::v1::Scene> loaded = clients::LoadSceneFile(scene_path);
    if (!loaded.ok()) return clients::FailWithStatus("resolve", loaded.status());
    scene = *std::move(loaded);
  }
  const int kinds = !absl::GetFlag(FLAGS_instruction).empty() + absl::GetFlag(FLAGS_observe) +
                    !absl::GetFlag(FLAGS_answer).empty() + absl::GetFlag(FLAGS_cancel) +
                    !absl::GetFlag(FLAGS_request).empty();
  if (kinds != 1) {
    std::fprintf(stderr, "resolve: give exactly one of --instruction, --observe, --answer, "
                         "--cancel, --request\n");
    return 2;
  }
  if (!absl::GetFlag(FLAGS_request).empty()) {
    if (absl::Status s = clients::FromJsonArgument(absl::GetFlag(FLAGS_request), &request); !s.ok()) {
      return clients::FailWithStatus("resolve", s);
    }
    if (request.has_robot_id()) absl::SetFlag(&FLAGS_robot_id, request.robot_id());
  } else if (!absl::GetFlag(FLAGS_instruction).empty()) {
    request.mutable_instruct()->set_instruction(absl::GetFlag(FLAGS_instruction));
    if (!scene_path.empty()) *request.mutable_instruct()->mutable_scene() = scene;
  } else if (absl::GetFlag(FLAGS_observe)) {
    if (scene_path.empty()) {
      std::fprintf(stderr, "resolve --observe: needs --scene\n");
      return 2;
    }
    *request.mutable_observe()->mutable_scene() = scene;
  } else if (!absl::GetFlag(FLAGS_answer).empty()) {
    request.mutable_answer()->set_text(absl::GetFlag(FLAGS_answer));
  } else {
    request.mutable_cancel();
  }
  clients::RobotClientOptions options;
  options.deadline = absl::GetFlag(FLAGS_deadline);
  auto robot = clients::RobotClient::Create(absl::GetFlag(FLAGS_robot_id),
                                            clients::ChannelFromFlagsOrExit(), options);
  if (!robot.ok()) return clients::FailWithStatus("resolve", robot.status());
  int64_t turn = absl::GetFlag(FLAGS_turn);
  if (turn < 0 && request.has_turn()) turn = request.turn();
  if (turn < 0) {
    absl::StatusOr<ttr::v1::SessionInfo> info = (*robot)->GetSession();
    if (info.ok()) turn = info->turn();
    else if (info.status().code() == absl::StatusCode::kNotFound) turn = 0;
    else return clients::FailWithStatus("resolve", info.status());
  }
  (*robot)->SetTurn(turn);
  absl::StatusOr<ttr::v1::ResolveResponse> response = (*robot)->Send(request);
  if (!response.ok()) return clients::FailWithStatus("resolve", response.status());
  std::printf("%s\n", clients::ToJson(*response).c_str());
  if (!absl::GetFlag(FLAGS_annotate).empty()) {
    if (absl::Status s = clients::WriteAnnotation(scene, *response, absl::GetFlag(FLAGS_annotate));
        !s.ok()) {
      return clients::FailWithStatus("resolve", s);
    }
    std::fprintf(stderr, "annotated scene written to %s\n", absl::GetFlag(FLAGS_annotate).c_str());
  }
  return 0;
}

int Parse(const std::vector<char*>& args) {
  if (args.size() != 3) {
    std::fprintf(stderr, "usage: ttr-client parse \"bring me the red cup\"\n");
    return 2;
  }
  auto stub = ttr::v1::LanguageService::NewStub(clients::ChannelFromFlagsOrExit());
  grpc::ClientContext context;
  context.set_deadline(absl::ToChronoTime(absl::Now() + absl::GetFlag(FLAGS_deadline)));
  ttr::v1::ParseInstructionRequest request;
  request.set_text(args[2]);
  ttr::v1::ParseInstructionResponse response;
  grpc::Status status = stub->ParseInstruction(&context, request, &response);
  if (!status.ok()) return clients::FailWithStatus("resolve", common::FromGrpcStatus(status));
  std::printf("%s\n", clients::ToJson(response).c_str());
  return 0;
}

int Ground(const std::vector<char*>& args) {
  if (args.size() != 3) {
    std::fprintf(stderr, "usage: ttr-client ground '<GroundRequest JSON>'|@request.json\n");
    return 2;
  }
  ttr::v1::GroundRequest request;
  if (absl::Status s = clients::FromJsonArgument(args[2], &request); !s.ok()) return clients::FailWithStatus("resolve", s);
  auto stub = ttr::v1::GroundingService::NewStub(clients::ChannelFromFlagsOrExit());
  grpc::ClientContext context;
  context.set_deadline(absl::ToChronoTime(absl::Now() + absl::GetFlag(FLAGS_deadline)));
  ttr::v1::GroundResponse response;
  grpc::Status status = stub->Ground(&context, request, &response);
  if (!status.ok()) return clients::FailWithStatus("resolve", common::FromGrpcStatus(status));
  std::printf("%s\n", clients::ToJson(response).c_str());
  return 0;
}

int Call(const std::vector<char*>& args) {
  if (args.size() != 3 && args.size() != 4) {
    std::fprintf(stderr, "usage: ttr-client call SERVICE/METHOD ['<JSON>'|@file]\n");
    return 2;
  }
  std::string json = args.size() == 4 ? args[3] : "{}";
  if (!json.empty() && json[0] == '@') {
    absl::StatusOr<std::string> bytes = clients::ReadFileBytes(json.substr(1));
    if (!bytes.ok()) return clients::FailWithStatus("resolve", bytes.status());
    json = *bytes;
  }
  auto channel = clients::ChannelFromFlagsOrExit();
  absl::StatusOr<std::string> response =
      clients::CallByReflection(*channel, args[2], json, absl::GetFlag(FLAGS_deadline));
  if (!response.ok()) return clients::FailWithStatus("resolve", response.status());
  std::printf("%s\n", response->c_str());
  return 0;
}

const bool kResolve = clients::RegisterCommand("resolve", &Resolve);
const bool kParse = clients::RegisterCommand("parse", &Parse);
const bool kGround = clients::RegisterCommand("ground", &Ground);
const bool kCall = clients::RegisterCommand("call", &Call);

}  // namespace
