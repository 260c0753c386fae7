// The console's flag (--console; operator tokens come from --auth_tokens_file) and
// its wiring onto a server's metrics listener. Shared by ttr-session and ttr-stack:
//
//   auto console = session::NewConsoleFromFlags(service.get(), options);  // before Start
//   ...GrpcServer::Start...
//   if (*console) session::AttachConsole(console->get(), **server);
#ifndef TTR_SERVICES_SESSION_CONSOLE_CONSOLE_FLAGS_H_
#define TTR_SERVICES_SESSION_CONSOLE_CONSOLE_FLAGS_H_

#include <memory>

#include "absl/status/statusor.h"
#include "common/server.h"
#include "services/session/console/console.h"
#include "services/session/session_service.h"

namespace session {

// The console as the flags say, reading `service`'s sessions (not owned; must
// outlive the console; not called before a request for data); nullptr when
// --console is off. With `server.auth_tokens_file` only its operator tokens open
// the console. INVALID_ARGUMENT when --console lacks --metrics_address, TLS is on
// without a tokens file, or that file is unreadable, malformed or has no operator.
absl::StatusOr<std::unique_ptr<Console>> NewConsoleFromFlags(const SessionServiceImpl* service,
                                                             const common::ServerOptions& server);

// Serves `console` (not owned; must outlive `server`) under /console on the
// server's metrics endpoint and logs its address.
void AttachConsole(const Console* console, common::GrpcServer& server);

}  // namespace session

#endif  // TTR_SERVICES_SESSION_CONSOLE_CONSOLE_FLAGS_H_
