#include "services/session/backends.h"

#include "common/grpc_status.h"
#include "ttr/v1/captioning.grpc.pb.h"
#include "ttr/v1/dialogue.grpc.pb.h"
#include "ttr/v1/grounding.grpc.pb.h"
#include "ttr/v1/language.grpc.pb.h"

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

// The gRPC status of a finished call as the CallDone wants it.
std::function<void(grpc::Status)> Finish(CallDone done) {
  return [done = std::move(done)](grpc::Status status) { done(common::FromGrpcStatus(status)); };
}

class GrpcCaptioning final : public CaptioningBackend {
 public:
  explicit GrpcCaptioning(const std::shared_ptr<grpc::Channel>& channel)
      : stub_(ttr::v1::CaptioningService::NewStub(channel)) {}
  void Caption(CallContext* c, const ttr::v1::CaptionRequest* request,
               ttr::v1::CaptionResponse* response, CallDone done) override {
    stub_->async()->Caption(c->Grpc(), request, response, Finish(std::move(done)));
  }

 private:
  std::unique_ptr<ttr::v1::CaptioningService::Stub> stub_;
};

class GrpcLanguage final : public LanguageBackend {
 public:
  explicit GrpcLanguage(const std::shared_ptr<grpc::Channel>& channel)
      : stub_(ttr::v1::LanguageService::NewStub(channel)) {}
  void ParseInstruction(CallContext* c, const ttr::v1::ParseInstructionRequest* request,
                        ttr::v1::ParseInstructionResponse* response, CallDone done) override {
    stub_->async()->ParseInstruction(c->Grpc(), request, response, Finish(std::move(done)));
  }
  void Annotate(CallContext* c, const ttr::v1::AnnotateRequest* request,
                ttr::v1::AnnotateResponse* response, CallDone done) override {
    stub_->async()->Annotate(c->Grpc(), request, response, Finish(std::move(done)));
  }

 private:
  std::unique_ptr<ttr::v1::LanguageService::Stub> stub_;
};

class GrpcGrounding final : public GroundingBackend {
 public:
  explicit GrpcGrounding(const std::shared_ptr<grpc::Channel>& channel)
      : stub_(ttr::v1::GroundingService::NewStub(channel)) {}
  void Ground(CallContext* c, const ttr::v1::GroundRequest* request,
              ttr::v1::GroundResponse* response, CallDone done) override {
    stub_->async()->Ground(c->Grpc(), request, response, Finish(std::move(done)));
  }

 private:
  std::unique_ptr<ttr::v1::GroundingService::Stub> stub_;
};

class GrpcDialogue final : public DialogueBackend {
 public:
  explicit GrpcDialogue(const std::shared_ptr<grpc::Channel>& channel)
      : stub_(ttr::v1::DialogueService::NewStub(channel)) {}
  void Ask(CallContext* c, const ttr::v1::AskRequest* request, ttr::v1::AskResponse* response,
           CallDone done) override {
    stub_->async()->Ask(c->Grpc(), request, response, Finish(std::move(done)));
  }
  void Interpret(CallContext* c, const ttr::v1::InterpretRequest* request,
                 ttr::v1::InterpretResponse* response, CallDone done) override {
    stub_->async()->Interpret(c->Grpc(), request, response, Finish(std::move(done)));
  }
  void Say(CallContext* c, const ttr::v1::SayRequest* request, ttr::v1::SayResponse* response,
           CallDone done) override {
    stub_->async()->Say(c->Grpc(), request, response, Finish(std::move(done)));
  }

 private:
  std::unique_ptr<ttr::v1::DialogueService::Stub> stub_;
};

Backends OverChannels(const std::shared_ptr<grpc::Channel>& captioning,
                      const std::shared_ptr<grpc::Channel>& language,
                      const std::shared_ptr<grpc::Channel>& grounding,
                      const std::shared_ptr<grpc::Channel>& dialogue) {
  Backends b;
  b.captioning = std::make_unique<GrpcCaptioning>(captioning);
  b.language = std::make_unique<GrpcLanguage>(language);
  b.grounding = std::make_unique<GrpcGrounding>(grounding);
  b.dialogue = std::make_unique<GrpcDialogue>(dialogue);
  return b;
}

}  // namespace

Backends BackendsOverChannel(const std::shared_ptr<grpc::Channel>& channel) {
  return OverChannels(channel, channel, channel, channel);
}

Backends BackendsAt(const BackendAddresses& a) {
  return OverChannels(ChannelTo(a.captioning, a), ChannelTo(a.language, a),
                      ChannelTo(a.grounding, a), ChannelTo(a.dialogue, a));
}

}  // namespace session
