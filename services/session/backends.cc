#include "services/session/backends.h"

namespace session {
namespace {

std::shared_ptr<grpc::Channel> ChannelTo(const std::string& address, int max_message_bytes) {
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(max_message_bytes);
  args.SetMaxSendMessageSize(max_message_bytes);
  // Spread calls over every address the name resolves to (a Kubernetes headless
  // Service lists one per replica); with one address it behaves like pick_first.
  args.SetLoadBalancingPolicyName("round_robin");
  return grpc::CreateCustomChannel(address, grpc::InsecureChannelCredentials(), args);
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
  b.captioning = ttr::v1::CaptioningService::NewStub(ChannelTo(a.captioning, a.max_message_bytes));
  b.language = ttr::v1::LanguageService::NewStub(ChannelTo(a.language, a.max_message_bytes));
  b.grounding = ttr::v1::GroundingService::NewStub(ChannelTo(a.grounding, a.max_message_bytes));
  b.dialogue = ttr::v1::DialogueService::NewStub(ChannelTo(a.dialogue, a.max_message_bytes));
  return b;
}

}  // namespace session
