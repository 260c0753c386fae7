#include "services/session/service_factory.h"

#include <fstream>

#include "absl/flags/flag.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/strip.h"
#include "absl/strings/ascii.h"
#include "spdlog/spdlog.h"

ABSL_FLAG(std::string, captioning_address, "127.0.0.1:50052",
          "ttr-session: ttr.v1.CaptioningService HOST:PORT. Env: TTR_CAPTIONING_ADDRESS");
ABSL_FLAG(std::string, language_address, "127.0.0.1:50053",
          "ttr-session: ttr.v1.LanguageService HOST:PORT. Env: TTR_LANGUAGE_ADDRESS");
ABSL_FLAG(std::string, grounding_address, "127.0.0.1:50054",
          "ttr-session: ttr.v1.GroundingService HOST:PORT. Env: TTR_GROUNDING_ADDRESS");
ABSL_FLAG(std::string, dialogue_address, "127.0.0.1:50055",
          "ttr-session: ttr.v1.DialogueService HOST:PORT. Env: TTR_DIALOGUE_ADDRESS");
ABSL_FLAG(std::string, backend_tls_ca, "",
          "ttr-session: PEM roots of the four services' TLS certificates; empty = plaintext. "
          "Env: TTR_BACKEND_TLS_CA");
ABSL_FLAG(std::string, backend_token_file, "",
          "ttr-session: file holding the bearer token (a 'service' grant) sent to the four "
          "services; needs --backend_tls_ca. Env: TTR_BACKEND_TOKEN_FILE");
ABSL_FLAG(std::string, session_store, "memory",
          "Where sessions live: memory (this process) or redis (shared, survives restarts). "
          "Env: TTR_SESSION_STORE");
ABSL_FLAG(std::string, session_redis_address, "127.0.0.1:6379",
          "Redis HOST:PORT for --session_store=redis. Env: TTR_SESSION_REDIS_ADDRESS");
ABSL_FLAG(absl::Duration, session_ttl, absl::Minutes(30),
          "A session without a turn for this long is forgotten. Env: TTR_SESSION_TTL");
ABSL_FLAG(int, session_max_sessions, 10000,
          "Memory store: live sessions at most; a new robot past it gets RESOURCE_EXHAUSTED "
          "(live sessions are never evicted). Env: TTR_SESSION_MAX_SESSIONS");
ABSL_FLAG(int64_t, session_max_store_bytes, int64_t{2} << 30,
          "Memory store: serialized bytes of all live sessions at most. "
          "Env: TTR_SESSION_MAX_STORE_BYTES");
ABSL_FLAG(int, session_max_large_turns, 2,
          "Turns with a large scene (an image, or more than --session_large_turn_regions regions) "
          "running at once; more get RESOURCE_EXHAUSTED 'busy, retry after'. "
          "Env: TTR_SESSION_MAX_LARGE_TURNS");
ABSL_FLAG(int, session_large_turn_regions, 1000,
          "Regions above which a scene makes a turn large. Env: TTR_SESSION_LARGE_TURN_REGIONS");
ABSL_FLAG(std::string, session_map, "data/maps/home.json",
          "Deployment map (named areas with aliases and coordinates). Env: TTR_SESSION_MAP");
ABSL_FLAG(int, session_workers, 8,
          "Threads that run Resolve turns (each blocks on downstream calls). Env: TTR_SESSION_WORKERS");
ABSL_FLAG(int, session_inline_turns, 1,
          "ttr-stack with the memory store: while fewer than this many turns are running or "
          "waiting, a small turn (no image, at most 250 regions) runs at once on gRPC's callback "
          "thread instead of handing over to a worker (0 = always a worker; ignored where turns "
          "wait on the network: ttr-session, the Redis store). Env: TTR_SESSION_INLINE_TURNS");
ABSL_FLAG(int, session_max_questions, 4,
          "Questions per conversation before it is aborted. Env: TTR_SESSION_MAX_QUESTIONS");
ABSL_FLAG(int, session_annotation_cache, 8192,
          "Caption annotations the session keeps between turns (0 = off). "
          "Env: TTR_SESSION_ANNOTATION_CACHE");
ABSL_FLAG(absl::Duration, session_annotation_cache_ttl, absl::Minutes(10),
          "Age after which a kept annotation is fetched again (a redeployed language model "
          "shows within it). Env: TTR_SESSION_ANNOTATION_CACHE_TTL");
ABSL_FLAG(absl::Duration, session_backend_timeout, absl::Seconds(5),
          "Deadline of a turn's downstream calls. Env: TTR_SESSION_BACKEND_TIMEOUT");

namespace session {

absl::StatusOr<std::unique_ptr<SessionServiceImpl>> NewServiceFromFlags(
    common::MetricRegistry* metrics) {
  SessionStoreOptions store_options;
  store_options.metrics = metrics;
  store_options.backend = absl::GetFlag(FLAGS_session_store);
  store_options.redis_address = absl::GetFlag(FLAGS_session_redis_address);
  store_options.ttl = absl::GetFlag(FLAGS_session_ttl);
  store_options.max_sessions = absl::GetFlag(FLAGS_session_max_sessions);
  if (store_options.max_sessions < 1) {
    return absl::InvalidArgumentError(absl::StrCat("session_max_sessions: must be >= 1 (got ",
                                                   store_options.max_sessions, ")"));
  }
  store_options.max_bytes = absl::GetFlag(FLAGS_session_max_store_bytes);
  if (store_options.max_bytes < (1 << 20)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "session_max_store_bytes: must be >= 1048576 (got ", store_options.max_bytes, ")"));
  }
  auto store = NewSessionStore(store_options, common::RealClock::Get());
  if (!store.ok()) return store.status();

  SessionServiceOptions options;
  options.resolver.metrics = metrics;
  options.worker_threads = absl::GetFlag(FLAGS_session_workers);
  if (options.worker_threads < 1 || options.worker_threads > 256) {
    return absl::InvalidArgumentError(absl::StrCat("session_workers: must be in [1, 256] (got ",
                                                   options.worker_threads, ")"));
  }
  options.max_large_turns = absl::GetFlag(FLAGS_session_max_large_turns);
  if (options.max_large_turns < 1 || options.max_large_turns > options.worker_threads) {
    return absl::InvalidArgumentError(absl::StrCat(
        "session_max_large_turns: must be in [1, --session_workers=", options.worker_threads,
        "] (got ", options.max_large_turns, ")"));
  }
  options.inline_turns = absl::GetFlag(FLAGS_session_inline_turns);
  if (options.inline_turns < 0 || options.inline_turns > 64) {
    return absl::InvalidArgumentError(absl::StrCat("session_inline_turns: must be in [0, 64] (got ",
                                                   options.inline_turns, ")"));
  }
  options.large_turn_regions = absl::GetFlag(FLAGS_session_large_turn_regions);
  if (options.large_turn_regions < 1) {
    return absl::InvalidArgumentError("session_large_turn_regions: must be >= 1");
  }
  options.resolver.max_questions = absl::GetFlag(FLAGS_session_max_questions);
  if (options.resolver.max_questions < 1) {
    return absl::InvalidArgumentError("session_max_questions: must be >= 1");
  }
  options.resolver.backend_timeout = absl::GetFlag(FLAGS_session_backend_timeout);
  if (options.resolver.backend_timeout <= absl::ZeroDuration()) {
    return absl::InvalidArgumentError("session_backend_timeout: must be positive");
  }
  options.resolver.ttl = store_options.ttl;
  const int cache_entries = absl::GetFlag(FLAGS_session_annotation_cache);
  if (cache_entries < 0 || cache_entries > 1000000) {
    return absl::InvalidArgumentError(absl::StrCat(
        "session_annotation_cache: must be in [0, 1000000] (got ", cache_entries, ")"));
  }
  options.resolver.annotation_cache.capacity = static_cast<size_t>(cache_entries);
  options.resolver.annotation_cache.ttl = absl::GetFlag(FLAGS_session_annotation_cache_ttl);
  if (options.resolver.annotation_cache.ttl <= absl::ZeroDuration()) {
    return absl::InvalidArgumentError("session_annotation_cache_ttl: must be positive");
  }

  DeploymentMap map;
  const std::string map_path = absl::GetFlag(FLAGS_session_map);
  if (!map_path.empty()) {
    auto loaded = DeploymentMap::Load(map_path);
    if (!loaded.ok()) return loaded.status();
    map = std::move(*loaded);
    spdlog::info("session: map {} with {} areas; store {}", map_path, map.areas().size(),
                 store_options.backend);
  }
  return std::make_unique<SessionServiceImpl>(options, std::move(*store), std::move(map),
                                              common::RealClock::Get());
}

namespace {

absl::StatusOr<std::string> ReadFlagFile(const std::string& path, const char* flag) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::InvalidArgumentError(absl::StrCat(flag, ": cannot read '", path, "'"));
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

absl::StatusOr<BackendAddresses> BackendAddressesFromFlags(int max_message_bytes) {
  BackendAddresses a{absl::GetFlag(FLAGS_captioning_address),
                     absl::GetFlag(FLAGS_language_address),
                     absl::GetFlag(FLAGS_grounding_address),
                     absl::GetFlag(FLAGS_dialogue_address), max_message_bytes};
  const std::string ca = absl::GetFlag(FLAGS_backend_tls_ca);
  const std::string token_file = absl::GetFlag(FLAGS_backend_token_file);
  if (!token_file.empty() && ca.empty()) {
    return absl::InvalidArgumentError(
        "--backend_token_file: needs --backend_tls_ca (tokens never travel in plaintext)");
  }
  if (!ca.empty()) {
    absl::StatusOr<std::string> pem = ReadFlagFile(ca, "--backend_tls_ca");
    if (!pem.ok()) return pem.status();
    a.tls_root_certs_pem = *std::move(pem);
  }
  if (!token_file.empty()) {
    absl::StatusOr<std::string> token = ReadFlagFile(token_file, "--backend_token_file");
    if (!token.ok()) return token.status();
    a.token = std::string(absl::StripAsciiWhitespace(*token));
    if (a.token.empty()) {
      return absl::InvalidArgumentError(
          absl::StrCat("--backend_token_file: '", token_file, "' is empty"));
    }
  }
  return a;
}

}  // namespace session
