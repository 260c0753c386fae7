// ttr-stack's direct backends (services/stack/local_backends.h) over the real
// language, grounding and dialogue handlers with the built models: a scene
// grounded from annotations without class vectors (what the session sends now;
// grounding sums the shared word vectors) gets exactly the response that the
// same annotations with the language service's vectors got; errors keep their
// code and are named by the RPC; a passed deadline and a cancellation reach
// the handler as over gRPC.
#include "services/stack/local_backends.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include "absl/strings/str_cat.h"
#include "services/grounding/lexicon.h"
#include "services/grounding/params.h"
#include "services/language/swi_params.h"
#include "services/session/downstream_call.h"
#include "tests/session/distinct_scene.h"

namespace {

using session::Call;

std::string ModelsDir() {
  const char* build = std::getenv("TTR_BUILD_DIR");
  return std::string(build != nullptr ? build : "build") + "/models";
}

class LocalBackendsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    language::AnalyzerOptions options;
    options.models_dir = ModelsDir();
    auto analyzer = language::Analyzer::Load(options);
    ASSERT_TRUE(analyzer.ok()) << analyzer.status() << " (scripts/build_models.sh)";
    language_ =
        new language::LanguageServiceImpl(*std::move(analyzer), language::DefaultClassWeights());
    auto params = grounding::LoadParams("data/params/grounding.json");
    ASSERT_TRUE(params.ok()) << params.status();
    const language::Embeddings* vectors = &language_->analyzer().embeddings();
    grounding_ = new grounding::GroundingServiceImpl(
        std::make_unique<grounding::BuiltinLexicon>(), *params, grounding::GrounderOptions{},
        nullptr, grounding::GroundLimits{},
        std::shared_ptr<const language::Embeddings>(std::shared_ptr<void>(), vectors));
    dialogue_ = new dialogue::DialogueServiceImpl();
    backends_ =
        new session::Backends(stack::LocalBackends(nullptr, language_, grounding_, dialogue_));
  }
  static absl::Time Soon() { return absl::Now() + absl::Seconds(30); }

  // The scene's captions and `argument` annotated, with or without vectors.
  static ttr::v1::GroundRequest Request(const ttr::v1::Scene& scene, const std::string& argument,
                                        bool with_vectors) {
    ttr::v1::AnnotateRequest annotate;
    annotate.set_with_vectors(with_vectors);
    annotate.add_phrases(argument);
    for (const ttr::v1::Region& r : scene.regions().regions()) annotate.add_phrases(r.caption());
    ttr::v1::AnnotateResponse annotated;
    absl::Status s = Call("language.Annotate", backends_->language.get(),
                          &session::LanguageBackend::Annotate, annotate, &annotated, Soon());
    EXPECT_TRUE(s.ok()) << s;
    ttr::v1::GroundRequest ground;
    if (annotated.phrases_size() != annotate.phrases_size()) return ground;
    *ground.mutable_argument() = annotated.phrases(0);
    for (int i = 0; i < scene.regions().regions_size(); ++i) {
      ttr::v1::AnnotatedRegion* r = ground.add_regions();
      *r->mutable_region() = scene.regions().regions(i);
      *r->mutable_caption() = annotated.phrases(i + 1);
    }
    return ground;
  }

  static language::LanguageServiceImpl* language_;
  static grounding::GroundingServiceImpl* grounding_;
  static dialogue::DialogueServiceImpl* dialogue_;
  static session::Backends* backends_;
};

language::LanguageServiceImpl* LocalBackendsTest::language_ = nullptr;
grounding::GroundingServiceImpl* LocalBackendsTest::grounding_ = nullptr;
dialogue::DialogueServiceImpl* LocalBackendsTest::dialogue_ = nullptr;
session::Backends* LocalBackendsTest::backends_ = nullptr;

TEST_F(LocalBackendsTest, GroundingWithoutClassVectorsAnswersExactlyAsWithThem) {
  // 60 regions run inline, 400 on grounding's large-work thread; every variant.
  for (int regions : {60, 400}) {
    const ttr::v1::Scene scene = testing_util::DistinctCaptionScene(regions, 7 + regions);
    for (const char* argument : {"the red cup", "the small blue plastic bottle on the table"}) {
      ttr::v1::GroundRequest lean = Request(scene, argument, false);
      ttr::v1::GroundRequest full = Request(scene, argument, true);
      ASSERT_EQ(lean.regions_size(), regions);
      EXPECT_EQ(lean.argument().class_vectors_size(), 0);
      EXPECT_EQ(full.argument().class_vectors_size(), 4);
      EXPECT_LT(lean.ByteSizeLong() * 5, full.ByteSizeLong()) << "the vectors are most of it";
      std::cout << regions << " regions, '" << argument << "': GroundRequest "
                << lean.ByteSizeLong() << " bytes without class vectors, " << full.ByteSizeLong()
                << " with\n";
      for (const char* variant : {"ttr", "swi", "avg", "meteor"}) {
        lean.set_variant(variant);
        full.set_variant(variant);
        ttr::v1::GroundResponse from_lean, from_full;
        ASSERT_TRUE(Call("grounding.Ground", backends_->grounding.get(),
                         &session::GroundingBackend::Ground, lean, &from_lean, Soon())
                        .ok());
        ASSERT_TRUE(Call("grounding.Ground", backends_->grounding.get(),
                         &session::GroundingBackend::Ground, full, &from_full, Soon())
                        .ok());
        EXPECT_EQ(from_lean.SerializeAsString(), from_full.SerializeAsString())
            << regions << " regions, '" << argument << "', " << variant;
        EXPECT_GT(from_lean.trace_size(), 0);
      }
    }
  }
}

TEST_F(LocalBackendsTest, ParseInstructionDescribesWithoutVectorsWhenAsked) {
  ttr::v1::ParseInstructionRequest parse;
  parse.set_text("bring me the red cup from the kitchen");
  parse.set_describe_arguments(true);
  ttr::v1::ParseInstructionResponse with, without;
  ASSERT_TRUE(Call("language.ParseInstruction", backends_->language.get(),
                   &session::LanguageBackend::ParseInstruction, parse, &with, Soon())
                  .ok());
  parse.set_describe_without_vectors(true);
  ASSERT_TRUE(Call("language.ParseInstruction", backends_->language.get(),
                   &session::LanguageBackend::ParseInstruction, parse, &without, Soon())
                  .ok());
  ASSERT_GT(with.argument_descriptions_size(), 0);
  ASSERT_EQ(with.argument_descriptions_size(), without.argument_descriptions_size());
  for (int i = 0; i < with.argument_descriptions_size(); ++i) {
    EXPECT_EQ(with.argument_descriptions(i).class_vectors_size(), 4);
    EXPECT_EQ(without.argument_descriptions(i).class_vectors_size(), 0);
    ttr::v1::AnnotatedPhrase stripped = with.argument_descriptions(i);
    stripped.clear_class_vectors();
    EXPECT_EQ(stripped.SerializeAsString(), without.argument_descriptions(i).SerializeAsString());
  }
}

TEST_F(LocalBackendsTest, ErrorsKeepTheirCodeAndAreNamedByTheRpc) {
  ttr::v1::AnnotateRequest empty;
  ttr::v1::AnnotateResponse annotated;
  absl::Status s = Call("language.Annotate", backends_->language.get(),
                        &session::LanguageBackend::Annotate, empty, &annotated, Soon());
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(s.message(), "language.Annotate: phrases: must not be empty");
  ttr::v1::GroundRequest ground;
  ground.set_variant("nonsense");
  ground.mutable_argument()->set_text("the cup");
  ttr::v1::GroundResponse grounded;
  s = Call("grounding.Ground", backends_->grounding.get(), &session::GroundingBackend::Ground,
           ground, &grounded, Soon());
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(s.message().rfind("grounding.Ground: variant: 'nonsense'", 0), 0u) << s;
  // No captioning service was given: the session's own error, as for a missing stub.
  ttr::v1::CaptionRequest caption;
  ttr::v1::CaptionResponse captioned;
  s = Call("captioning.Caption", backends_->captioning.get(), &session::CaptioningBackend::Caption,
           caption, &captioned, Soon());
  EXPECT_EQ(s.code(), absl::StatusCode::kFailedPrecondition) << s;
  EXPECT_EQ(s.message(), "captioning.Caption: not connected");
}

TEST_F(LocalBackendsTest, APassedDeadlineAndACancellationReachTheHandler) {
  ttr::v1::AnnotateRequest annotate;
  for (int i = 0; i < 40; ++i) annotate.add_phrases(absl::StrCat("a red cup number ", i));
  ttr::v1::AnnotateResponse annotated;
  absl::Status s =
      Call("language.Annotate", backends_->language.get(), &session::LanguageBackend::Annotate,
           annotate, &annotated, absl::Now() - absl::Milliseconds(1));
  EXPECT_EQ(s.code(), absl::StatusCode::kDeadlineExceeded) << s;
  EXPECT_EQ(s.message(), "language.Annotate: Deadline Exceeded");
  EXPECT_EQ(annotated.phrases_size(), 0);
  // Cancelled before the handler looked: a large batch (on the large-batch pool)
  // stops at its first check, as over gRPC.
  session::CallContext context(Soon());
  session::CallEnd end;
  backends_->language->Annotate(&context, &annotate, &annotated, end.Done("language.Annotate"));
  context.Cancel();
  s = end.Wait();
  if (!s.ok()) {  // The pool may have run it before the cancel: then it simply succeeded.
    EXPECT_EQ(s.code(), absl::StatusCode::kCancelled) << s;
    EXPECT_NE(
        s.message().find("language.Annotate: Annotate: cancelled by the caller; stopped after"),
        std::string::npos)
        << s;
  }
  session::CallContext cancelled(Soon());
  cancelled.Cancel();
  session::CallEnd end2;
  ttr::v1::AnnotateResponse none;
  backends_->language->Annotate(&cancelled, &annotate, &none, end2.Done("language.Annotate"));
  s = end2.Wait();
  EXPECT_EQ(s.code(), absl::StatusCode::kCancelled) << s;
  EXPECT_EQ(none.phrases_size(), 0);
}

}  // namespace
