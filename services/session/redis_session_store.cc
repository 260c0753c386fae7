#include "services/session/redis_session_store.h"

#include <hiredis/hiredis.h>
#include <sys/time.h>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "spdlog/spdlog.h"

namespace session {
namespace {

// KEYS[1] = key; ARGV = expected turn ("0": absent), new turn, data, ttl ms.
constexpr char kCompareAndSetScript[] = R"lua(
local current = redis.call('HGET', KEYS[1], 'turn')
if current == false then current = '0' end
if current ~= ARGV[1] then return 0 end
redis.call('HSET', KEYS[1], 'turn', ARGV[2], 'data', ARGV[3])
redis.call('PEXPIRE', KEYS[1], ARGV[4])
return 1
)lua";

struct ReplyDeleter {
  void operator()(redisReply* r) const { if (r) freeReplyObject(r); }
};
using Reply = std::unique_ptr<redisReply, ReplyDeleter>;

}  // namespace

class RedisSessionStore::Connection {
 public:
  Connection(RedisSessionStore* store, redisContext* context) : store_(store), context_(context) {}
  Connection(Connection&& o) noexcept : store_(o.store_), context_(o.context_) { o.context_ = nullptr; }
  ~Connection() {
    if (context_ == nullptr) return;
    if (context_->err) {
      redisFree(context_);
    } else {
      store_->Return(context_);
    }
  }
  // Runs a command given as argv; UNAVAILABLE on a connection error, INTERNAL on a
  // Redis error reply.
  absl::StatusOr<Reply> Command(const std::vector<std::string>& args) {
    std::vector<const char*> argv;
    std::vector<size_t> lengths;
    for (const std::string& a : args) {
      argv.push_back(a.data());
      lengths.push_back(a.size());
    }
    Reply reply(static_cast<redisReply*>(
        redisCommandArgv(context_, static_cast<int>(argv.size()), argv.data(), lengths.data())));
    if (reply == nullptr || context_->err) {
      if (!context_->err) context_->err = REDIS_ERR_IO;
      // The address goes to the log, not to the client.
      spdlog::warn("session store: redis at {}:{} failed: {}", store_->host_, store_->port_,
                   context_->errstr);
      return absl::UnavailableError(
          absl::StrCat("session store: redis failed: ", context_->errstr));
    }
    if (reply->type == REDIS_REPLY_ERROR) {
      const std::string error(reply->str, reply->len);
      if (error.rfind("OOM", 0) == 0) {  // maxmemory reached with noeviction.
        return absl::ResourceExhaustedError(absl::StrCat(
            "session store: redis is full (maxmemory; no session is evicted): ", error));
      }
      return absl::InternalError(absl::StrCat("session store: redis error: ", error));
    }
    return reply;
  }

 private:
  RedisSessionStore* store_;
  redisContext* context_;
};

absl::StatusOr<std::unique_ptr<RedisSessionStore>> RedisSessionStore::Create(
    const SessionStoreOptions& options) {
  const size_t colon = options.redis_address.rfind(':');
  int port = 0;
  if (colon == std::string::npos || colon == 0 ||
      !absl::SimpleAtoi(options.redis_address.substr(colon + 1), &port) || port <= 0 ||
      port > 65535) {
    return absl::InvalidArgumentError(absl::StrCat(
        "session_redis_address: expected HOST:PORT, got \"", options.redis_address, "\""));
  }
  return std::unique_ptr<RedisSessionStore>(
      new RedisSessionStore(options, options.redis_address.substr(0, colon), port));
}

RedisSessionStore::RedisSessionStore(const SessionStoreOptions& options, std::string host, int port)
    : options_(options), host_(std::move(host)), port_(port) {}

RedisSessionStore::~RedisSessionStore() {
  absl::MutexLock lock(&mu_);
  for (redisContext* c : idle_) redisFree(c);
}

absl::StatusOr<RedisSessionStore::Connection> RedisSessionStore::Borrow() {
  {
    absl::MutexLock lock(&mu_);
    if (!idle_.empty()) {
      redisContext* c = idle_.back();
      idle_.pop_back();
      return Connection(this, c);
    }
  }
  const timeval timeout = absl::ToTimeval(options_.redis_timeout);
  redisContext* c = redisConnectWithTimeout(host_.c_str(), port_, timeout);
  if (c == nullptr || c->err) {
    std::string why = c ? c->errstr : "cannot allocate a connection";
    if (c) redisFree(c);
    spdlog::warn("session store: redis at {}:{} is unreachable: {}", host_, port_, why);
    return absl::UnavailableError(absl::StrCat("session store: redis is unreachable: ", why));
  }
  redisSetTimeout(c, timeout);
  return Connection(this, c);
}

void RedisSessionStore::Return(redisContext* context) {
  absl::MutexLock lock(&mu_);
  if (static_cast<int>(idle_.size()) < options_.redis_connections) {
    idle_.push_back(context);
  } else {
    redisFree(context);
  }
}

absl::StatusOr<std::optional<ttr::v1::StoredSession>> RedisSessionStore::Get(
    const std::string& robot_id) {
  auto connection = Borrow();
  if (!connection.ok()) return connection.status();
  auto reply = connection->Command({"HGET", options_.redis_key_prefix + robot_id, "data"});
  if (!reply.ok()) return reply.status();
  if ((*reply)->type == REDIS_REPLY_NIL) return std::nullopt;
  if ((*reply)->type != REDIS_REPLY_STRING) {
    return absl::InternalError("session store: unexpected redis reply type for HGET");
  }
  ttr::v1::StoredSession session;
  if (!session.ParseFromArray((*reply)->str, static_cast<int>((*reply)->len))) {
    return absl::DataLossError("session store: stored session of " + robot_id + " is corrupt");
  }
  return session;
}

absl::StatusOr<bool> RedisSessionStore::CompareAndSet(const std::string& robot_id,
                                                      int64_t expected_turn,
                                                      ttr::v1::StoredSession session) {
  auto connection = Borrow();
  if (!connection.ok()) return connection.status();
  auto reply = connection->Command(
      {"EVAL", kCompareAndSetScript, "1", options_.redis_key_prefix + robot_id,
       absl::StrCat(expected_turn), absl::StrCat(session.turn()), session.SerializeAsString(),
       absl::StrCat(std::max<int64_t>(1, absl::ToInt64Milliseconds(options_.ttl)))});
  if (!reply.ok()) return reply.status();
  return (*reply)->type == REDIS_REPLY_INTEGER && (*reply)->integer == 1;
}

absl::Status RedisSessionStore::Ping() {
  auto connection = Borrow();
  if (!connection.ok()) return connection.status();
  auto reply = connection->Command({"PING"});
  return reply.ok() ? absl::OkStatus() : reply.status();
}

absl::StatusOr<bool> RedisSessionStore::Delete(const std::string& robot_id) {
  auto connection = Borrow();
  if (!connection.ok()) return connection.status();
  auto reply = connection->Command({"DEL", options_.redis_key_prefix + robot_id});
  if (!reply.ok()) return reply.status();
  return (*reply)->type == REDIS_REPLY_INTEGER && (*reply)->integer > 0;
}

absl::StatusOr<SessionPage> RedisSessionStore::List(int page_size, const std::string& page_token) {
  // The token is a SCAN cursor. SCAN may return a key twice across pages; the
  // caller sees at worst a repeated session, never a missed one.
  std::string cursor = page_token.empty() ? "0" : page_token;
  uint64_t unused;
  if (!absl::SimpleAtoi(cursor, &unused)) {
    return absl::InvalidArgumentError("page_token: not a token from ListSessions");
  }
  auto connection = Borrow();
  if (!connection.ok()) return connection.status();
  SessionPage page;
  std::vector<std::string> keys;
  do {
    auto reply = connection->Command({"SCAN", cursor, "MATCH", options_.redis_key_prefix + "*",
                                      "COUNT", absl::StrCat(std::max(page_size, 10))});
    if (!reply.ok()) return reply.status();
    if ((*reply)->type != REDIS_REPLY_ARRAY || (*reply)->elements != 2) {
      return absl::InternalError("session store: unexpected SCAN reply");
    }
    cursor = std::string((*reply)->element[0]->str, (*reply)->element[0]->len);
    for (size_t i = 0; i < (*reply)->element[1]->elements; ++i) {
      const redisReply* k = (*reply)->element[1]->element[i];
      keys.emplace_back(k->str, k->len);
    }
  } while (cursor != "0" && static_cast<int>(keys.size()) < page_size);
  for (const std::string& key : keys) {
    auto reply = connection->Command({"HGET", key, "data"});
    if (!reply.ok()) return reply.status();
    if ((*reply)->type != REDIS_REPLY_STRING) continue;  // Expired meanwhile.
    ttr::v1::StoredSession s;
    if (s.ParseFromArray((*reply)->str, static_cast<int>((*reply)->len))) {
      page.sessions.push_back(std::move(s));
    }
  }
  page.next_page_token = cursor == "0" ? "" : cursor;
  return page;
}

}  // namespace session
