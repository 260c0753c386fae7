// gRPC adapter for ttr.v1.SessionService. Handlers validate the request and hand
// the work to a bounded worker pool, where the Resolver runs the turn with
// blocking downstream calls; the reactor is finished from the worker, so gRPC's
// callback threads never wait on the network (no deadlock through in-process
// channels). In ttr-stack, where nothing in a turn waits on the network, a few
// small turns at a time run on the callback thread itself (inline_turns).
// Thread-safe once Connect() has been called.
#ifndef TTR_SERVICES_SESSION_SESSION_SERVICE_H_
#define TTR_SERVICES_SESSION_SESSION_SERVICE_H_

#include <atomic>
#include <memory>

#include "absl/status/status.h"
#include "common/clock.h"
#include "services/session/backends.h"
#include "services/session/deployment_map.h"
#include "services/session/resolver.h"
#include "services/session/session_store.h"
#include "common/arena_allocator.h"
#include "common/worker_pool.h"
#include "ttr/v1/session.grpc.pb.h"

namespace session {

struct SessionServiceOptions {
  ResolverOptions resolver;
  // Threads that run turns (each turn blocks on downstream calls). Default 8.
  int worker_threads = 8;
  // Turns waiting for a worker before new ones get RESOURCE_EXHAUSTED. Default 4096.
  int max_queued_turns = 4096;
  // Large turns (an image, or a scene of more than large_turn_regions regions)
  // running or queued at once; more get RESOURCE_EXHAUSTED "busy ... retry after"
  // at once, so large scenes never hold every worker. Default 2.
  int max_large_turns = 2;
  // Regions above which a scene makes its turn large. Default 1000.
  int large_turn_regions = 1000;
  // Suggested wait (ms) in a busy answer, also sent as trailer retry-after-ms. Default 500.
  int retry_after_ms = 500;
  // While fewer than this many turns are running or waiting, a small turn (no
  // image, at most inline_turn_regions regions) runs at once on gRPC's callback
  // thread instead of the pool, which saves the two thread switches of a
  // hand-over on a lightly loaded server; under load every turn queues for the
  // pool as usual. Only when nothing in a turn waits on the network: direct
  // backends (Backends::direct, ttr-stack) and an in-process store; otherwise
  // every turn goes to the pool. 0 = never.
  int inline_turns = 0;
  // Regions above which a turn always goes to the pool. Default 250.
  int inline_turn_regions = 250;
};

// Checks a Resolve request: robot id, turn number, turn kind, texts and scenes.
absl::Status ValidateResolveRequest(const ttr::v1::ResolveRequest& request);

class SessionServiceImpl final : public ttr::v1::SessionService::CallbackService {
 public:
  // `clock` (not owned) must outlive the service.
  SessionServiceImpl(const SessionServiceOptions& options, std::unique_ptr<SessionStore> store,
                     DeploymentMap map, common::Clock* clock);
  ~SessionServiceImpl() override;
  // Gives the service its downstream stubs. Call once, before serving; until
  // then turns get UNAVAILABLE.
  void Connect(Backends backends);
  // The conversation library behind the RPCs (the operator console reads sessions
  // through it); nullptr until Connect().
  Resolver* resolver() const { return resolver_.get(); }
  // Whether the session store answers (SessionStore::Ping); health follows it.
  absl::Status StoreHealth() const { return store_->Ping(); }

  grpc::ServerUnaryReactor* Resolve(grpc::CallbackServerContext* context,
                                    const ttr::v1::ResolveRequest* request,
                                    ttr::v1::ResolveResponse* response) override;
  grpc::ServerUnaryReactor* GetSession(grpc::CallbackServerContext* context,
                                       const ttr::v1::GetSessionRequest* request,
                                       ttr::v1::SessionInfo* response) override;
  grpc::ServerUnaryReactor* EndSession(grpc::CallbackServerContext* context,
                                       const ttr::v1::EndSessionRequest* request,
                                       ttr::v1::EndSessionResponse* response) override;
  grpc::ServerUnaryReactor* ListSessions(grpc::CallbackServerContext* context,
                                         const ttr::v1::ListSessionsRequest* request,
                                         ttr::v1::ListSessionsResponse* response) override;

 private:
  // Each call's request and response live on one arena (common/arena_allocator.h).
  common::ArenaMessageAllocator<ttr::v1::ResolveRequest, ttr::v1::ResolveResponse> resolve_allocator_;
  // Runs `work` (returns absl::Status) on the pool and finishes the call with it.
  template <typename Work>
  grpc::ServerUnaryReactor* OnPool(grpc::CallbackServerContext* context, Work work,
                                   bool large = false, bool small = false);

  const SessionServiceOptions options_;
  std::unique_ptr<SessionStore> store_;
  const DeploymentMap map_;
  common::Clock* const clock_;
  Backends backends_;
  std::unique_ptr<Resolver> resolver_;
  common::ConcurrencyLimit large_turns_;
  // Whether small turns may run on callback threads (set by Connect), and the
  // turns running or waiting now.
  bool inline_allowed_ = false;
  std::atomic<int> turns_in_flight_{0};
  std::unique_ptr<common::WorkerPool> pool_;  // Last: joined first on destruction.
};

}  // namespace session

#endif  // TTR_SERVICES_SESSION_SESSION_SERVICE_H_
