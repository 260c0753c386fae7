#include "common/server.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>

#include "absl/strings/str_cat.h"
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
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort(options.address, grpc::InsecureServerCredentials(), &port);
  builder.SetMaxReceiveMessageSize(options.max_message_bytes);
  builder.SetMaxSendMessageSize(options.max_message_bytes);
  for (grpc::Service* service : services) builder.RegisterService(service);
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  if (server == nullptr || port == 0) {
    return absl::UnavailableError(
        absl::StrCat("--address: cannot listen on ", options.address,
                     " (in use, or not a HOST:PORT this machine has)"));
  }
  std::unique_ptr<GrpcServer> started(
      new GrpcServer(options, std::move(server), port, health_names));
  started->SetServing(options.serving_at_start);
  return started;
}

GrpcServer::GrpcServer(ServerOptions options, std::unique_ptr<grpc::Server> server, int port,
                       std::vector<std::string> health_names)
    : options_(std::move(options)),
      server_(std::move(server)),
      port_(port),
      health_names_(std::move(health_names)) {}

GrpcServer::~GrpcServer() { Shutdown(); }

std::string GrpcServer::bound_address() const {
  std::string host = options_.address.substr(0, options_.address.rfind(':'));
  return absl::StrCat(host, ":", port_);
}

std::shared_ptr<grpc::Channel> GrpcServer::InProcessChannel() const {
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(options_.max_message_bytes);
  args.SetMaxSendMessageSize(options_.max_message_bytes);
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
