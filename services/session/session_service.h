// gRPC adapter for ttr.v1.SessionService. Validates turns; the conversation
// logic (sessions, planner, orchestration) is not built yet, so valid requests get
// UNIMPLEMENTED. Thread-safe once Connect() has been called.
#ifndef TTR_SERVICES_SESSION_SESSION_SERVICE_H_
#define TTR_SERVICES_SESSION_SESSION_SERVICE_H_

#include <memory>

#include "absl/status/status.h"
#include "services/session/backends.h"
#include "ttr/v1/session.grpc.pb.h"

namespace session {

// Checks a Resolve request: robot id, turn number, turn kind, texts and scenes.
absl::Status ValidateResolveRequest(const ttr::v1::ResolveRequest& request);

class SessionServiceImpl final : public ttr::v1::SessionService::CallbackService {
 public:
  SessionServiceImpl() = default;
  // Gives the service its downstream stubs. Call once, before serving.
  void Connect(Backends backends) { backends_ = std::move(backends); }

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
  Backends backends_;
};

}  // namespace session

#endif  // TTR_SERVICES_SESSION_SESSION_SERVICE_H_
