// ttr-language: the language service as its own process.
#include "common/server_flags.h"
#include "services/language/language_service.h"
#include "spdlog/spdlog.h"

int main(int argc, char** argv) {
  common::ServerOptions options = common::InitServerProcess(
      argc, argv, "language", "ttr-language --address=HOST:PORT: tokens, CRFs, embeddings");
  language::LanguageServiceImpl service;
  auto server = common::GrpcServer::Start(options, {&service}, {"ttr.v1.LanguageService"});
  if (!server.ok()) {
    spdlog::critical("{}", server.status().ToString());
    return 1;
  }
  spdlog::info("ttr.v1.LanguageService listening on {}", (*server)->bound_address());
  return common::ServeUntilSignal(**server);
}
