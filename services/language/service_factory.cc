#include "services/language/service_factory.h"

#include "absl/flags/flag.h"
#include "absl/strings/str_cat.h"
#include "services/language/swi_params.h"
#include "spdlog/spdlog.h"

ABSL_FLAG(std::string, language_models_dir, "build/models",
          "Directory with classes.crf, task.crf, args.crf and vectors.txt.");
ABSL_FLAG(std::string, language_vectors, "",
          "GloVe-format word vectors; \"\" = <language_models_dir>/vectors.txt.");
ABSL_FLAG(bool, language_use_link_grammar, false,
          "Add link-grammar parse features (needs the *-lg.crf models).");
ABSL_FLAG(int, language_cache_entries, 4096,
          "Entries of each of the Annotate and ParseInstruction caches (0 = off).");
ABSL_FLAG(std::string, language_swi_params, "data/params/grounding.json",
          "JSON params file with the SWI class weights (\"weights\").");

namespace language {

absl::StatusOr<std::unique_ptr<LanguageServiceImpl>> NewServiceFromFlags(
    common::MetricRegistry* metrics) {
  AnalyzerOptions options;
  options.models_dir = absl::GetFlag(FLAGS_language_models_dir);
  options.vectors_path = absl::GetFlag(FLAGS_language_vectors);
  options.use_link_grammar = absl::GetFlag(FLAGS_language_use_link_grammar);
  const int cache = absl::GetFlag(FLAGS_language_cache_entries);
  if (cache < 0) {
    return absl::InvalidArgumentError("--language_cache_entries: must be >= 0");
  }
  options.cache_entries = static_cast<size_t>(cache);
  absl::StatusOr<std::unique_ptr<Analyzer>> analyzer = Analyzer::Load(options);
  if (!analyzer.ok()) {
    return absl::Status(analyzer.status().code(),
                        absl::StrCat("--language_models_dir / --language_vectors: ",
                                     analyzer.status().message(),
                                     " (build them with scripts/models/10-language.sh)"));
  }
  const std::string params = absl::GetFlag(FLAGS_language_swi_params);
  ClassWeights weights = DefaultClassWeights();
  absl::StatusOr<ClassWeights> read = ReadClassWeights(params);
  if (read.ok()) {
    weights = *read;
  } else if (absl::IsNotFound(read.status())) {
    spdlog::warn("--language_swi_params: {} missing; using the default SWI weights "
                 "object=1 attribute=0.5 spatial_landmark=0.2 other=0.05", params);
  } else {
    return absl::InvalidArgumentError(
        absl::StrCat("--language_swi_params: ", read.status().message()));
  }
  spdlog::info("language: {} vectors of dimension {}, SWI weights {} {} {} {}",
               (*analyzer)->has_embeddings() ? (*analyzer)->embeddings().size() : 0,
               (*analyzer)->dimension(), weights[0], weights[1], weights[2], weights[3]);
  return std::make_unique<LanguageServiceImpl>(*std::move(analyzer), weights, metrics);
}

}  // namespace language
