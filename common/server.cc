#include "common/server.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <fstream>
#include <map>
#include <sstream>

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>

#include "absl/strings/str_cat.h"
#include "common/authorization.h"
#include "spdlog/spdlog.h"

namespace common {
namespace {

int g_signal_pipe[2] = {-1, -1};
std::atomic<int> g_signal_number{0};

void OnShutdownSignal(int signo) {
  g_signal_number.store(signo);
  char byte = 1;
  // write(2) is async-signal-safe; the result cannot be acted on here.
  [[maybe_unused]] ssize_t n = write(g_signal_pipe[1], &byte, 1);
}

absl::StatusOr<std::string> ReadWholeFile(const std::string& path, const char* flag) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::InvalidArgumentError(absl::StrCat(flag, ": cannot read '", path, "'"));
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// Accepts a call when its "authorization" metadata is "Bearer <token>" for a token
// of the file and the token's grant may call the method (common/authorization.h);
// records the grant in the auth context for the handlers.
class BearerTokenProcessor : public grpc::AuthMetadataProcessor {
 public:
  explicit BearerTokenProcessor(std::map<std::string, Grant> tokens)
      : tokens_(std::move(tokens)) {}
  bool IsBlocking() const override { return false; }
  grpc::Status Process(const InputMetadata& auth_metadata, grpc::AuthContext* context,
                       OutputMetadata* consumed_auth_metadata, OutputMetadata*) override {
    auto it = auth_metadata.find("authorization");
    if (it == auth_metadata.end()) {
      return grpc::Status(grpc::StatusCode::UNAUTHENTICATED,
                          "authorization: missing; send 'Bearer <token>'");
    }
    const std::string value(it->second.data(), it->second.size());
    const std::string kPrefix = "Bearer ";
    auto token = value.size() > kPrefix.size() && value.compare(0, kPrefix.size(), kPrefix) == 0
                     ? tokens_.find(value.substr(kPrefix.size()))
                     : tokens_.end();
    if (token == tokens_.end()) {
      return grpc::Status(grpc::StatusCode::UNAUTHENTICATED, "authorization: unknown token");
    }
    auto path = auth_metadata.find(":path");
    const std::string method =
        path == auth_metadata.end() ? "" : std::string(path->second.data(), path->second.size());
    if (!MayCallMethod(token->second, method)) {
      return grpc::Status(grpc::StatusCode::PERMISSION_DENIED,
                          absl::StrCat("client '", token->second.name, "' may not call ", method,
                                       " (an internal service: needs an operator or service token)"));
    }
    RecordGrant(token->second, context);
    consumed_auth_metadata->insert(std::make_pair(std::string("authorization"), value));
    return grpc::Status::OK;
  }

 private:
  std::map<std::string, Grant> tokens_;  // token -> grant
};

// Insecure, or TLS from the options' PEM files with an optional token check.
absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> ServerCredentialsFor(
    const ServerOptions& options) {
  if (options.tls_cert_file.empty() != options.tls_key_file.empty()) {
    return absl::InvalidArgumentError("--tls_cert and --tls_key: give both or neither");
  }
  if (options.tls_cert_file.empty()) {
    if (!options.auth_tokens_file.empty()) {
      return absl::InvalidArgumentError(
          "--auth_tokens_file: needs --tls_cert and --tls_key (tokens never travel in plaintext)");
    }
    return grpc::InsecureServerCredentials();
  }
  absl::StatusOr<std::string> cert = ReadWholeFile(options.tls_cert_file, "--tls_cert");
  if (!cert.ok()) return cert.status();
  absl::StatusOr<std::string> key = ReadWholeFile(options.tls_key_file, "--tls_key");
  if (!key.ok()) return key.status();
  grpc::SslServerCredentialsOptions ssl;
  ssl.pem_key_cert_pairs.push_back({*key, *cert});
  std::shared_ptr<grpc::ServerCredentials> credentials = grpc::SslServerCredentials(ssl);
  if (!options.auth_tokens_file.empty()) {
    absl::StatusOr<std::map<std::string, Grant>> tokens = ReadTokensFile(options.auth_tokens_file);
    if (!tokens.ok()) return tokens.status();
    credentials->SetAuthMetadataProcessor(std::make_shared<BearerTokenProcessor>(std::move(*tokens)));
  }
  return credentials;
}

// The server's message limit: internal services take the internal limit.
int MessageLimit(const ServerOptions& options, const std::vector<std::string>& health_names) {
  for (const std::string& name : health_names) {
    if (name != "ttr.v1.SessionService") {
      return std::max(options.max_message_bytes, options.internal_max_message_bytes);
    }
  }
  return options.max_message_bytes;
}

}  // namespace

void InstallShutdownSignalHandlers() {
  if (g_signal_pipe[0] >= 0) return;
  if (pipe(g_signal_pipe) != 0) {
    spdlog::critical("cannot create the shutdown signal pipe: errno {}", errno);
    return;
  }
  fcntl(g_signal_pipe[1], F_SETFL, O_NONBLOCK);
  struct sigaction action {};
  action.sa_handler = OnShutdownSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGINT, &action, nullptr);
  signal(SIGPIPE, SIG_IGN);
}

absl::StatusOr<std::unique_ptr<GrpcServer>> GrpcServer::Start(
    const ServerOptions& options, const std::vector<grpc::Service*>& services,
    const std::vector<std::string>& health_names) {
  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> credentials =
      ServerCredentialsFor(options);
  if (!credentials.ok()) return credentials.status();
  std::unique_ptr<MetricRegistry> own_registry;
  MetricRegistry* registry = options.metrics_registry;
  if (registry == nullptr) {
    own_registry = std::make_unique<MetricRegistry>();
    registry = own_registry.get();
  }
  std::unique_ptr<MetricsEndpoint> metrics;
  if (!options.metrics_address.empty()) {
    absl::StatusOr<std::unique_ptr<MetricsEndpoint>> endpoint =
        MetricsEndpoint::Start(options.metrics_address, registry);
    if (!endpoint.ok()) return endpoint.status();
    metrics = std::move(*endpoint);
  }
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort(options.address, *credentials, &port);
  std::vector<std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>> interceptors;
  interceptors.push_back(NewRpcMetricsInterceptorFactory(registry));
  builder.experimental().SetInterceptorCreators(std::move(interceptors));
  const int limit = MessageLimit(options, health_names);
  builder.SetMaxReceiveMessageSize(limit);
  builder.SetMaxSendMessageSize(limit);
  for (grpc::Service* service : services) builder.RegisterService(service);
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  if (server == nullptr || port == 0) {
    return absl::UnavailableError(
        absl::StrCat("--address: cannot listen on ", options.address,
                     " (in use, or not a HOST:PORT this machine has)"));
  }
  std::unique_ptr<GrpcServer> started(
      new GrpcServer(options, std::move(server), port, health_names));
  started->own_registry_ = std::move(own_registry);
  started->metrics_ = std::move(metrics);
  if (started->metrics_ != nullptr) {
    spdlog::info("metrics on http://{}:{}/metrics",
                 options.metrics_address.substr(0, options.metrics_address.rfind(':')),
                 started->metrics_->port());
  }
  started->SetServing(options.serving_at_start);
  return started;
}

GrpcServer::GrpcServer(ServerOptions options, std::unique_ptr<grpc::Server> server, int port,
                       std::vector<std::string> health_names)
    : options_(std::move(options)),
      message_limit_(MessageLimit(options_, health_names)),
      server_(std::move(server)),
      port_(port),
      health_names_(std::move(health_names)) {}

GrpcServer::~GrpcServer() { Shutdown(); }

int GrpcServer::metrics_port() const { return metrics_ == nullptr ? 0 : metrics_->port(); }

std::string GrpcServer::bound_address() const {
  std::string host = options_.address.substr(0, options_.address.rfind(':'));
  return absl::StrCat(host, ":", port_);
}

std::shared_ptr<grpc::Channel> GrpcServer::InProcessChannel() const {
  grpc::ChannelArguments args;
  const int limit = std::max(message_limit_, options_.internal_max_message_bytes);
  args.SetMaxReceiveMessageSize(limit);
  args.SetMaxSendMessageSize(limit);
  return server_->InProcessChannel(args);
}

void GrpcServer::Shutdown() {
  if (server_ == nullptr) return;
  grpc::HealthCheckServiceInterface* health = server_->GetHealthCheckService();
  if (health != nullptr) health->Shutdown();  // Every name NOT_SERVING.
  server_->Shutdown(absl::ToChronoTime(absl::Now() + options_.shutdown_deadline));
  server_->Wait();
  server_.reset();
}

void GrpcServer::SetServing(bool serving) {
  if (server_ == nullptr) return;
  grpc::HealthCheckServiceInterface* health = server_->GetHealthCheckService();
  for (const std::string& name : health_names_) health->SetServingStatus(name, serving);
  health->SetServingStatus("", serving);
}

void GrpcServer::SetServing(const std::string& name, bool serving) {
  if (server_ != nullptr) server_->GetHealthCheckService()->SetServingStatus(name, serving);
}

void GrpcServer::Wait() {
  if (server_ != nullptr) server_->Wait();
}

int ServeUntilSignal(GrpcServer& server) {
  InstallShutdownSignalHandlers();
  char byte;
  while (read(g_signal_pipe[0], &byte, 1) < 0 && errno == EINTR) {
  }
  spdlog::info("signal {} received; shutting down (in-flight calls get their deadline)",
               g_signal_number.load());
  server.Shutdown();
  spdlog::info("stopped cleanly");
  return 0;
}

}  // namespace common
