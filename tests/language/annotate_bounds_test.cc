// Annotate's bounds: large batches run on their own pool (a busy pool never
// delays small batches), a full queue answers RESOURCE_EXHAUSTED "busy ... retry
// after" with a retry-after-ms trailer, and a batch whose caller's deadline
// passed stops without annotating (counted). The test holds the pool's only
// thread, so nothing depends on timing.
#include <future>

#include <grpcpp/grpcpp.h>

#include "absl/synchronization/notification.h"
#include "common/server.h"
#include "common/worker_pool.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "services/language/language_service.h"
#include "services/language/swi_params.h"
#include "tests/language/tiny_models.h"

namespace language {
namespace {

class AnnotateBoundsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto analyzer = testing::TinyAnalyzer();
    ASSERT_NE(analyzer, nullptr);
    AnnotateLimits limits;
    limits.inline_phrases = 4;
    limits.max_queued_large_batches = 2;
    service_ = std::make_unique<LanguageServiceImpl>(std::move(analyzer), DefaultClassWeights(),
                                                     /*metrics=*/nullptr, limits, &pool_);
    common::ServerOptions options;
    options.address = "127.0.0.1:0";
    auto server = common::GrpcServer::Start(options, {service_.get()}, {"ttr.v1.LanguageService"});
    ASSERT_TRUE(server.ok()) << server.status();
    server_ = *std::move(server);
    stub_ = ttr::v1::LanguageService::NewStub(
        grpc::CreateChannel(server_->bound_address(), grpc::InsecureChannelCredentials()));
    // The pool's one thread waits until the test lets it go.
    ASSERT_TRUE(pool_.Submit([this] { release_.WaitForNotification(); }));
    while (pool_.queued() > 0) absl::SleepFor(absl::Milliseconds(1));  // The thread took it.
  }
  void TearDown() override {
    if (!release_.HasBeenNotified()) release_.Notify();
    server_->Shutdown();
  }

  grpc::Status Annotate(int phrases, absl::Duration deadline, std::string* retry_after = nullptr) {
    ttr::v1::AnnotateRequest request;
    for (int i = 0; i < phrases; ++i) request.add_phrases("a red cup number " + std::to_string(i));
    ttr::v1::AnnotateResponse response;
    grpc::ClientContext context;
    context.set_deadline(absl::ToChronoTime(absl::Now() + deadline));
    grpc::Status s = stub_->Annotate(&context, request, &response);
    if (s.ok() && response.phrases_size() != phrases) return grpc::Status(grpc::StatusCode::INTERNAL, "count");
    if (retry_after != nullptr) {
      auto it = context.GetServerTrailingMetadata().find("retry-after-ms");
      if (it != context.GetServerTrailingMetadata().end()) {
        retry_after->assign(it->second.data(), it->second.size());
      }
    }
    return s;
  }

  common::WorkerPool pool_{1, 2};  // One thread (the test's blocker runs on it), 2 queued batches.
  absl::Notification release_;
  std::unique_ptr<LanguageServiceImpl> service_;
  std::unique_ptr<common::GrpcServer> server_;
  std::unique_ptr<ttr::v1::LanguageService::Stub> stub_;
};

TEST_F(AnnotateBoundsTest, SmallBatchesRunWhileLargeOnesWaitAndAFullQueueIsBusy) {
  // Two large batches wait for the held thread (the second fills the queue).
  auto first = std::async(std::launch::async, [&] { return Annotate(50, absl::Seconds(60)); });
  auto second = std::async(std::launch::async, [&] { return Annotate(50, absl::Seconds(60)); });
  const absl::Time until = absl::Now() + absl::Seconds(20);
  while (pool_.queued() < 2 && absl::Now() < until) absl::SleepFor(absl::Milliseconds(5));
  ASSERT_EQ(pool_.queued(), 2);
  std::string retry_after;
  const grpc::Status busy = Annotate(50, absl::Seconds(60), &retry_after);
  EXPECT_EQ(busy.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_EQ(busy.error_message(),
            "Annotate: busy: 2 batches of more than 4 phrases are already waiting; retry after "
            "200 ms");
  EXPECT_EQ(retry_after, "200");
  EXPECT_EQ(service_->annotates_refused(), 1);
  // Small batches do not wait for the large ones.
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(Annotate(3, absl::Seconds(10)).ok());
  release_.Notify();
  EXPECT_TRUE(first.get().ok());
  EXPECT_TRUE(second.get().ok());
  EXPECT_EQ(service_->annotates_abandoned(), 0);
}

TEST_F(AnnotateBoundsTest, ABatchWhoseCallerGaveUpIsNotAnnotated) {
  const grpc::Status late = Annotate(50, absl::Milliseconds(200));
  EXPECT_EQ(late.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  release_.Notify();
  const absl::Time until = absl::Now() + absl::Seconds(20);
  while (service_->annotates_abandoned() < 1 && absl::Now() < until) {
    absl::SleepFor(absl::Milliseconds(10));
  }
  EXPECT_EQ(service_->annotates_abandoned(), 1);
}

}  // namespace
}  // namespace language
