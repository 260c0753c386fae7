// gRPC adapter for ttr.v1.DialogueService: validates each request, converts it
// (services/dialogue/proto_convert.h), calls the pure library (question.h for
// Ask, interpret.h for Interpret) and finishes the call. The same handlers
// serve an RPC and a direct in-process call (ttr-stack's session). Stateless
// and thread-safe: one instance serves every call.
#ifndef TTR_SERVICES_DIALOGUE_DIALOGUE_SERVICE_H_
#define TTR_SERVICES_DIALOGUE_DIALOGUE_SERVICE_H_

#include "services/dialogue/interpret.h"
#include "services/dialogue/question.h"
#include "common/arena_allocator.h"
#include "common/stop.h"
#include "common/worker_pool.h"
#include "ttr/v1/dialogue.grpc.pb.h"

namespace dialogue {

struct DialogueOptions {
  AskOptions ask;              // Question rendering (candidate limit 64, 4 listed).
  InterpretOptions interpret;  // Answer reading (typo correction on).
  // Ask requests with more scene regions than this are large: they run on their
  // own thread, not on one of gRPC's few callback threads (naming options over
  // a scene of thousands of regions takes a core for a long moment; see
  // grounding_service.h GroundLimits). Default 256.
  int inline_scene_regions = 256;
  // Threads that run large Ask requests. Default 1.
  int large_threads = 1;
  // Niceness added to those threads, so small calls win the CPU. Default 5.
  int large_nice = 5;
  // Large Ask requests waiting; past this, RESOURCE_EXHAUSTED "Ask: busy ...". Default 32.
  int max_queued_large = 32;
};

class DialogueServiceImpl final : public ttr::v1::DialogueService::CallbackService {
 public:
  explicit DialogueServiceImpl(DialogueOptions options = {})
      : options_(options),
        large_pool_(options.large_threads < 1 ? 1 : options.large_threads,
                    options.max_queued_large < 0 ? 0 : options.max_queued_large,
                    options.large_nice) {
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

  // The calls as the RPCs have them, for a direct in-process caller too: an Ask
  // of more than inline_scene_regions scene regions runs on the large-work
  // thread, everything else at once on the calling thread. `request` and
  // `response` must live until `done` ran.
  void Ask(common::Stop stop, const ttr::v1::AskRequest& request, ttr::v1::AskResponse* response,
           common::UnaryDone done);
  void Interpret(const ttr::v1::InterpretRequest& request, ttr::v1::InterpretResponse* response,
                 common::UnaryDone done) {
    done(InterpretNow(request, response));
  }
  void Say(const ttr::v1::SayRequest& request, ttr::v1::SayResponse* response,
           common::UnaryDone done) {
    done(SayNow(request, response));
  }

 private:
  // Each call's request and response live on one arena (common/arena_allocator.h).
  common::ArenaMessageAllocator<ttr::v1::AskRequest, ttr::v1::AskResponse> ask_allocator_;
  common::ArenaMessageAllocator<ttr::v1::InterpretRequest, ttr::v1::InterpretResponse> interpret_allocator_;
  const DialogueOptions options_;
  common::WorkerPool large_pool_;
  absl::Status AskNow(const ttr::v1::AskRequest& request, ttr::v1::AskResponse* response);
  absl::Status InterpretNow(const ttr::v1::InterpretRequest& request,
                            ttr::v1::InterpretResponse* response);
  absl::Status SayNow(const ttr::v1::SayRequest& request, ttr::v1::SayResponse* response);
};

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_DIALOGUE_SERVICE_H_
