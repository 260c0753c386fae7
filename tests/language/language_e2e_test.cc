// The language RPCs served by the ttr-language binary and by ttr-stack with
// the default models of the build ($TTR_BUILD_DIR/models, built by
// scripts/models/10-language.sh).
#include <grpcpp/grpcpp.h>

#include <cstdlib>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/common/subprocess.h"
#include "ttr/v1/language.grpc.pb.h"

namespace {

using testing_util::StartServer;

std::string ModelsFlag() {
  const char* build = std::getenv("TTR_BUILD_DIR");
  return std::string("--language_models_dir=") + (build ? build : "build") + "/models";
}

void CheckServes(const std::string& address) {
  auto stub = ttr::v1::LanguageService::NewStub(
      grpc::CreateChannel(address, grpc::InsecureChannelCredentials()));
  {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(20));
    ttr::v1::ParseInstructionRequest request;
    request.set_text("bring me the red cup from the kitchen");
    ttr::v1::ParseInstructionResponse response;
    grpc::Status s = stub->ParseInstruction(&context, request, &response);
    ASSERT_TRUE(s.ok()) << s.error_message();
    EXPECT_EQ(response.task().type(), ttr::v1::TASK_TYPE_BRINGING);
    bool has_object = false;
    for (const auto& a : response.task().arguments()) {
      if (a.role() == ttr::v1::ROLE_OBJECT) {
        has_object = true;
        EXPECT_EQ(a.text(), "the red cup");
      }
    }
    EXPECT_TRUE(has_object);
  }
  {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(20));
    ttr::v1::AnnotateRequest request;
    request.add_phrases("a red and white mug on the table");
    ttr::v1::AnnotateResponse response;
    grpc::Status s = stub->Annotate(&context, request, &response);
    ASSERT_TRUE(s.ok()) << s.error_message();
    ASSERT_EQ(response.phrases_size(), 1);
    EXPECT_EQ(response.phrases(0).object_head(), "mug");
    EXPECT_EQ(response.phrases(0).landmark(), "table");
    ASSERT_GE(response.phrases(0).attributes_size(), 1);
    EXPECT_EQ(response.phrases(0).attributes(0).text(), "red and white");
  }
  {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(20));
    ttr::v1::EncodeRequest request;
    request.add_phrases("a sofa");
    request.add_phrases("a couch");
    request.add_phrases("a cup");
    ttr::v1::EncodeResponse response;
    grpc::Status s = stub->Encode(&context, request, &response);
    ASSERT_TRUE(s.ok()) << s.error_message();
    ASSERT_EQ(response.vectors_size(), 3);
    EXPECT_GT(response.dimension(), 0);
    auto cosine = [&](int a, int b) {
      double dot = 0, na = 0, nb = 0;
      for (int i = 0; i < response.dimension(); ++i) {
        const double x = response.vectors(a).values(i), y = response.vectors(b).values(i);
        dot += x * y;
        na += x * x;
        nb += y * y;
      }
      return dot / std::sqrt(na * nb);
    };
    EXPECT_GT(cosine(0, 1), cosine(0, 2));  // sofa is closer to couch than to cup.
    EXPECT_GT(cosine(0, 1), 0.8);
  }
}

TEST(LanguageE2eTest, LanguageServerServesTheRpcs) {
  auto server = StartServer("ttr-language", {ModelsFlag()});
  ASSERT_TRUE(server.ok()) << server.status();
  CheckServes(server->address());
}

TEST(LanguageE2eTest, StackServesTheRpcs) {
  auto server = StartServer("ttr-stack", {ModelsFlag()});
  ASSERT_TRUE(server.ok()) << server.status();
  CheckServes(server->address());
}

}  // namespace
