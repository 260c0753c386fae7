// The operator console: a few HTML/JS pages and JSON endpoints, served next to
// /metrics (common::MetricsEndpoint), that show the live sessions and one
// session's conversation, latest scene and grounding trace. It reads sessions
// through the Resolver (ListSessions, GetSession), never over gRPC. The pages are
// compiled into the binary (www/, embedded by CMake); nothing is fetched from
// outside. Thread-safe.
//
//   session::Console console(options, [&] { return service->resolver(); }, clock);
//   endpoint->Handle("/console", [&](const auto& r) { return console.Handle(r); });
//
// Routes (all GET unless noted): /console/ (the page), /console/console.js,
// /console/console.css, /console/api/sessions, /console/api/session?robot=ID,
// POST /console/login (form field "token": sets the cookie), /console/logout.
#ifndef TTR_SERVICES_SESSION_CONSOLE_CONSOLE_H_
#define TTR_SERVICES_SESSION_CONSOLE_CONSOLE_H_

#include <functional>
#include <map>
#include <string>

#include "common/authorization.h"
#include "common/clock.h"
#include "common/metrics.h"
#include "services/session/resolver.h"

namespace session {

struct ConsoleOptions {
  // The tokens file's grants (token -> grant, common::ReadTokensFile); only grants
  // with the operator scope open the console. Empty (default): no check, for
  // plaintext deployments; with TLS on, the console's factory requires an operator.
  std::map<std::string, common::Grant> grants;
  // Sessions listed at most. Default 1000.
  int max_sessions = 1000;
};

// Name of the cookie the login form sets.
inline constexpr char kConsoleCookie[] = "ttr_console";

class Console {
 public:
  // `resolver` returns the resolver to read (nullptr while the service is not
  // connected: the API answers 503). `clock` (not owned) must outlive the console.
  Console(ConsoleOptions options, std::function<Resolver*()> resolver, common::Clock* clock);

  // Answers one request under /console.
  common::HttpResponse Handle(const common::HttpRequest& request) const;

 private:
  // True when `token` is one of an operator grant.
  bool IsOperatorToken(const std::string& token) const;
  // True when there is no token check or the request carries an operator token
  // (bearer header or cookie).
  bool Authorized(const common::HttpRequest& request) const;
  common::HttpResponse Login(const common::HttpRequest& request) const;
  common::HttpResponse Sessions() const;
  common::HttpResponse Session(const std::string& robot_id) const;

  const ConsoleOptions options_;
  const std::function<Resolver*()> resolver_;
  common::Clock* const clock_;
};

}  // namespace session

#endif  // TTR_SERVICES_SESSION_CONSOLE_CONSOLE_H_
