#include "services/session/backends.h"

namespace session {
namespace {

std::shared_ptr<grpc::Channel> ChannelTo(const std::string& address, const BackendAddresses& a) {
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(a.max_message_bytes);
  args.SetMaxSendMessageSize(a.max_message_bytes);
  // Spread calls over every address the name resolves to (a Kubernetes headless
  // Service lists one per replica); with one address it behaves like pick_first.
  args.SetLoadBalancingPolicyName("round_robin");
  std::shared_ptr<grpc::ChannelCredentials> credentials = grpc::InsecureChannelCredentials();
  if (!a.tls_root_certs_pem.empty()) {
    grpc::SslCredentialsOptions ssl;
    ssl.pem_root_certs = a.tls_root_certs_pem;
    credentials = grpc::SslCredentials(ssl);
    if (!a.token.empty()) {
      credentials = grpc::CompositeChannelCredentials(credentials,
                                                      grpc::AccessTokenCredentials(a.token));
    }
  }
  return grpc::CreateCustomChannel(address, credentials, args);
}

}  // namespace

Backends BackendsOverChannel(const std::shared_ptr<grpc::Channel>& channel) {
  Backends b;
  b.captioning = ttr::v1::CaptioningService::NewStub(channel);
  b.language = ttr::v1::LanguageService::NewStub(channel);
  b.grounding = ttr::v1::GroundingService::NewStub(channel);
  b.dialogue = ttr::v1::DialogueService::NewStub(channel);
  return b;
}

Backends BackendsAt(const BackendAddresses& a) {
  Backends b;
  b.captioning = ttr::v1::CaptioningService::NewStub(ChannelTo(a.captioning, a));
  b.language = ttr::v1::LanguageService::NewStub(ChannelTo(a.language, a));
  b.grounding = ttr::v1::GroundingService::NewStub(ChannelTo(a.grounding, a));
  b.dialogue = ttr::v1::DialogueService::NewStub(ChannelTo(a.dialogue, a));
  return b;
}

}  // namespace session
