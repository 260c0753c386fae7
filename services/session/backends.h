// Stubs of the four services the session service orchestrates. In ttr-stack they
// share one in-process channel; separately started, each has its own address.
#ifndef TTR_SERVICES_SESSION_BACKENDS_H_
#define TTR_SERVICES_SESSION_BACKENDS_H_

#include <memory>
#include <string>

#include <grpcpp/grpcpp.h>

#include "ttr/v1/captioning.grpc.pb.h"
#include "ttr/v1/dialogue.grpc.pb.h"
#include "ttr/v1/grounding.grpc.pb.h"
#include "ttr/v1/language.grpc.pb.h"

namespace session {

struct Backends {
  std::unique_ptr<ttr::v1::CaptioningService::Stub> captioning;
  std::unique_ptr<ttr::v1::LanguageService::Stub> language;
  std::unique_ptr<ttr::v1::GroundingService::Stub> grounding;
  std::unique_ptr<ttr::v1::DialogueService::Stub> dialogue;
};

// All four stubs over one channel (the embedded stack).
Backends BackendsOverChannel(const std::shared_ptr<grpc::Channel>& channel);

struct BackendAddresses {
  std::string captioning;  // HOST:PORT of ttr.v1.CaptioningService.
  std::string language;    // HOST:PORT of ttr.v1.LanguageService.
  std::string grounding;   // HOST:PORT of ttr.v1.GroundingService.
  std::string dialogue;    // HOST:PORT of ttr.v1.DialogueService.
  // Send and receive limit of the channels (--internal_max_message_bytes). Default 128 MiB.
  int max_message_bytes = 128 << 20;
  // PEM roots to check the services' TLS certificates; "" (default) = plaintext.
  std::string tls_root_certs_pem;
  // Bearer token (a `service` grant, common/authorization.h) sent on every call
  // when TLS is on; "" (default) = none.
  std::string token;
};

// One channel per address (separately started services): plaintext, or TLS with
// the token when tls_root_certs_pem is set.
Backends BackendsAt(const BackendAddresses& addresses);

}  // namespace session

#endif  // TTR_SERVICES_SESSION_BACKENDS_H_
