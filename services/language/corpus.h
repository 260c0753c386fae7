// The language corpora in the DESIGN.md section 4 formats (labelled phrases,
// instructions with BIO tags), their conversion to CRF training examples, and
// training of the three models with the settings the project ships. Shared by
// the trainer (tools/language) and ttr-eval (cross-validation). Pure functions
// over a FeatureExtractor (thread-safe).
#ifndef TTR_SERVICES_LANGUAGE_CORPUS_H_
#define TTR_SERVICES_LANGUAGE_CORPUS_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "nlohmann/json.hpp"
#include "services/language/crf.h"
#include "services/language/features.h"

namespace language {

struct LabelledPhrase {
  std::vector<std::string> tokens;
  std::vector<std::string> labels;  // object, attribute, spatial_landmark, other.
  int scene = -1;                   // The optional "scene" (e.g. a VG image_id); -1 when absent.
};

struct LabelledInstruction {
  std::vector<std::string> tokens;
  std::string task;
  std::vector<std::string> tags;  // BIO over roles.
};

// The seven task types and the roles, in report order.
const std::vector<std::string>& TaskTypes();
const std::vector<std::string>& Roles();

// kInvalidArgument naming the problem (missing field, length mismatch, unknown
// label or task, malformed BIO tag, empty or non-string token, a "scene" that is
// not a non-negative integer).
absl::StatusOr<LabelledPhrase> PhraseFromJson(const nlohmann::json& item);
absl::StatusOr<LabelledInstruction> InstructionFromJson(const nlohmann::json& item);

// Reads a whole JSONL file; malformed lines are described in `warnings`
// ("<path>:<line>: <message>") and skipped. kNotFound when unreadable.
absl::StatusOr<std::vector<LabelledPhrase>> ReadPhrases(const std::string& path,
                                                        std::vector<std::string>* warnings);
absl::StatusOr<std::vector<LabelledInstruction>> ReadInstructions(
    const std::string& path, std::vector<std::string>* warnings);

// Training options the project ships for each model.
CrfTrainOptions ClassModelOptions();
CrfTrainOptions TaskModelOptions();
CrfTrainOptions ArgModelOptions();

absl::StatusOr<CrfModel> TrainClassModel(const FeatureExtractor& fx,
                                         const std::vector<LabelledPhrase>& data,
                                         const CrfTrainOptions& options = ClassModelOptions());
absl::StatusOr<CrfModel> TrainTaskModel(const FeatureExtractor& fx,
                                        const std::vector<LabelledInstruction>& data);
absl::StatusOr<CrfModel> TrainArgModel(const FeatureExtractor& fx,
                                       const std::vector<LabelledInstruction>& data);

// Predictions of the models on tokens (lowercased by the caller). The
// analyzer and the evaluation share these so they cannot drift apart.
struct InstructionPrediction {
  std::string task;
  float task_confidence = 0;
  std::vector<std::string> tags;    // BIO per token.
  std::vector<float> confidence;    // Marginal of each tag.
};
CrfDecoding PredictClasses(const FeatureExtractor& fx, const CrfModel& classes,
                           const std::vector<TokenInfo>& tokens);
InstructionPrediction PredictInstruction(const FeatureExtractor& fx, const CrfModel& task,
                                         const CrfModel& args,
                                         const std::vector<TokenInfo>& tokens);

// Argument spans (role, begin, end) of a BIO tag sequence; a stray I-x opens a span.
struct Span {
  std::string role;
  int begin = 0, end = 0;
  bool operator==(const Span& o) const {
    return role == o.role && begin == o.begin && end == o.end;
  }
};
std::vector<Span> SpansFromTags(const std::vector<std::string>& tags);

}  // namespace language

#endif  // TTR_SERVICES_LANGUAGE_CORPUS_H_
