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

namespace grounding {

absl::StatusOr<std::unique_ptr<GroundingServiceImpl>> NewServiceFromFlags(
    common::MetricRegistry* metrics) {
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
                                                metrics);
}

}  // namespace grounding
