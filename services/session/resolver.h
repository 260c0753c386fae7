// The Resolve conversation: applies one turn (Instruct, Observe, Answer, Cancel)
// of a robot's session by calling the captioning, language, grounding and
// dialogue services through their stubs, planning with the STRIPS planner and
// the deployment map, and storing the session with compare-and-set on the turn
// number. Blocking: call it from a worker thread, never from a gRPC callback
// thread. Thread-safe; turns of one robot are serialised in process, and the
// store's compare-and-set serialises them across servers.
//
//   Resolver resolver(options, &backends, store.get(), &map, common::RealClock::Get());
//   absl::StatusOr<ttr::v1::ResolveResponse> r = resolver.Resolve(request, deadline);
#ifndef TTR_SERVICES_SESSION_RESOLVER_H_
#define TTR_SERVICES_SESSION_RESOLVER_H_

#include <array>
#include <string>

#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "absl/time/time.h"
#include "common/clock.h"
#include "services/session/annotation_cache.h"
#include "services/session/backends.h"
#include "services/session/deployment_map.h"
#include "services/session/planner.h"
#include "services/session/session_store.h"
#include "ttr/v1/session.pb.h"

namespace session {

struct ResolverOptions {
  // Longest time one downstream call may take (capped by the turn's deadline). Default 5 s.
  absl::Duration backend_timeout = absl::Seconds(5);
  // Questions asked in one conversation before it is aborted. Default 4.
  int max_questions = 4;
  // History entries kept per session (oldest dropped first). Default 32.
  int max_history = 32;
  // Times a turn is recomputed after losing a compare-and-set race. Default 3.
  int max_store_retries = 3;
  // Regions kept of a scene: passed to Caption as max_regions for an image (0 =
  // the captioning server's default), and the first ones kept of a scene sent
  // as regions (0 = all, up to the request limit). Default 0.
  int max_regions = 0;
  // The store's TTL, reported as SessionInfo.expires_unix_ms. Default 30 minutes.
  absl::Duration ttl = absl::Minutes(30);
  PlannerOptions planner;
  // Annotations kept by caption text between turns (annotation_cache.h).
  AnnotationCacheOptions annotation_cache;
};

class Resolver {
 public:
  // None of the pointers are owned; all must outlive the resolver.
  Resolver(const ResolverOptions& options, const Backends* backends, SessionStore* store,
           const DeploymentMap* map, common::Clock* clock);

  // Applies `request` (already validated) and returns the response. A retried
  // identical request returns the stored response. FAILED_PRECONDITION for a stale
  // or future turn number, or a turn that does not fit the session's state;
  // UNAVAILABLE when the store or a downstream service is unreachable (nothing
  // is stored then, so the same turn can be retried).
  absl::StatusOr<ttr::v1::ResolveResponse> Resolve(const ttr::v1::ResolveRequest& request,
                                                   absl::Time deadline);

  // NOT_FOUND when the robot has no live session.
  absl::StatusOr<ttr::v1::SessionInfo> GetSession(const std::string& robot_id);
  absl::StatusOr<bool> EndSession(const std::string& robot_id);
  // page_size 0 means 100; INVALID_ARGUMENT outside [0, 1000].
  absl::StatusOr<ttr::v1::ListSessionsResponse> ListSessions(int page_size,
                                                             const std::string& page_token);

 private:
  struct Turn;       // The working state of one turn (resolver.cc).
  struct SceneWork;  // Caption and caption annotation in flight (resolver.cc).

  absl::Status Apply(const ttr::v1::ResolveRequest& request, Turn& t);
  absl::Status Instruct(const ttr::v1::Instruct& instruct, Turn& t);
  // Starts the scene's Caption call (an image) or the annotation of its captions
  // (regions); Instruct overlaps it with ParseInstruction.
  void StartScene(const ttr::v1::Scene& scene, Turn& t);
  // The session cache's annotation of `text` (nullptr on a miss), counted in
  // ttr_cache_lookups_total{cache="session_annotation"}.
  std::shared_ptr<const ttr::v1::AnnotatedPhrase> CachedAnnotation(absl::string_view text);
  // Captions (unless StartScene ran for this turn) and grounds `scene`.
  absl::Status Observe(const ttr::v1::Scene& scene, Turn& t);
  absl::Status Answer(const std::string& text, Turn& t);
  absl::Status Cancel(const std::string& reason, Turn& t);
  absl::Status CaptionScene(const ttr::v1::Scene& scene, Turn& t);
  absl::Status GroundDescription(Turn& t);
  absl::Status GroundTo(int candidate, Turn& t);
  absl::Status AskQuestion(int attempt, Turn& t);
  absl::Status AskForDescription(int attempt, Turn& t);
  absl::Status Unclear(Turn& t);
  void Abort(const std::string& reason, const std::string& say, Turn& t);
  // Plans from `start` and stores the plan in the session.
  absl::Status Replan(StartLocation start, Turn& t);

  absl::Mutex& RobotMutex(const std::string& robot_id);
  std::string NewSessionId(const std::string& robot_id);

  const ResolverOptions options_;
  const Backends* const backends_;
  SessionStore* const store_;
  const DeploymentMap* const map_;
  common::Clock* const clock_;
  std::array<absl::Mutex, 64> robot_mutexes_;
  AnnotationCache annotations_;
};

// SessionInfo as clients see it; without history when `with_history` is false.
ttr::v1::SessionInfo ToSessionInfo(const ttr::v1::StoredSession& session, bool with_history);

// The phrasing seed of a turn: a stable hash of the session id and turn number,
// so every server renders the same question for the same turn.
uint64_t TurnSeed(const std::string& session_id, int64_t turn);

}  // namespace session

#endif  // TTR_SERVICES_SESSION_RESOLVER_H_
