// gRPC adapter for ttr.v1.DialogueService: validates each request, converts it
// (services/dialogue/proto_convert.h), calls the pure library (question.h for
// Ask, interpret.h for Interpret) and finishes the call. Stateless and
// thread-safe: one instance serves every call.
#ifndef TTR_SERVICES_DIALOGUE_DIALOGUE_SERVICE_H_
#define TTR_SERVICES_DIALOGUE_DIALOGUE_SERVICE_H_

#include "services/dialogue/interpret.h"
#include "services/dialogue/question.h"
#include "ttr/v1/dialogue.grpc.pb.h"

namespace dialogue {

struct DialogueOptions {
  AskOptions ask;              // Question rendering (candidate limit 64, 4 listed).
  InterpretOptions interpret;  // Answer reading (typo correction on).
};

class DialogueServiceImpl final : public ttr::v1::DialogueService::CallbackService {
 public:
  explicit DialogueServiceImpl(DialogueOptions options = {}) : options_(options) {}

  grpc::ServerUnaryReactor* Ask(grpc::CallbackServerContext* context,
                                const ttr::v1::AskRequest* request,
                                ttr::v1::AskResponse* response) override;
  grpc::ServerUnaryReactor* Interpret(grpc::CallbackServerContext* context,
                                      const ttr::v1::InterpretRequest* request,
                                      ttr::v1::InterpretResponse* response) override;

 private:
  const DialogueOptions options_;
};

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_DIALOGUE_SERVICE_H_
