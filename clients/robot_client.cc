#include "clients/robot_client.h"

#include <algorithm>
#include <functional>

#include "absl/strings/str_cat.h"
#include "common/grpc_status.h"

namespace clients {
namespace {

bool IsValidRobotId(const std::string& id) {
  if (id.empty() || id.size() > 64) return false;
  return std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '_' || c == '.' || c == '-';
  });
}

}  // namespace

absl::StatusOr<std::shared_ptr<grpc::Channel>> NewChannel(const ChannelOptions& options) {
  if (options.address.empty()) return absl::InvalidArgumentError("address: empty");
  if (!options.token.empty() && !options.tls) {
    return absl::InvalidArgumentError("token: needs TLS (--tls); tokens never travel in plaintext");
  }
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(options.max_message_bytes);
  args.SetMaxSendMessageSize(options.max_message_bytes);
  if (options.round_robin) args.SetLoadBalancingPolicyName("round_robin");
  if (!options.tls_server_name.empty()) {
    args.SetSslTargetNameOverride(options.tls_server_name);
  }
  std::shared_ptr<grpc::ChannelCredentials> credentials = grpc::InsecureChannelCredentials();
  if (options.tls) {
    grpc::SslCredentialsOptions ssl;
    ssl.pem_root_certs = options.tls_root_certs_pem;
    credentials = grpc::SslCredentials(ssl);
    if (!options.token.empty()) {
      credentials = grpc::CompositeChannelCredentials(
          credentials, grpc::AccessTokenCredentials(options.token));
    }
  }
  return grpc::CreateCustomChannel(options.address, credentials, args);
}

absl::StatusOr<std::unique_ptr<RobotClient>> RobotClient::Create(
    const std::string& robot_id, std::shared_ptr<grpc::Channel> channel,
    const RobotClientOptions& options) {
  if (!IsValidRobotId(robot_id)) {
    return absl::InvalidArgumentError(
        absl::StrCat("robot_id: '", robot_id, "' is not [A-Za-z0-9_.-]{1,64}"));
  }
  if (channel == nullptr) return absl::InvalidArgumentError("channel: null");
  if (options.max_attempts < 1 || options.max_attempts > 20) {
    return absl::InvalidArgumentError("max_attempts: must be in [1, 20]");
  }
  if (options.deadline <= absl::ZeroDuration()) {
    return absl::InvalidArgumentError("deadline: must be positive");
  }
  if (options.initial_backoff < absl::ZeroDuration() ||
      options.max_backoff < options.initial_backoff) {
    return absl::InvalidArgumentError("backoff: need 0 <= initial_backoff <= max_backoff");
  }
  return std::unique_ptr<RobotClient>(new RobotClient(robot_id, std::move(channel), options));
}

RobotClient::RobotClient(std::string robot_id, std::shared_ptr<grpc::Channel> channel,
                         RobotClientOptions options)
    : robot_id_(std::move(robot_id)),
      stub_(ttr::v1::SessionService::NewStub(channel)),
      options_(std::move(options)),
      jitter_state_(std::hash<std::string>()(robot_id_) | 1) {}

absl::StatusOr<ttr::v1::ResolveResponse> RobotClient::Instruct(const std::string& instruction,
                                                               const ttr::v1::Scene* scene) {
  ttr::v1::ResolveRequest request;
  request.mutable_instruct()->set_instruction(instruction);
  if (scene != nullptr) *request.mutable_instruct()->mutable_scene() = *scene;
  return Send(std::move(request));
}

absl::StatusOr<ttr::v1::ResolveResponse> RobotClient::Observe(const ttr::v1::Scene& scene) {
  ttr::v1::ResolveRequest request;
  *request.mutable_observe()->mutable_scene() = scene;
  return Send(std::move(request));
}

absl::StatusOr<ttr::v1::ResolveResponse> RobotClient::Answer(const std::string& text) {
  ttr::v1::ResolveRequest request;
  request.mutable_answer()->set_text(text);
  return Send(std::move(request));
}

absl::StatusOr<ttr::v1::ResolveResponse> RobotClient::Cancel(const std::string& reason) {
  ttr::v1::ResolveRequest request;
  if (!reason.empty()) request.mutable_cancel()->set_reason(reason);
  else request.mutable_cancel();
  return Send(std::move(request));
}

absl::StatusOr<ttr::v1::ResolveResponse> RobotClient::Send(ttr::v1::ResolveRequest request) {
  request.set_robot_id(robot_id_);
  request.set_turn(turn_);
  absl::Duration backoff = options_.initial_backoff;
  grpc::Status status;
  for (int attempt = 1; attempt <= options_.max_attempts; ++attempt) {
    last_attempts_ = attempt;
    grpc::ClientContext context;
    context.set_deadline(absl::ToChronoTime(absl::Now() + options_.deadline));
    ttr::v1::ResolveResponse response;
    status = stub_->Resolve(&context, request, &response);
    if (status.ok()) {
      turn_ = response.turn();
      session_id_ = response.session_id();
      return response;
    }
    if (status.error_code() != grpc::StatusCode::UNAVAILABLE || attempt == options_.max_attempts) {
      break;
    }
    // xorshift jitter in [0.8, 1.2): robots that lost the server together spread out.
    jitter_state_ ^= jitter_state_ << 13;
    jitter_state_ ^= jitter_state_ >> 7;
    jitter_state_ ^= jitter_state_ << 17;
    const double jitter = 0.8 + 0.4 * static_cast<double>(jitter_state_ % 1000) / 1000.0;
    options_.sleep(backoff * jitter);
    backoff = std::min(backoff * 2, options_.max_backoff);
  }
  return common::FromGrpcStatus(status);
}

absl::StatusOr<ttr::v1::SessionInfo> RobotClient::GetSession() {
  grpc::ClientContext context;
  context.set_deadline(absl::ToChronoTime(absl::Now() + options_.deadline));
  ttr::v1::GetSessionRequest request;
  request.set_robot_id(robot_id_);
  ttr::v1::SessionInfo info;
  grpc::Status status = stub_->GetSession(&context, request, &info);
  if (!status.ok()) return common::FromGrpcStatus(status);
  return info;
}

absl::StatusOr<bool> RobotClient::EndSession() {
  grpc::ClientContext context;
  context.set_deadline(absl::ToChronoTime(absl::Now() + options_.deadline));
  ttr::v1::EndSessionRequest request;
  request.set_robot_id(robot_id_);
  ttr::v1::EndSessionResponse response;
  grpc::Status status = stub_->EndSession(&context, request, &response);
  if (!status.ok()) return common::FromGrpcStatus(status);
  Reset();
  return response.existed();
}

void RobotClient::Reset() {
  turn_ = 0;
  session_id_.clear();
}

}  // namespace clients
