#include "services/session/console/console.h"

#include <algorithm>
#include <utility>

#include <google/protobuf/util/json_util.h>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "services/session/console/console_assets.h"

namespace session {
namespace {

common::HttpResponse Text(int status, std::string content_type, std::string body) {
  common::HttpResponse response;
  response.status = status;
  response.content_type = std::move(content_type);
  response.body = std::move(body);
  return response;
}

common::HttpResponse Json(int status, std::string body) {
  return Text(status, "application/json", std::move(body));
}

common::HttpResponse JsonError(int status, absl::string_view message) {
  return Json(status, absl::StrCat("{\"error\":\"",
                                   absl::StrReplaceAll(message, {{"\\", "\\\\"}, {"\"", "\\\""}}),
                                   "\"}"));
}

int HttpStatusOf(const absl::Status& status) {
  switch (status.code()) {
    case absl::StatusCode::kNotFound: return 404;
    case absl::StatusCode::kInvalidArgument: return 400;
    default: return 503;
  }
}

std::string ToJson(const google::protobuf::Message& message) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  std::string json;
  (void)google::protobuf::util::MessageToJsonString(message, &json, options);
  return json;
}

int HexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// %XX and '+' decoding of one form or query value.
std::string UrlDecode(absl::string_view in) {
  std::string out;
  for (size_t i = 0; i < in.size(); ++i) {
    if (in[i] == '+') {
      out += ' ';
    } else if (in[i] == '%' && i + 2 < in.size() && HexDigit(in[i + 1]) >= 0 &&
               HexDigit(in[i + 2]) >= 0) {
      out += static_cast<char>(HexDigit(in[i + 1]) * 16 + HexDigit(in[i + 2]));
      i += 2;
    } else {
      out += in[i];
    }
  }
  return out;
}

// The value of `key` in "a=1&b=2" (decoded), "" when absent.
std::string FormValue(absl::string_view form, absl::string_view key) {
  for (absl::string_view pair : absl::StrSplit(form, '&')) {
    std::pair<absl::string_view, absl::string_view> kv = absl::StrSplit(pair, absl::MaxSplits('=', 1));
    if (kv.first == key) return UrlDecode(kv.second);
  }
  return "";
}

// The value of cookie `name` in a Cookie header, "" when absent.
std::string CookieValue(absl::string_view header, absl::string_view name) {
  for (absl::string_view part : absl::StrSplit(header, ';')) {
    part = absl::StripAsciiWhitespace(part);
    if (absl::ConsumePrefix(&part, name) && absl::ConsumePrefix(&part, "=")) return std::string(part);
  }
  return "";
}

bool IsRobotIdChar(char c) {
  return absl::ascii_isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
}

}  // namespace

Console::Console(ConsoleOptions options, std::function<Resolver*()> resolver, common::Clock* clock)
    : options_(std::move(options)), resolver_(std::move(resolver)), clock_(clock) {}

bool Console::IsOperatorToken(const std::string& token) const {
  auto it = options_.grants.find(token);
  return it != options_.grants.end() && it->second.operator_scope;
}

bool Console::Authorized(const common::HttpRequest& request) const {
  if (options_.grants.empty()) return true;
  absl::string_view bearer = request.authorization;
  if (absl::ConsumePrefix(&bearer, "Bearer ") && IsOperatorToken(std::string(bearer))) return true;
  const std::string cookie = CookieValue(request.cookie, kConsoleCookie);
  return !cookie.empty() && IsOperatorToken(cookie);
}

common::HttpResponse Console::Handle(const common::HttpRequest& request) const {
  const std::string& path = request.path;
  if (path == "/console") {
    common::HttpResponse moved = Text(303, "text/plain", "see /console/\n");
    moved.headers.push_back("Location: /console/");
    return moved;
  }
  if (path == "/console/login") {
    if (request.method == "POST") return Login(request);
    return Text(200, "text/html; charset=utf-8",
                absl::StrReplaceAll(console_assets::kLoginHtml, {{"{{error}}", ""}}));
  }
  if (path == "/console/logout") {
    common::HttpResponse out = Text(303, "text/plain", "logged out\n");
    out.headers.push_back("Location: /console/login");
    out.headers.push_back(absl::StrCat("Set-Cookie: ", kConsoleCookie,
                                       "=; Path=/console; Max-Age=0; HttpOnly; SameSite=Strict"));
    return out;
  }
  if (path == "/console/console.css") return Text(200, "text/css", console_assets::kConsoleCss);
  if (!Authorized(request)) {
    if (absl::StartsWith(path, "/console/api/")) return JsonError(401, "unauthenticated");
    common::HttpResponse login = Text(303, "text/plain", "log in at /console/login\n");
    login.headers.push_back("Location: /console/login");
    return login;
  }
  if (request.method != "GET" && request.method != "HEAD") {
    return JsonError(405, "only GET");
  }
  if (path == "/console/") return Text(200, "text/html; charset=utf-8", console_assets::kIndexHtml);
  if (path == "/console/console.js") {
    return Text(200, "text/javascript; charset=utf-8", console_assets::kConsoleJs);
  }
  if (path == "/console/api/sessions") return Sessions();
  if (path == "/console/api/session") {
    const std::string robot = FormValue(request.query, "robot");
    if (robot.empty() || robot.size() > 64 || !std::all_of(robot.begin(), robot.end(), IsRobotIdChar)) {
      return JsonError(400, "robot: expected [A-Za-z0-9_.-]{1,64}");
    }
    return Session(robot);
  }
  return JsonError(404, "no such console page");
}

common::HttpResponse Console::Login(const common::HttpRequest& request) const {
  const std::string token = FormValue(request.body, "token");
  if (!IsOperatorToken(token)) {
    return Text(401, "text/html; charset=utf-8",
                absl::StrReplaceAll(console_assets::kLoginHtml,
                                    {{"{{error}}", "That token is not an operator token."}}));
  }
  common::HttpResponse out = Text(303, "text/plain", "logged in\n");
  out.headers.push_back("Location: /console/");
  out.headers.push_back(absl::StrCat("Set-Cookie: ", kConsoleCookie, "=", token,
                                     "; Path=/console; HttpOnly; SameSite=Strict"));
  return out;
}

common::HttpResponse Console::Sessions() const {
  Resolver* resolver = resolver_();
  if (resolver == nullptr) return JsonError(503, "the session service is not connected yet");
  std::string body = absl::StrCat("{\"now_unix_ms\":", absl::ToUnixMillis(clock_->Now()),
                                  ",\"sessions\":[");
  std::string token;
  int listed = 0;
  do {
    absl::StatusOr<ttr::v1::ListSessionsResponse> page =
        resolver->ListSessions(std::min(1000, options_.max_sessions - listed), token);
    if (!page.ok()) return JsonError(HttpStatusOf(page.status()), page.status().message());
    for (const ttr::v1::SessionInfo& info : page->sessions()) {
      absl::StrAppend(&body, listed++ == 0 ? "" : ",", ToJson(info));
    }
    token = page->next_page_token();
  } while (!token.empty() && listed < options_.max_sessions);
  absl::StrAppend(&body, "],\"truncated\":", token.empty() ? "false" : "true", "}");
  return Json(200, std::move(body));
}

common::HttpResponse Console::Session(const std::string& robot_id) const {
  Resolver* resolver = resolver_();
  if (resolver == nullptr) return JsonError(503, "the session service is not connected yet");
  absl::StatusOr<ttr::v1::SessionInfo> info = resolver->GetSession(robot_id);
  if (!info.ok()) return JsonError(HttpStatusOf(info.status()), info.status().message());
  return Json(200, absl::StrCat("{\"now_unix_ms\":", absl::ToUnixMillis(clock_->Now()),
                                ",\"session\":", ToJson(*info), "}"));
}

}  // namespace session
