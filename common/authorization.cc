#include "common/authorization.h"

#include <fstream>
#include <sstream>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"

namespace common {
namespace {

absl::Status BadLine(int line, absl::string_view why) {
  return absl::InvalidArgumentError(absl::StrCat("--auth_tokens_file: line ", line, ": ", why));
}

}  // namespace

absl::StatusOr<std::map<std::string, Grant>> ParseTokensFile(absl::string_view text) {
  std::map<std::string, Grant> tokens;
  std::istringstream lines{std::string(text)};
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    std::istringstream words(line.substr(0, line.find('#')));
    std::string token;
    if (!(words >> token)) continue;
    Grant grant;
    if (!(words >> grant.name)) {
      return BadLine(number, "a token needs a NAME (and optional scopes: robots=ID[,ID...], "
                             "robots=*, operator, service)");
    }
    bool scoped = false;
    for (std::string scope; words >> scope;) {
      scoped = true;
      if (scope == "operator") {
        grant.operator_scope = true;
      } else if (scope == "service") {
        grant.service_scope = true;
      } else if (absl::StartsWith(scope, "robots=")) {
        for (absl::string_view id : absl::StrSplit(scope.substr(7), ',')) {
          if (id.empty()) return BadLine(number, absl::StrCat("'", scope, "' has an empty robot id"));
          if (id == "*") {
            grant.all_robots = true;
          } else {
            grant.robots.emplace_back(id);
          }
        }
      } else {
        return BadLine(number, absl::StrCat("unknown scope '", scope,
                                            "' (robots=ID[,ID...], robots=*, operator, service)"));
      }
    }
    if (!scoped) grant.robots.push_back(grant.name);  // The name is the robot id.
    tokens[token] = std::move(grant);
  }
  if (tokens.empty()) return absl::InvalidArgumentError("--auth_tokens_file: has no token");
  return tokens;
}

absl::StatusOr<std::map<std::string, Grant>> ReadTokensFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return absl::InvalidArgumentError(absl::StrCat("--auth_tokens_file: cannot read '", path, "'"));
  }
  std::stringstream text;
  text << in.rdbuf();
  absl::StatusOr<std::map<std::string, Grant>> tokens = ParseTokensFile(text.str());
  if (!tokens.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(tokens.status().message(), " ('", path, "')"));
  }
  return tokens;
}

void RecordGrant(const Grant& grant, grpc::AuthContext* context) {
  context->AddProperty(kClientProperty, grant.name);
  if (grant.operator_scope) context->AddProperty(kScopeProperty, "operator");
  if (grant.service_scope) context->AddProperty(kScopeProperty, "service");
  if (grant.all_robots) context->AddProperty(kScopeProperty, "robot:*");
  for (const std::string& robot : grant.robots) {
    context->AddProperty(kScopeProperty, absl::StrCat("robot:", robot));
  }
}

Caller CallerOf(const grpc::ServerContextBase& context) {
  Caller caller;
  std::shared_ptr<const grpc::AuthContext> auth = context.auth_context();
  if (auth == nullptr) return caller;
  std::vector<grpc::string_ref> names = auth->FindPropertyValues(kClientProperty);
  if (names.empty()) return caller;
  caller.checked = true;
  caller.grant.name.assign(names[0].data(), names[0].size());
  for (const grpc::string_ref& value : auth->FindPropertyValues(kScopeProperty)) {
    const absl::string_view scope(value.data(), value.size());
    if (scope == "operator") {
      caller.grant.operator_scope = true;
    } else if (scope == "service") {
      caller.grant.service_scope = true;
    } else if (scope == "robot:*") {
      caller.grant.all_robots = true;
    } else if (absl::StartsWith(scope, "robot:")) {
      caller.grant.robots.emplace_back(scope.substr(6));
    }
  }
  return caller;
}

bool MayActFor(const Caller& caller, absl::string_view robot_id) {
  if (!caller.checked) return true;
  const Grant& g = caller.grant;
  if (g.operator_scope || g.service_scope || g.all_robots) return true;
  for (const std::string& robot : g.robots) {
    if (robot == robot_id) return true;
  }
  return false;
}

absl::Status AuthorizeRobot(const Caller& caller, absl::string_view robot_id) {
  if (MayActFor(caller, robot_id)) return absl::OkStatus();
  return absl::PermissionDeniedError(absl::StrCat("robot_id: client '", caller.grant.name,
                                                  "' may not act for robot '", robot_id, "'"));
}

bool MayListAll(const Caller& caller) {
  return !caller.checked || caller.grant.operator_scope || caller.grant.service_scope ||
         caller.grant.all_robots;
}

bool IsPublicMethod(absl::string_view method) {
  return absl::StartsWith(method, "/ttr.v1.SessionService/") ||
         absl::StartsWith(method, "/grpc.health.v1.Health/") ||
         absl::StartsWith(method, "/grpc.reflection.");
}

bool MayCallMethod(const Grant& grant, absl::string_view method) {
  return grant.operator_scope || grant.service_scope || IsPublicMethod(method);
}

}  // namespace common
