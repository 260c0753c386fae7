// The Resolve conversation: checks a turn's number against the robot's stored
// session, has the turn runner apply it (turn_runner.h: the calls to the
// captioning, language, grounding and dialogue services, the conversation's
// rules, planning), and stores the session with compare-and-set on the turn
// number, recomputing the turn when another server won the race. Blocking: call it from a worker thread, never from a gRPC callback
// thread. Thread-safe; turns of one robot are serialised in process, and the
// store's compare-and-set serialises them across servers.
//
//   Resolver resolver(options, &backends, store.get(), &map, common::RealClock::Get());
//   absl::StatusOr<ttr::v1::ResolveResponse> r = resolver.Resolve(request, deadline);
#ifndef TTR_SERVICES_SESSION_RESOLVER_H_
#define TTR_SERVICES_SESSION_RESOLVER_H_

#include <array>
#include <memory>
#include <string>

#include "absl/container/flat_hash_map.h"
#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "absl/time/time.h"
#include "common/clock.h"
#include "services/session/backends.h"
#include "services/session/deployment_map.h"
#include "services/session/resolver_options.h"
#include "services/session/response_assembly.h"
#include "services/session/session_ids.h"
#include "services/session/session_store.h"
#include "services/session/turn_runner.h"
#include "ttr/v1/session.pb.h"

namespace session {

class Resolver {
 public:
  // None of the pointers are owned; all must outlive the resolver. `random`
  // draws session ids (nullptr: SystemRandom::Get()).
  Resolver(const ResolverOptions& options, const Backends* backends, SessionStore* store,
           const DeploymentMap* map, common::Clock* clock, RandomSource* random = nullptr);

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
  // One mutex per robot with a turn in progress (made on first use, dropped by
  // the last holder), so that turns of one robot run one at a time and turns of
  // different robots never wait for each other: a fixed set of striped mutexes
  // made a small turn wait for a 10,000-region turn of a robot on its stripe.
  struct RobotMutex {
    absl::Mutex mu;
    int users = 0;  // Holders and waiters; guarded by robots_mu_.
  };
  class RobotLock {
   public:
    RobotLock(Resolver* resolver, const std::string& robot_id);
    ~RobotLock();
    RobotLock(const RobotLock&) = delete;
    RobotLock& operator=(const RobotLock&) = delete;

   private:
    Resolver* resolver_;
    std::string robot_id_;
    RobotMutex* mutex_;
  };

  const ResolverOptions options_;
  SessionStore* const store_;
  common::Clock* const clock_;
  absl::Mutex robots_mu_;
  absl::flat_hash_map<std::string, std::unique_ptr<RobotMutex>> robot_mutexes_
      ABSL_GUARDED_BY(robots_mu_);
  TurnRunner runner_;
};

}  // namespace session

#endif  // TTR_SERVICES_SESSION_RESOLVER_H_
