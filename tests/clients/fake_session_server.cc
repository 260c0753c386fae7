// ttr-fake-session: the scripted FakeSessionService (tests/clients/fake_session.h)
// behind a real common::GrpcServer (health, reflection, metrics), for the
// ttr-client tests. Prints "listening on HOST:PORT"; stops on SIGTERM.
#include <cstdio>

#include "common/server_flags.h"
#include "spdlog/spdlog.h"
#include "tests/clients/fake_session.h"

int main(int argc, char** argv) {
  common::ServerOptions options = common::InitServerProcess(
      argc, argv, "fake-session", "ttr-fake-session --address=HOST:PORT");
  testing_util::FakeSessionService service;
  auto server = common::GrpcServer::Start(options, {&service}, {"ttr.v1.SessionService"});
  if (!server.ok()) {
    spdlog::critical("{}", server.status().ToString());
    return 1;
  }
  spdlog::info("fake session listening on {}", (*server)->bound_address());
  return common::ServeUntilSignal(**server);
}
