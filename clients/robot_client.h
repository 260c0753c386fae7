// The robot-side client of ttr.v1.SessionService: one object per robot holds the
// conversation (session id, the turn number to send next) and sends Instruct /
// Observe / Answer / Cancel turns with a deadline, retrying a turn on UNAVAILABLE
// with exponential backoff (safe: the server returns the stored response to an
// identical retried turn). TLS and a per-robot bearer token when configured.
//
//   clients::RobotClientOptions options;
//   options.address = "session.ttr:50051";
//   auto robot = clients::RobotClient::Create("robot-7", options);
//   absl::StatusOr<ttr::v1::ResolveResponse> r = (*robot)->Instruct("bring me the red cup");
//   if (r->has_question()) r = (*robot)->Answer("the left one");
//
// A RobotClient is NOT thread-safe (a robot has one conversation at a time);
// the channel underneath may be shared by many clients.
#ifndef TTR_CLIENTS_ROBOT_CLIENT_H_
#define TTR_CLIENTS_ROBOT_CLIENT_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <grpcpp/grpcpp.h>

#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "ttr/v1/session.grpc.pb.h"

namespace clients {

// How to reach a server: address, transport security and credentials.
struct ChannelOptions {
  // HOST:PORT of the server. Default "127.0.0.1:50051".
  std::string address = "127.0.0.1:50051";
  // Use TLS. Default false (plaintext, for loopback and private networks).
  bool tls = false;
  // PEM root certificates to trust; "" = the system roots. Only with tls.
  std::string tls_root_certs_pem;
  // Override of the name checked against the server certificate; "" = the host.
  std::string tls_server_name;
  // Bearer token sent as "authorization: Bearer <token>" on every call; "" = none.
  // Needs tls (gRPC refuses call credentials on plaintext channels).
  std::string token;
  // Client-side round_robin over every address the name resolves to (Kubernetes
  // headless services). Default false (pick_first).
  bool round_robin = false;
  // Largest message either way, bytes. Default 64 MiB.
  int max_message_bytes = 64 << 20;
};

// A channel for `options`. Fails with INVALID_ARGUMENT when a token is given
// without TLS.
absl::StatusOr<std::shared_ptr<grpc::Channel>> NewChannel(const ChannelOptions& options);

// Per-call behaviour of a RobotClient.
struct RobotClientOptions {
  // Deadline of each attempt. Default 10 s.
  absl::Duration deadline = absl::Seconds(10);
  // Attempts per turn, including the first; only UNAVAILABLE is retried. Default 4.
  int max_attempts = 4;
  // Backoff before the second attempt; doubles each retry up to max_backoff, with
  // +-20% jitter. Defaults 50 ms and 2 s.
  absl::Duration initial_backoff = absl::Milliseconds(50);
  absl::Duration max_backoff = absl::Seconds(2);
  // Sleeps between attempts; replaceable so tests need no real waiting.
  std::function<void(absl::Duration)> sleep = [](absl::Duration d) { absl::SleepFor(d); };
};

class RobotClient {
 public:
  // A client for `robot_id` ([A-Za-z0-9_.-]{1,64}, checked here too) over
  // `channel`. Fails with INVALID_ARGUMENT on a bad id or options.
  static absl::StatusOr<std::unique_ptr<RobotClient>> Create(
      const std::string& robot_id, std::shared_ptr<grpc::Channel> channel,
      const RobotClientOptions& options = {});

  // The four turns. Each returns the server's response (and remembers its turn
  // number and session id) or the final RPC error after retries.
  absl::StatusOr<ttr::v1::ResolveResponse> Instruct(const std::string& instruction,
                                                    const ttr::v1::Scene* scene = nullptr);
  absl::StatusOr<ttr::v1::ResolveResponse> Observe(const ttr::v1::Scene& scene);
  absl::StatusOr<ttr::v1::ResolveResponse> Answer(const std::string& text);
  absl::StatusOr<ttr::v1::ResolveResponse> Cancel(const std::string& reason = "");

  // Sends an arbitrary prepared turn; robot_id and turn are filled in here.
  absl::StatusOr<ttr::v1::ResolveResponse> Send(ttr::v1::ResolveRequest request);

  // GetSession / EndSession for this robot (single attempt each, with the deadline).
  absl::StatusOr<ttr::v1::SessionInfo> GetSession();
  absl::StatusOr<bool> EndSession();

  const std::string& robot_id() const { return robot_id_; }
  // Turn number of the last response seen (0 before the first).
  int64_t turn() const { return turn_; }
  const std::string& session_id() const { return session_id_; }
  // Attempts made by the last Send (1 = no retry).
  int last_attempts() const { return last_attempts_; }
  // Continues a conversation whose last seen turn is `turn` (e.g. from GetSession).
  void SetTurn(int64_t turn) { turn_ = turn; }
  // Forgets the turn number (e.g. after EndSession) so the next turn starts at 0.
  void Reset();

 private:
  RobotClient(std::string robot_id, std::shared_ptr<grpc::Channel> channel,
              RobotClientOptions options);

  std::string robot_id_;
  std::unique_ptr<ttr::v1::SessionService::Stub> stub_;
  RobotClientOptions options_;
  int64_t turn_ = 0;
  std::string session_id_;
  int last_attempts_ = 0;
  uint64_t jitter_state_;
};

}  // namespace clients

#endif  // TTR_CLIENTS_ROBOT_CLIENT_H_
