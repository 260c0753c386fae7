#include "services/language/corpus.h"

#include <algorithm>
#include <fstream>
#include <limits>

#include "absl/strings/str_cat.h"
#include "common/phrase.h"

namespace language {
namespace {

absl::Status ReadStrings(const nlohmann::json& item, const char* field,
                         std::vector<std::string>* out) {
  if (!item.is_object() || !item.contains(field) || !item[field].is_array()) {
    return absl::InvalidArgumentError(absl::StrCat(field, ": missing or not an array"));
  }
  for (const auto& v : item[field]) {
    if (!v.is_string() || v.get<std::string>().empty()) {
      return absl::InvalidArgumentError(absl::StrCat(field, ": entries must be non-empty strings"));
    }
    out->push_back(v.get<std::string>());
  }
  if (out->empty()) return absl::InvalidArgumentError(absl::StrCat(field, ": empty"));
  return absl::OkStatus();
}

template <typename T, typename Fn>
absl::StatusOr<std::vector<T>> ReadLines(const std::string& path, std::vector<std::string>* warnings,
                                         Fn parse) {
  std::ifstream in(path);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot open ", path));
  std::vector<T> out;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    nlohmann::json item = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    absl::StatusOr<T> value = item.is_discarded()
                                  ? absl::StatusOr<T>(absl::InvalidArgumentError("malformed JSON"))
                                  : parse(item);
    if (!value.ok()) {
      if (warnings) {
        warnings->push_back(absl::StrCat(path, ":", number, ": ", value.status().message()));
      }
      continue;
    }
    out.push_back(*std::move(value));
  }
  return out;
}

std::vector<TokenInfo> Analyze(const FeatureExtractor& fx, std::vector<std::string> tokens) {
  for (std::string& t : tokens) {
    for (char& c : t) {
      if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    }
  }
  return fx.Analyze(tokens);
}

}  // namespace

const std::vector<std::string>& TaskTypes() {
  static const auto* v = new std::vector<std::string>{
      "bringing", "change_state", "check_state", "motion", "placing", "searching", "taking"};
  return *v;
}

const std::vector<std::string>& Roles() {
  static const auto* v = new std::vector<std::string>{"object", "beneficiary", "source", "goal",
                                                      "device", "state",       "area"};
  return *v;
}

absl::StatusOr<LabelledPhrase> PhraseFromJson(const nlohmann::json& item) {
  LabelledPhrase p;
  if (absl::Status s = ReadStrings(item, "tokens", &p.tokens); !s.ok()) return s;
  if (absl::Status s = ReadStrings(item, "labels", &p.labels); !s.ok()) return s;
  if (p.tokens.size() != p.labels.size()) {
    return absl::InvalidArgumentError(absl::StrCat("labels: ", p.labels.size(), " labels for ",
                                                   p.tokens.size(), " tokens"));
  }
  for (const std::string& l : p.labels) {
    common::SemanticClass c;
    if (!common::ParseSemanticClass(l, &c)) {
      return absl::InvalidArgumentError(absl::StrCat("labels: unknown class '", l, "'"));
    }
  }
  if (auto scene = item.find("scene"); scene != item.end()) {
    if (!scene->is_number_integer() || scene->get<int64_t>() < 0 ||
        scene->get<int64_t>() > std::numeric_limits<int>::max()) {
      return absl::InvalidArgumentError("scene: not a non-negative integer");
    }
    p.scene = scene->get<int>();
  }
  return p;
}

absl::StatusOr<LabelledInstruction> InstructionFromJson(const nlohmann::json& item) {
  LabelledInstruction p;
  if (absl::Status s = ReadStrings(item, "tokens", &p.tokens); !s.ok()) return s;
  if (absl::Status s = ReadStrings(item, "tags", &p.tags); !s.ok()) return s;
  if (!item.contains("task") || !item["task"].is_string()) {
    return absl::InvalidArgumentError("task: missing or not a string");
  }
  p.task = item["task"].get<std::string>();
  if (std::find(TaskTypes().begin(), TaskTypes().end(), p.task) == TaskTypes().end()) {
    return absl::InvalidArgumentError(absl::StrCat("task: unknown task type '", p.task, "'"));
  }
  if (p.tokens.size() != p.tags.size()) {
    return absl::InvalidArgumentError(
        absl::StrCat("tags: ", p.tags.size(), " tags for ", p.tokens.size(), " tokens"));
  }
  for (const std::string& t : p.tags) {
    if (t == "O") continue;
    const bool bio = t.size() > 2 && (t[0] == 'B' || t[0] == 'I') && t[1] == '-';
    if (!bio || std::find(Roles().begin(), Roles().end(), t.substr(2)) == Roles().end()) {
      return absl::InvalidArgumentError(absl::StrCat("tags: malformed tag '", t, "'"));
    }
  }
  return p;
}

absl::StatusOr<std::vector<LabelledPhrase>> ReadPhrases(const std::string& path,
                                                        std::vector<std::string>* warnings) {
  return ReadLines<LabelledPhrase>(path, warnings, PhraseFromJson);
}

absl::StatusOr<std::vector<LabelledInstruction>> ReadInstructions(
    const std::string& path, std::vector<std::string>* warnings) {
  return ReadLines<LabelledInstruction>(path, warnings, InstructionFromJson);
}

CrfTrainOptions ClassModelOptions() {
  CrfTrainOptions o;
  o.l2 = 1.0;
  o.max_iterations = 150;
  return o;
}
CrfTrainOptions TaskModelOptions() {
  CrfTrainOptions o;
  o.l2 = 1.0;
  o.max_iterations = 200;
  return o;
}
CrfTrainOptions ArgModelOptions() {
  CrfTrainOptions o;
  o.l2 = 1.0;
  o.max_iterations = 150;
  return o;
}

absl::StatusOr<CrfModel> TrainClassModel(const FeatureExtractor& fx,
                                         const std::vector<LabelledPhrase>& data,
                                         const CrfTrainOptions& options) {
  std::vector<CrfExample> examples;
  for (const LabelledPhrase& p : data) {
    examples.push_back({fx.ClassFeatures(Analyze(fx, p.tokens)), p.labels});
  }
  return CrfModel::Train(examples, options);
}

absl::StatusOr<CrfModel> TrainTaskModel(const FeatureExtractor& fx,
                                        const std::vector<LabelledInstruction>& data) {
  std::vector<CrfExample> examples;
  for (const LabelledInstruction& p : data) {
    examples.push_back({fx.SentenceFeatures(Analyze(fx, p.tokens)), {p.task}});
  }
  return CrfModel::Train(examples, TaskModelOptions());
}

absl::StatusOr<CrfModel> TrainArgModel(const FeatureExtractor& fx,
                                       const std::vector<LabelledInstruction>& data) {
  std::vector<CrfExample> examples;
  for (const LabelledInstruction& p : data) {
    FeatureSequence f = fx.TokenFeatures(Analyze(fx, p.tokens));
    for (auto& row : f) row.push_back("t=" + p.task);
    examples.push_back({std::move(f), p.tags});
  }
  return CrfModel::Train(examples, ArgModelOptions());
}

CrfDecoding PredictClasses(const FeatureExtractor& fx, const CrfModel& classes,
                           const std::vector<TokenInfo>& tokens) {
  return classes.Decode(fx.ClassFeatures(tokens));
}

InstructionPrediction PredictInstruction(const FeatureExtractor& fx, const CrfModel& task,
                                         const CrfModel& args,
                                         const std::vector<TokenInfo>& tokens) {
  InstructionPrediction out;
  if (tokens.empty() || task.num_labels() == 0 || args.num_labels() == 0) return out;
  const CrfDecoding t = task.Decode(fx.SentenceFeatures(tokens));
  out.task = task.label_name(t.labels[0]);
  out.task_confidence = t.confidence[0];
  FeatureSequence features = fx.TokenFeatures(tokens);
  for (auto& f : features) f.push_back("t=" + out.task);
  const CrfDecoding a = args.Decode(features);
  for (size_t i = 0; i < tokens.size(); ++i) out.tags.push_back(args.label_name(a.labels[i]));
  out.confidence = a.confidence;
  return out;
}

std::vector<Span> SpansFromTags(const std::vector<std::string>& tags) {
  std::vector<Span> out;
  const int n = static_cast<int>(tags.size());
  for (int i = 0; i < n;) {
    const std::string& tag = tags[i];
    if (tag.size() < 3 || (tag[0] != 'B' && tag[0] != 'I')) {
      ++i;
      continue;
    }
    const std::string role = tag.substr(2);
    int j = i + 1;
    while (j < n && tags[j] == "I-" + role) ++j;
    out.push_back({role, i, j});
    i = j;
  }
  return out;
}

}  // namespace language
