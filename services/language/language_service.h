// gRPC adapter for ttr.v1.LanguageService. Validates requests; the language
// models are not built yet, so valid requests get UNIMPLEMENTED. Thread-safe.
#ifndef TTR_SERVICES_LANGUAGE_LANGUAGE_SERVICE_H_
#define TTR_SERVICES_LANGUAGE_LANGUAGE_SERVICE_H_

#include "ttr/v1/language.grpc.pb.h"

namespace language {

class LanguageServiceImpl final : public ttr::v1::LanguageService::CallbackService {
 public:
  grpc::ServerUnaryReactor* ParseInstruction(grpc::CallbackServerContext* context,
                                             const ttr::v1::ParseInstructionRequest* request,
                                             ttr::v1::ParseInstructionResponse* response) override;
  grpc::ServerUnaryReactor* Annotate(grpc::CallbackServerContext* context,
                                     const ttr::v1::AnnotateRequest* request,
                                     ttr::v1::AnnotateResponse* response) override;
  grpc::ServerUnaryReactor* Encode(grpc::CallbackServerContext* context,
                                   const ttr::v1::EncodeRequest* request,
                                   ttr::v1::EncodeResponse* response) override;
};

}  // namespace language

#endif  // TTR_SERVICES_LANGUAGE_LANGUAGE_SERVICE_H_
