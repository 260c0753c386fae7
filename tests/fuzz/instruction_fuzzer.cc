// libFuzzer target for the language library's reading of an instruction
// (services/language/analyzer.h): Annotate and ParseInstruction with the trained
// CRFs, then the parse as the service sends it (language::ToProto). The models
// are loaded once from $TTR_MODELS (default build/models; the CTest passes the
// models dir); the word vectors are not loaded (Annotate without class vectors).
// Every input must end in a value or kInvalidArgument: no crash, no sanitizer report.
//   TTR_MODELS=build/models build-fuzz/tests/instruction_fuzzer tests/fuzz/corpus/instruction
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "absl/strings/string_view.h"
#include "services/language/analyzer.h"
#include "services/language/proto_convert.h"
#include "ttr/v1/common.pb.h"

namespace {

const language::Analyzer* analyzer = nullptr;

absl::StatusOr<std::unique_ptr<language::Analyzer>> LoadAnalyzer() {
  const char* env = std::getenv("TTR_MODELS");
  language::AnalyzerOptions options;
  options.models_dir = env != nullptr && *env != '\0' ? env : "build/models";
  options.cache_entries = 0;  // Every input is analysed, not looked up.
  auto wordnet = lexicon::WordNet::Open();
  if (!wordnet.ok()) return wordnet.status();
  auto classes = language::CrfModel::Load(options.models_dir + "/classes.crf");
  if (!classes.ok()) return classes.status();
  auto task = language::CrfModel::Load(options.models_dir + "/task.crf");
  if (!task.ok()) return task.status();
  auto args = language::CrfModel::Load(options.models_dir + "/args.crf");
  if (!args.ok()) return args.status();
  return language::Analyzer::FromModels(options, *std::move(wordnet), *std::move(classes),
                                        *std::move(task), *std::move(args),
                                        /*embeddings=*/nullptr);
}

void CheckStatus(const absl::Status& status) {
  if (!status.ok() && status.code() != absl::StatusCode::kInvalidArgument) {
    std::fprintf(stderr, "instruction_fuzzer: unexpected status %s\n", status.ToString().c_str());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  absl::StatusOr<std::unique_ptr<language::Analyzer>> loaded = LoadAnalyzer();
  if (!loaded.ok()) {
    std::fprintf(stderr, "instruction_fuzzer: %s (set TTR_MODELS)\n",
                 loaded.status().ToString().c_str());
    std::exit(1);
  }
  analyzer = loaded->release();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const absl::string_view text(reinterpret_cast<const char*>(data), size);
  absl::StatusOr<common::AnnotatedPhrase> phrase =
      analyzer->Annotate(text, /*with_vectors=*/false);
  CheckStatus(phrase.status());
  absl::StatusOr<language::ParsedInstruction> parsed = analyzer->ParseInstruction(text);
  CheckStatus(parsed.status());
  if (parsed.ok()) {
    ttr::v1::Task task;
    language::ToProto(*parsed, &task);
    for (const language::ArgumentSpan& a : parsed->arguments) {
      if (a.begin < 0 || a.begin > a.end || a.end > static_cast<int>(parsed->tokens.size())) {
        std::abort();
      }
      (void)language::ArgumentDescription(a.text);
    }
  }
  return 0;
}
