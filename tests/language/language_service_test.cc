// The LanguageService RPCs against an in-process server on an OS-picked port,
// with the tiny models of tests/language/tiny_models.h.
#include "services/language/language_service.h"

#include <grpcpp/grpcpp.h>

#include <random>

#include "common/server.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "services/language/swi_params.h"
#include "tests/language/tiny_models.h"

namespace language {
namespace {

using ::testing::HasSubstr;

class LanguageServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto analyzer = testing::TinyAnalyzer();
    ASSERT_NE(analyzer, nullptr);
    service_ = std::make_unique<LanguageServiceImpl>(std::move(analyzer), DefaultClassWeights());
    common::ServerOptions options;
    options.address = "127.0.0.1:0";
    auto server = common::GrpcServer::Start(options, {service_.get()}, {"ttr.v1.LanguageService"});
    ASSERT_TRUE(server.ok()) << server.status();
    server_ = *std::move(server);
    stub_ = ttr::v1::LanguageService::NewStub(
        grpc::CreateChannel(server_->bound_address(), grpc::InsecureChannelCredentials()));
  }

  grpc::Status Annotate(const std::vector<std::string>& phrases, ttr::v1::AnnotateResponse* out,
                        bool with_vectors = false) {
    ttr::v1::AnnotateRequest request;
    for (const auto& p : phrases) request.add_phrases(p);
    request.set_with_vectors(with_vectors);
    grpc::ClientContext context;
    return stub_->Annotate(&context, request, out);
  }

  grpc::Status Parse(const std::string& text, ttr::v1::ParseInstructionResponse* out) {
    ttr::v1::ParseInstructionRequest request;
    request.set_text(text);
    grpc::ClientContext context;
    return stub_->ParseInstruction(&context, request, out);
  }

  std::unique_ptr<LanguageServiceImpl> service_;
  std::unique_ptr<common::GrpcServer> server_;
  std::unique_ptr<ttr::v1::LanguageService::Stub> stub_;
};

TEST_F(LanguageServiceTest, AnnotateReturnsOnePhrasePerInputInOrder) {
  ttr::v1::AnnotateResponse response;
  ASSERT_TRUE(Annotate({"a red cup on the table", "a blue mug"}, &response).ok());
  ASSERT_EQ(response.phrases_size(), 2);
  EXPECT_EQ(response.phrases(0).object_head(), "cup");
  EXPECT_EQ(response.phrases(0).landmark(), "table");
  ASSERT_EQ(response.phrases(0).attributes_size(), 1);
  EXPECT_EQ(response.phrases(0).attributes(0).text(), "red");
  EXPECT_EQ(response.phrases(0).attributes(0).kind(), ttr::v1::ATTRIBUTE_KIND_COLOUR);
  EXPECT_EQ(response.phrases(1).object_head(), "mug");
  EXPECT_EQ(response.phrases(0).class_vectors_size(), 0);
  ttr::v1::AnnotateResponse with_vectors;
  ASSERT_TRUE(Annotate({"a red cup"}, &with_vectors, true).ok());
  EXPECT_GT(with_vectors.phrases(0).class_vectors_size(), 0);
}

TEST_F(LanguageServiceTest, ParseInstructionReturnsTaskAndArguments) {
  ttr::v1::ParseInstructionResponse response;
  ASSERT_TRUE(Parse("take the mug from the table", &response).ok());
  EXPECT_EQ(response.task().type(), ttr::v1::TASK_TYPE_TAKING);
  ASSERT_EQ(response.task().arguments_size(), 2);
  EXPECT_EQ(response.task().arguments(0).role(), ttr::v1::ROLE_OBJECT);
  EXPECT_EQ(response.task().arguments(0).text(), "the mug");
  EXPECT_EQ(response.task().arguments(1).role(), ttr::v1::ROLE_SOURCE);
  EXPECT_EQ(response.task().tokens_size(), 6);
}

TEST_F(LanguageServiceTest, ParseInstructionDescribesEachArgumentWhenAsked) {
  ttr::v1::ParseInstructionResponse plain;
  ASSERT_TRUE(Parse("take the mug from the table", &plain).ok());
  EXPECT_EQ(plain.argument_descriptions_size(), 0);  // Only on request.

  ttr::v1::ParseInstructionRequest request;
  request.set_text("take the mug from the table");
  request.set_describe_arguments(true);
  ttr::v1::ParseInstructionResponse response;
  grpc::ClientContext context;
  ASSERT_TRUE(stub_->ParseInstruction(&context, request, &response).ok());
  ASSERT_EQ(response.argument_descriptions_size(), response.task().arguments_size());
  EXPECT_EQ(response.argument_descriptions(0).text(), "the mug");
  EXPECT_EQ(response.argument_descriptions(1).text(), "the table");  // "from" dropped.
  // Annotated exactly as Annotate with vectors annotates the same text.
  ttr::v1::AnnotateResponse annotated;
  ASSERT_TRUE(Annotate({"the table"}, &annotated, true).ok());
  EXPECT_EQ(response.argument_descriptions(1).SerializeAsString(),
            annotated.phrases(0).SerializeAsString());
}

TEST(ArgumentDescriptionTest, DropsOnlyALeadingPreposition) {
  EXPECT_EQ(language::ArgumentDescription("to the red chair"), "the red chair");
  EXPECT_EQ(language::ArgumentDescription("from  the kitchen"), "the kitchen");
  EXPECT_EQ(language::ArgumentDescription("the cup on the table"), "the cup on the table");
  EXPECT_EQ(language::ArgumentDescription("in"), "in");  // One word stays.
  EXPECT_EQ(language::ArgumentDescription(""), "");
}

TEST_F(LanguageServiceTest, EncodeUsesTheServedOrRequestedWeights) {
  ttr::v1::EncodeRequest request;
  request.add_phrases("a red cup");
  ttr::v1::EncodeResponse response;
  {
    grpc::ClientContext context;
    ASSERT_TRUE(stub_->Encode(&context, request, &response).ok());
  }
  EXPECT_EQ(response.dimension(), 4);
  ASSERT_EQ(response.vectors_size(), 1);
  // cup (1,0,0,0) * 1.0 + red (0,1,0,0) * 0.5 with the default weights.
  EXPECT_THAT(response.vectors(0).values(), ::testing::ElementsAre(1.0f, 0.5f, 0.0f, 0.0f));
  request.mutable_weights()->set_attribute(2.0f);
  response.Clear();
  {
    grpc::ClientContext context;
    ASSERT_TRUE(stub_->Encode(&context, request, &response).ok());
  }
  EXPECT_THAT(response.vectors(0).values(), ::testing::ElementsAre(1.0f, 2.0f, 0.0f, 0.0f));
  request.mutable_weights()->set_object(-1.0f);
  grpc::ClientContext context;
  grpc::Status s = stub_->Encode(&context, request, &response);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("weights.object"));
}

TEST_F(LanguageServiceTest, RejectsBadTextNamingTheField) {
  ttr::v1::ParseInstructionResponse response;
  grpc::Status s = Parse("", &response);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("text"));
  EXPECT_EQ(Parse("bring\x01 the cup", &response).error_code(),
            grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(Parse("bring the \xC3\x28 cup", &response).error_code(),
            grpc::StatusCode::INVALID_ARGUMENT);
  std::string huge;
  for (int i = 0; i < 10000; ++i) huge += "cup ";
  s = Parse(huge, &response);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("2000"));
  EXPECT_EQ(Parse(" ! ? ", &response).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
}

TEST_F(LanguageServiceTest, RejectsBadBatches) {
  ttr::v1::AnnotateResponse response;
  EXPECT_EQ(Annotate({}, &response).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  grpc::Status s = Annotate({"a cup", "bad \xFF byte"}, &response);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("phrases[1]"));
  s = Annotate({"a cup", ",,,"}, &response);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("phrases[1]"));
  EXPECT_EQ(Annotate(std::vector<std::string>(1025, "a cup"), &response).error_code(),
            grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_TRUE(Annotate(std::vector<std::string>(1024, "a cup"), &response).ok());
}

TEST_F(LanguageServiceTest, RandomBytesNeverCrashOrHang) {
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> len(0, 300), byte(0, 255), ascii(32, 126);
  int ok = 0, invalid = 0, other = 0;
  for (int i = 0; i < 300; ++i) {
    std::string text;
    const int n = len(rng);
    for (int k = 0; k < n; ++k) {
      text.push_back(static_cast<char>(i % 3 == 0 ? byte(rng) : ascii(rng)));
    }
    ttr::v1::ParseInstructionResponse parsed;
    ttr::v1::AnnotateResponse annotated;
    for (grpc::Status s : {Parse(text, &parsed), Annotate({text}, &annotated, true)}) {
      if (s.ok()) {
        ++ok;
      } else if (s.error_code() == grpc::StatusCode::INVALID_ARGUMENT) {
        ++invalid;
      } else {
        ++other;
      }
    }
  }
  EXPECT_EQ(other, 0);
  EXPECT_GT(ok, 0);
  EXPECT_GT(invalid, 0);
}

}  // namespace
}  // namespace language
