// The Ground RPC against an in-process server on an OS-picked port.
#include "services/grounding/grounding_service.h"

#include <cmath>
#include <limits>

#include <grpcpp/grpcpp.h>

#include "common/phrase_proto.h"
#include "common/server.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/grounding/phrase_builder.h"

namespace grounding {
namespace {

using grounding_test::Phrase;
using ::testing::HasSubstr;

class GroundingServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    GroundingParams p;
    p.alpha = 0.3f;
    p.beta = 0.5f;
    p.weights = {1.0f, 0.5f, 0.1f, 0.0f};
    ParamsByVariant params;
    params.fill(p);
    service_ = std::make_unique<GroundingServiceImpl>(std::make_unique<BuiltinLexicon>(), params);
    common::ServerOptions options;
    options.address = "127.0.0.1:0";
    auto server = common::GrpcServer::Start(options, {service_.get()}, {"ttr.v1.GroundingService"});
    ASSERT_TRUE(server.ok()) << server.status();
    server_ = *std::move(server);
    stub_ = ttr::v1::GroundingService::NewStub(grpc::CreateChannel(
        server_->bound_address(), grpc::InsecureChannelCredentials()));
  }
  void TearDown() override {
    if (server_) server_->Shutdown();
  }

  static void AddRegion(ttr::v1::GroundRequest* req, float x, float y, float w, float h,
                        const std::string& caption, const std::string& classes) {
    auto* r = req->add_regions();
    r->mutable_region()->mutable_box()->set_x(x);
    r->mutable_region()->mutable_box()->set_y(y);
    r->mutable_region()->mutable_box()->set_w(w);
    r->mutable_region()->mutable_box()->set_h(h);
    r->mutable_region()->set_caption(caption);
    r->mutable_region()->set_score(2.5f);
    common::ToProto(Phrase(caption, classes), r->mutable_caption());
  }

  grpc::Status Call(const ttr::v1::GroundRequest& req, ttr::v1::GroundResponse* resp) {
    grpc::ClientContext ctx;
    return stub_->Ground(&ctx, req, resp);
  }

  std::unique_ptr<GroundingServiceImpl> service_;
  std::unique_ptr<common::GrpcServer> server_;
  std::unique_ptr<ttr::v1::GroundingService::Stub> stub_;
};

TEST_F(GroundingServiceTest, GroundsAndMergesOverTheWire) {
  ttr::v1::GroundRequest req;
  common::ToProto(Phrase("the cup", "xo"), req.mutable_argument());
  AddRegion(&req, 10, 10, 100, 100, "a red cup", "xao");
  AddRegion(&req, 12, 8, 100, 104, "a plastic mug", "xao");
  AddRegion(&req, 400, 300, 50, 50, "a white wall", "xao");
  ttr::v1::GroundResponse resp;
  grpc::Status s = Call(req, &resp);
  ASSERT_TRUE(s.ok()) << s.error_message();
  EXPECT_EQ(resp.state(), ttr::v1::AMBIGUITY_STATE_IMA);
  EXPECT_EQ(resp.variant(), "ttr");
  EXPECT_EQ(resp.grounded_index(), -1);
  ASSERT_GE(resp.candidates_size(), 1);
  EXPECT_EQ(resp.candidates(0).region_indices_size(), 2);
  EXPECT_EQ(resp.candidates(0).attributes_size(), 2);
  EXPECT_TRUE(resp.candidates(0).matches_argument());
  bool merged = false;
  for (const auto& t : resp.trace()) merged |= t.action() == "merged";
  EXPECT_TRUE(merged);
}

TEST_F(GroundingServiceTest, VariantIsSelectableByName) {
  ttr::v1::GroundRequest req;
  common::ToProto(Phrase("the red cup", "xao"), req.mutable_argument());
  AddRegion(&req, 10, 10, 100, 100, "a red cup", "xao");
  req.set_variant("meteor");
  ttr::v1::GroundResponse resp;
  ASSERT_TRUE(Call(req, &resp).ok());
  EXPECT_EQ(resp.variant(), "meteor");
  EXPECT_EQ(resp.state(), ttr::v1::AMBIGUITY_STATE_NQ);
  EXPECT_EQ(resp.grounded_index(), 0);
  req.set_variant("bert");
  grpc::Status s = Call(req, &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("variant"));
}

TEST_F(GroundingServiceTest, ZeroRegionsIsNotFound) {
  ttr::v1::GroundRequest req;
  common::ToProto(Phrase("the red cup", "xao"), req.mutable_argument());
  ttr::v1::GroundResponse resp;
  ASSERT_TRUE(Call(req, &resp).ok());
  EXPECT_EQ(resp.state(), ttr::v1::AMBIGUITY_STATE_NF);
  EXPECT_EQ(resp.candidates_size(), 0);
}

TEST_F(GroundingServiceTest, RejectsBadRequestsNamingTheField) {
  struct Case {
    std::function<void(ttr::v1::GroundRequest*)> mutate;
    std::string field;
  };
  const std::vector<Case> cases = {
      {[](auto* r) { r->mutable_argument()->set_text(""); }, "argument.text"},
      {[](auto* r) { r->mutable_argument()->set_text("the \xff cup"); }, "argument.text"},
      {[](auto* r) { r->mutable_regions(0)->mutable_region()->mutable_box()->set_w(0); }, "regions[0].region.box"},
      {[](auto* r) { r->mutable_regions(0)->mutable_region()->mutable_box()->set_h(-3); }, "regions[0].region.box"},
      {[](auto* r) { r->mutable_regions(0)->mutable_region()->set_score(std::nanf("")); }, "regions[0].region.score"},
      {[](auto* r) {
         r->mutable_regions(0)->mutable_region()->set_score(std::numeric_limits<float>::infinity());
       }, "regions[0].region.score"},
      {[](auto* r) { r->mutable_regions(0)->mutable_region()->set_caption("caf\xc3"); }, "regions[0].region.caption"},
      {[](auto* r) { r->mutable_regions(0)->mutable_caption()->mutable_tokens(0)->set_text("\xc0\x80"); },
       "regions[0].caption.tokens[0].text"},
      {[](auto* r) { r->mutable_regions(0)->mutable_region()->set_caption(std::string(501, 'a')); },
       "regions[0].region.caption"},
  };
  for (const Case& c : cases) {
    ttr::v1::GroundRequest req;
    common::ToProto(Phrase("the red cup", "xao"), req.mutable_argument());
    AddRegion(&req, 10, 10, 100, 100, "a red cup", "xao");
    c.mutate(&req);
    ttr::v1::GroundResponse resp;
    grpc::Status s = Call(req, &resp);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << c.field;
    EXPECT_THAT(s.error_message(), HasSubstr(c.field));
  }
}

TEST_F(GroundingServiceTest, RejectsAnArgumentWithoutObject) {
  ttr::v1::GroundRequest req;
  common::ToProto(Phrase("the red one", "xax"), req.mutable_argument());
  AddRegion(&req, 10, 10, 100, 100, "a red cup", "xao");
  ttr::v1::GroundResponse resp;
  grpc::Status s = Call(req, &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("names no object"));
}

TEST_F(GroundingServiceTest, HandlesTenThousandRegionsAndRejectsMore) {
  ttr::v1::GroundRequest req;
  common::ToProto(Phrase("the red cup", "xao"), req.mutable_argument());
  for (int i = 0; i < 10000; ++i) {
    AddRegion(&req, static_cast<float>((i % 100) * 12), static_cast<float>((i / 100) * 12), 10, 10,
              i == 77 ? "a red cup" : "a white plate", "xao");
  }
  ttr::v1::GroundResponse resp;
  grpc::Status s = Call(req, &resp);
  ASSERT_TRUE(s.ok()) << s.error_message();
  EXPECT_EQ(resp.state(), ttr::v1::AMBIGUITY_STATE_NQ);
  AddRegion(&req, 0, 0, 10, 10, "a cup", "xo");
  s = Call(req, &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("exceeds the limit of 10000"));
}


// Captions sent without class vectors get them from the service's table; the
// table's sums are remembered per caption and checked against its words, so the
// same text annotated another way is summed again.
TEST(GroundingServiceVectorsTest, SumsVectorsForCaptionsSentWithoutThemOncePerAnnotation) {
  auto table = language::Embeddings::FromRows(
      2, {{"cup", {1.0f, 0.0f}}, {"red", {0.0f, 1.0f}}, {"a", {0.5f, 0.5f}}});
  ASSERT_TRUE(table.ok()) << table.status();
  GroundingParams p;
  p.alpha = -1.0f;  // Keep every caption: only the similarities are compared.
  p.beta = 0.5f;
  p.weights = {1.0f, 0.5f, 0.1f, 0.0f};
  ParamsByVariant params;
  params.fill(p);
  GroundingServiceImpl service(std::make_unique<BuiltinLexicon>(), params, {}, nullptr, {},
                               std::shared_ptr<const language::Embeddings>(std::move(*table)));
  auto ground = [&](const std::string& caption_classes) {
    ttr::v1::GroundRequest request;
    common::ToProto(Phrase("the red cup", "xao", /*with_vectors=*/false), request.mutable_argument());
    auto* r = request.add_regions();
    r->mutable_region()->mutable_box()->set_w(10);
    r->mutable_region()->mutable_box()->set_h(10);
    r->mutable_region()->set_caption("a red cup");
    common::ToProto(Phrase("a red cup", caption_classes, /*with_vectors=*/false), r->mutable_caption());
    ttr::v1::GroundResponse response;
    absl::Status status = absl::UnknownError("not done");
    service.Ground(common::Stop(), request, &response, [&](absl::Status s) { status = s; });
    EXPECT_TRUE(status.ok()) << status;
    return response.trace_size() > 0 ? response.trace(0).similarity() : -9.0f;
  };
  const float first = ground("xao");
  EXPECT_GT(first, 0.99f);  // Attribute "red" and object "cup", as the argument.
  EXPECT_EQ(ground("xao"), first);  // Remembered: the same sums.
  // "red" as an object and "cup" as an attribute: other sums, another similarity.
  EXPECT_LT(ground("xoa"), first - 0.1f);
}

}  // namespace
}  // namespace grounding
