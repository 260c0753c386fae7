// A small Analyzer trained in-process on a handful of hand-written phrases and
// instructions, with 4-dimensional embeddings, so tests do not depend on the
// artefacts in build/models. Builds in well under a second.
#ifndef TTR_TESTS_LANGUAGE_TINY_MODELS_H_
#define TTR_TESTS_LANGUAGE_TINY_MODELS_H_

#include <memory>
#include <string>
#include <vector>

#include "absl/strings/str_split.h"
#include "services/language/analyzer.h"
#include "services/language/corpus.h"

namespace language {
namespace testing {

// "a/other red/attribute cup/object" -> phrase.
inline LabelledPhrase Phrase(const std::string& spec) {
  LabelledPhrase p;
  for (absl::string_view item : absl::StrSplit(spec, ' ', absl::SkipEmpty())) {
    std::pair<std::string, std::string> wl = absl::StrSplit(item, '/');
    p.tokens.push_back(wl.first);
    p.labels.push_back(wl.second);
  }
  return p;
}

// "taking: take/O the/B-object cup/I-object" -> instruction.
inline LabelledInstruction Instruction(const std::string& spec) {
  LabelledInstruction p;
  std::pair<std::string, std::string> head = absl::StrSplit(spec, absl::MaxSplits(": ", 1));
  p.task = head.first;
  for (absl::string_view item : absl::StrSplit(head.second, ' ', absl::SkipEmpty())) {
    std::pair<std::string, std::string> wt = absl::StrSplit(item, '/');
    p.tokens.push_back(wt.first);
    p.tags.push_back(wt.second);
  }
  return p;
}

inline std::vector<LabelledPhrase> TinyPhrases() {
  std::vector<LabelledPhrase> v;
  for (const char* s : {
           "a/other red/attribute cup/object on/other the/other table/spatial_landmark",
           "a/other blue/attribute mug/object",
           "the/other white/attribute plastic/attribute bottle/object",
           "a/other red/attribute and/attribute white/attribute mug/object",
           "green/attribute cup/object near/other the/other sink/spatial_landmark",
           "a/other wooden/attribute chair/object",
           "the/other black/attribute lamp/object on/other the/other desk/spatial_landmark",
           "a/other small/attribute glass/object",
           "yellow/attribute plate/object in/other the/other cupboard/spatial_landmark",
           "a/other book/object on/other a/other shelf/spatial_landmark",
           "the/other cup/object is/other red/attribute",
           "a/other large/attribute gray/attribute sofa/object",
           "a/other bottle/object next/other to/other the/other fridge/spatial_landmark",
           "the/other striped/attribute towel/object",
           "a/other light/attribute blue/attribute vase/object",
           "an/other empty/attribute box/object under/other the/other bed/spatial_landmark",
       }) {
    v.push_back(Phrase(s));
  }
  return v;
}

inline std::vector<LabelledInstruction> TinyInstructions() {
  std::vector<LabelledInstruction> v;
  for (const char* s : {
           "bringing: bring/O me/B-beneficiary the/B-object red/I-object cup/I-object",
           "bringing: bring/O the/B-object book/I-object to/B-goal the/I-goal kitchen/I-goal",
           "bringing: please/O bring/O me/B-beneficiary a/B-object glass/I-object",
           "taking: take/O the/B-object mug/I-object from/B-source the/I-source table/I-source",
           "taking: take/O the/B-object bottle/I-object",
           "taking: grab/O the/B-object box/I-object from/B-source the/I-source shelf/I-source",
           "motion: go/O to/B-goal the/I-goal kitchen/I-goal",
           "motion: move/O to/B-goal the/I-goal bedroom/I-goal",
           "placing: put/O the/B-object cup/I-object on/B-goal the/I-goal table/I-goal",
           "placing: place/O the/B-object book/I-object in/B-goal the/I-goal box/I-goal",
           "searching: find/O the/B-object keys/I-object in/B-area the/I-area bedroom/I-area",
           "searching: look/O for/O the/B-object phone/I-object",
           "change_state: turn/O on/B-state the/B-device light/I-device",
           "change_state: switch/O off/B-state the/B-device tv/I-device",
           "check_state: check/O if/O the/B-object door/I-object is/O open/B-state",
           "check_state: check/O whether/O the/B-object oven/I-object is/O hot/B-state",
       }) {
    v.push_back(Instruction(s));
  }
  return v;
}

// Rows of a 4-d embedding: cup and mug close, lamp far from both.
inline std::vector<std::pair<std::string, std::vector<float>>> TinyVectors() {
  return {{"cup", {1, 0, 0, 0}},      {"mug", {0.9f, 0.1f, 0, 0}}, {"red", {0, 1, 0, 0}},
          {"table", {0, 0, 1, 0}},    {"lamp", {0, 0, 0, 1}},      {"the", {0.1f, 0.1f, 0.1f, 0.1f}},
          {"white", {0, 0.8f, 0.2f, 0}}, {"trash_can", {0.5f, 0, 0, 0.5f}}};
}

inline std::unique_ptr<Analyzer> TinyAnalyzer(AnalyzerOptions options = {}) {
  auto wordnet = WordNet::Open();
  if (!wordnet.ok()) return nullptr;
  auto fx = FeatureExtractor::Create(wordnet->get(), false);
  if (!fx.ok()) return nullptr;
  auto classes = TrainClassModel(**fx, TinyPhrases());
  auto task = TrainTaskModel(**fx, TinyInstructions());
  auto args = TrainArgModel(**fx, TinyInstructions());
  auto vectors = Embeddings::FromRows(4, TinyVectors());
  if (!classes.ok() || !task.ok() || !args.ok() || !vectors.ok()) return nullptr;
  auto analyzer = Analyzer::FromModels(options, *std::move(wordnet), *std::move(classes),
                                       *std::move(task), *std::move(args), *std::move(vectors));
  return analyzer.ok() ? *std::move(analyzer) : nullptr;
}

}  // namespace testing
}  // namespace language

#endif  // TTR_TESTS_LANGUAGE_TINY_MODELS_H_
