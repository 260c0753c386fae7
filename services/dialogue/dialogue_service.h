// gRPC adapter for ttr.v1.DialogueService. Validates requests; questions and
// answer interpretation are not built yet, so valid requests get UNIMPLEMENTED.
// Thread-safe.
#ifndef TTR_SERVICES_DIALOGUE_DIALOGUE_SERVICE_H_
#define TTR_SERVICES_DIALOGUE_DIALOGUE_SERVICE_H_

#include "ttr/v1/dialogue.grpc.pb.h"

namespace dialogue {

class DialogueServiceImpl final : public ttr::v1::DialogueService::CallbackService {
 public:
  grpc::ServerUnaryReactor* Ask(grpc::CallbackServerContext* context,
                                const ttr::v1::AskRequest* request,
                                ttr::v1::AskResponse* response) override;
  grpc::ServerUnaryReactor* Interpret(grpc::CallbackServerContext* context,
                                      const ttr::v1::InterpretRequest* request,
                                      ttr::v1::InterpretResponse* response) override;
};

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_DIALOGUE_SERVICE_H_
