// Shared gRPC server start-up for every service binary and ttr-stack: callback
// services, health checking with a status per service name, reflection, message
// size limits, in-process channels, and graceful shutdown on SIGTERM/SIGINT.
//
//   auto server = common::GrpcServer::Start(options, {&service}, {"ttr.v1.X"});
//   if (!server.ok()) ...
//   return common::ServeUntilSignal(**server);
#ifndef TTR_COMMON_SERVER_H_
#define TTR_COMMON_SERVER_H_

#include <memory>
#include <string>
#include <vector>

#include <grpcpp/grpcpp.h>

#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "common/metrics.h"

namespace common {

struct ServerOptions {
  // HOST:PORT to listen on; port 0 lets the OS pick (see GrpcServer::port()).
  std::string address = "127.0.0.1:50051";
  // Largest request or response message, bytes. Default 16 MiB.
  int max_message_bytes = 16 << 20;
  // Largest message between the services: the session sends whole scenes with
  // their annotations (a 10,000-region scene's GroundRequest is ~50 MB). A server
  // hosting an internal service (any health name but ttr.v1.SessionService) and
  // its in-process channel accept max(max_message_bytes, this). Default 128 MiB.
  int internal_max_message_bytes = 128 << 20;
  // How long in-flight calls may run after SIGTERM before being cancelled.
  absl::Duration shutdown_deadline = absl::Seconds(5);
  // Report SERVING as soon as the server starts. ttr-stack sets false, wires its
  // in-process channels, then calls SetServing(true).
  bool serving_at_start = true;
  // HOST:PORT of a Prometheus text endpoint (common/metrics.h); "" = none (default).
  std::string metrics_address;
  // Registry of the per-RPC metrics and of what /metrics serves (not owned; must
  // outlive the server). nullptr (default): the server keeps a registry of its own.
  MetricRegistry* metrics_registry = nullptr;
  // PEM files of the server certificate chain and key; both empty (default) = plaintext.
  std::string tls_cert_file;
  std::string tls_key_file;
  // File of accepted bearer tokens, one "TOKEN NAME [SCOPE ...]" per line ('#'
  // comments; common/authorization.h). Non-empty requires TLS; every RPC then needs
  // "authorization: Bearer TOKEN" or fails with UNAUTHENTICATED. Its operator tokens
  // also open the console. Default "" = no token check.
  std::string auth_tokens_file;
};

// A started server. Thread-safe.
class GrpcServer {
 public:
  // Registers `services` (not owned; must outlive the server), enables health
  // checking with SERVING for each name in `health_names` and for "", turns on
  // reflection, per-RPC metrics (and the metrics endpoint, TLS and token checks when
  // the options ask) and starts listening. Fails with UNAVAILABLE when the address
  // cannot be bound, INVALID_ARGUMENT for unreadable TLS or token files.
  static absl::StatusOr<std::unique_ptr<GrpcServer>> Start(
      const ServerOptions& options, const std::vector<grpc::Service*>& services,
      const std::vector<std::string>& health_names);

  ~GrpcServer();

  int port() const { return port_; }
  // Port of the metrics endpoint, 0 when --metrics_address is off.
  int metrics_port() const;
  // The metrics endpoint, to serve more pages next to /metrics; nullptr when
  // --metrics_address is off.
  MetricsEndpoint* metrics_endpoint() const { return metrics_.get(); }
  // "host:port" with the port actually bound.
  std::string bound_address() const;
  // A channel to this server that skips the network stack (internal message limit).
  std::shared_ptr<grpc::Channel> InProcessChannel() const;
  // Marks every health name NOT_SERVING, then shuts down with the options' deadline.
  void Shutdown();
  void Wait();
  // Sets every health name (and "") SERVING or NOT_SERVING.
  void SetServing(bool serving);
  // Sets one health name SERVING or NOT_SERVING.
  void SetServing(const std::string& name, bool serving);

 private:
  GrpcServer(ServerOptions options, std::unique_ptr<grpc::Server> server, int port,
             std::vector<std::string> health_names);

  ServerOptions options_;
  std::unique_ptr<MetricRegistry> own_registry_;  // When the options name none.
  int message_limit_;  // The server's own send and receive limit.
  std::unique_ptr<grpc::Server> server_;
  int port_;
  std::vector<std::string> health_names_;
  std::unique_ptr<MetricsEndpoint> metrics_;
};

// Blocks until SIGTERM or SIGINT, then shuts `server` down gracefully. Returns
// the process exit code (0).
int ServeUntilSignal(GrpcServer& server);

// Installs the SIGTERM/SIGINT handlers used by ServeUntilSignal. Call it early in
// main (before threads start) so no signal is missed; calling it twice is harmless.
void InstallShutdownSignalHandlers();

}  // namespace common

#endif  // TTR_COMMON_SERVER_H_
