// Who may call what when bearer tokens are on (--auth_tokens_file, common/server.h);
// the operator console (services/session/console/) opens for `operator` tokens only.
//
// A tokens file line is `TOKEN NAME [SCOPE ...]`, '#' starts a comment:
//   robots=ID[,ID...]  the token may touch only these robots' sessions
//   robots=*           any robot's session, and list them all (a fleet gateway)
//   operator           list, read and end any session; call the internal services
//   service            the session service's own token for the internal services
// A line with no scope means `robots=NAME`: the client's name is its robot id.
//
// The token check records the grant in the call's auth context; handlers read it
// back with CallerOf(). Calls without a grant (token checks off, or ttr-stack's
// in-process channel, which never carries a token) may do everything.
// The internal services (Captioning, Language, Grounding, Dialogue) accept only
// `operator` and `service` grants: the token check itself refuses other callers
// with PERMISSION_DENIED before any handler runs. Thread-safe (plain values).
//
//   const common::Caller caller = common::CallerOf(*context);
//   if (absl::Status s = common::AuthorizeRobot(caller, request->robot_id()); !s.ok()) ...
#ifndef TTR_COMMON_AUTHORIZATION_H_
#define TTR_COMMON_AUTHORIZATION_H_

#include <map>
#include <string>
#include <vector>

#include <grpcpp/grpcpp.h>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace common {

// What one token may do.
struct Grant {
  std::string name;                 // The client's name (logs, messages).
  std::vector<std::string> robots;  // Robot ids it may act for.
  bool all_robots = false;          // robots=*.
  bool operator_scope = false;      // operator.
  bool service_scope = false;       // service.
};

// Parses a tokens file (format above). INVALID_ARGUMENT naming the line for a
// token without a name, an unknown scope or an empty robot id; also when no token.
absl::StatusOr<std::map<std::string, Grant>> ParseTokensFile(absl::string_view text);

// Reads and parses the tokens file at `path` (--auth_tokens_file; the server's token
// check and the console's operator tokens both read it). INVALID_ARGUMENT when it
// cannot be read, or as ParseTokensFile with the path appended.
absl::StatusOr<std::map<std::string, Grant>> ReadTokensFile(const std::string& path);

// The caller of a call, as the token check recorded it.
struct Caller {
  bool checked = false;  // False: no token check on this call; everything is allowed.
  Grant grant;
};

// Auth context property names written by the token check.
inline constexpr char kClientProperty[] = "ttr-client";
inline constexpr char kScopeProperty[] = "ttr-scope";  // "operator", "service", "robot:ID", "robot:*"

// Writes `grant` into `context` (the token check does this).
void RecordGrant(const Grant& grant, grpc::AuthContext* context);

// Reads the grant back (Caller::checked false when none was recorded).
Caller CallerOf(const grpc::ServerContextBase& context);

// True when the caller may act for `robot_id`.
bool MayActFor(const Caller& caller, absl::string_view robot_id);

// OK, or PERMISSION_DENIED "client 'NAME' may not act for robot 'ID'" (never says
// whether that robot has a session).
absl::Status AuthorizeRobot(const Caller& caller, absl::string_view robot_id);

// True when the caller may list every session (no check, operator, service, robots=*).
bool MayListAll(const Caller& caller);

// True when `method` ("/pkg.Service/Method") is one the robots call: the session
// service, health checking and reflection. Everything else is internal.
bool IsPublicMethod(absl::string_view method);

// True when `grant` may call `method` at all (robots: public methods only).
bool MayCallMethod(const Grant& grant, absl::string_view method);

}  // namespace common

#endif  // TTR_COMMON_AUTHORIZATION_H_
