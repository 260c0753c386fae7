// gRPC adapter for ttr.v1.DialogueService: validates each request, converts it
// (services/dialogue/proto_convert.h), calls the pure library (question.h for
// Ask, interpret.h for Interpret) and finishes the call. Stateless and
// thread-safe: one instance serves every call.
#ifndef TTR_SERVICES_DIALOGUE_DIALOGUE_SERVICE_H_
#define TTR_SERVICES_DIALOGUE_DIALOGUE_SERVICE_H_

#include "services/dialogue/interpret.h"
#include "services/dialogue/question.h"
#include "common/arena_allocator.h"
#include "ttr/v1/dialogue.grpc.pb.h"

namespace dialogue {

struct DialogueOptions {
  AskOptions ask;              // Question rendering (candidate limit 64, 4 listed).
  InterpretOptions interpret;  // Answer reading (typo correction on).
};

class DialogueServiceImpl final : public ttr::v1::DialogueService::CallbackService {
 public:
  explicit DialogueServiceImpl(DialogueOptions options = {}) : options_(options) {
    SetMessageAllocatorFor_Ask(&ask_allocator_);
    SetMessageAllocatorFor_Interpret(&interpret_allocator_);
  }

  grpc::ServerUnaryReactor* Ask(grpc::CallbackServerContext* context,
                                const ttr::v1::AskRequest* request,
                                ttr::v1::AskResponse* response) override;
  grpc::ServerUnaryReactor* Interpret(grpc::CallbackServerContext* context,
                                      const ttr::v1::InterpretRequest* request,
                                      ttr::v1::InterpretResponse* response) override;
  // Any other sentence the robot says (sayings.h).
  grpc::ServerUnaryReactor* Say(grpc::CallbackServerContext* context,
                                const ttr::v1::SayRequest* request,
                                ttr::v1::SayResponse* response) override;

 private:
  // Each call's request and response live on one arena (common/arena_allocator.h).
  common::ArenaMessageAllocator<ttr::v1::AskRequest, ttr::v1::AskResponse> ask_allocator_;
  common::ArenaMessageAllocator<ttr::v1::InterpretRequest, ttr::v1::InterpretResponse> interpret_allocator_;
  const DialogueOptions options_;
};

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_DIALOGUE_SERVICE_H_
