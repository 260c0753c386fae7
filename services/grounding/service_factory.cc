#include "services/grounding/service_factory.h"

#include "absl/flags/flag.h"
#include "absl/strings/str_cat.h"
#include "services/grounding/params.h"
#include "services/grounding/wordnet_lexicon.h"
#include "spdlog/spdlog.h"

ABSL_FLAG(std::string, grounding_params, "data/params/grounding.json",
          "Tuned grounding parameters (alpha, beta, class weights per variant). Env: TTR_GROUNDING_PARAMS");
ABSL_FLAG(bool, grounding_wordnet, true,
          "Match objects through WordNet synonyms and hypernyms (else the built-in table only). "
          "Env: TTR_GROUNDING_WORDNET");
ABSL_FLAG(int, grounding_hypernym_depth, 2,
          "WordNet hypernym levels that still name the same object (armchair -> chair). "
          "Env: TTR_GROUNDING_HYPERNYM_DEPTH");

ABSL_FLAG(std::string, grounding_vectors, "",
          "The language service's word vectors (GloVe text), to give class vectors to phrases "
          "sent without them (the session sends none); \"\" = "
          "$TTR_LANGUAGE_MODELS_DIR/vectors.txt, else build/models/vectors.txt; \"none\" = "
          "requests must carry class vectors. Env: TTR_GROUNDING_VECTORS");

namespace grounding {
namespace {

// The vectors --grounding_vectors names (the language service's by default).
absl::StatusOr<std::shared_ptr<const language::Embeddings>> VectorsFromFlags() {
  absl::StatusOr<std::shared_ptr<const language::Embeddings>> loaded =
      language::LoadServiceVectors(absl::GetFlag(FLAGS_grounding_vectors), "grounding_vectors");
  if (loaded.ok() && *loaded != nullptr) {
    spdlog::info("grounding: {} word vectors of dimension {}", (*loaded)->size(),
                 (*loaded)->dimension());
  }
  return loaded;
}

}  // namespace

absl::StatusOr<std::unique_ptr<GroundingServiceImpl>> NewServiceFromFlags(
    common::MetricRegistry* metrics, std::shared_ptr<const language::Embeddings> vectors) {
  if (vectors == nullptr) {
    absl::StatusOr<std::shared_ptr<const language::Embeddings>> read = VectorsFromFlags();
    if (!read.ok()) return read.status();
    vectors = *std::move(read);
  }
  const std::string path = absl::GetFlag(FLAGS_grounding_params);
  auto params = LoadParams(path);
  if (!params.ok()) {
    return absl::Status(params.status().code(),
                        absl::StrCat("--grounding_params: ", params.status().message()));
  }
  std::unique_ptr<Lexicon> lexicon;
  if (absl::GetFlag(FLAGS_grounding_wordnet)) {
    auto wordnet = lexicon::WordNet::Open();
    if (!wordnet.ok()) {
      return absl::Status(wordnet.status().code(),
                          absl::StrCat("--grounding_wordnet: ", wordnet.status().message()));
    }
    lexicon = std::make_unique<WordNetLexicon>(*std::move(wordnet),
                                               absl::GetFlag(FLAGS_grounding_hypernym_depth));
  } else {
    lexicon = std::make_unique<BuiltinLexicon>();
  }
  spdlog::info("grounding: params from {}", path);
  return std::make_unique<GroundingServiceImpl>(std::move(lexicon), *params, GrounderOptions{},
                                                metrics, GroundLimits{}, std::move(vectors));
}

}  // namespace grounding
