// The language layer as a library (no gRPC): tokenisation, WordNet lemmas,
// parse-style features, the three CRFs (semantic classes, task type, argument
// spans), word embeddings and the per-class vector sums that SWI needs
// (DESIGN.md section 3). Load once; thread-safe after Load (Annotate results
// are cached in a bounded, mutex-guarded cache keyed by text).
//
//   language::AnalyzerOptions options;           // models under build/models
//   TTR_ASSIGN_OR_RETURN(auto analyzer, language::Analyzer::Load(options));
//   TTR_ASSIGN_OR_RETURN(common::AnnotatedPhrase p, analyzer->Annotate("a red cup"));
//   // p.object_head == "cup", p.attributes == {{"red", kColour}}
//   std::vector<float> v = language::Swi(p, {1.0f, 0.5f, 0.2f, 0.05f});
#ifndef TTR_SERVICES_LANGUAGE_ANALYZER_H_
#define TTR_SERVICES_LANGUAGE_ANALYZER_H_

#include <array>
#include <list>
#include <memory>
#include <string>
#include <vector>

#include "absl/container/flat_hash_map.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "absl/synchronization/mutex.h"
#include "common/lru_cache.h"
#include "common/phrase.h"
#include "services/language/crf.h"
#include "services/language/embeddings.h"
#include "services/language/features.h"
#include "lexicon/wordnet.h"

namespace language {

using lexicon::WordNet;
using lexicon::kWnAdj;
using lexicon::kWnAdv;
using lexicon::kWnNoun;
using lexicon::kWnVerb;

struct AnalyzerOptions {
  // Directory with the trained CRFs (classes.crf, task.crf, args.crf) and the
  // default vectors (vectors.txt), written by scripts/models/10-language.sh.
  std::string models_dir = "build/models";
  // GloVe-format text file; "" = <models_dir>/vectors.txt.
  std::string vectors_path;
  // Add link-grammar parse features (link labels to neighbours). Off by default:
  // measured in docs/language.md, the parse costs ~0.3 ms a phrase and the CRFs
  // must have been trained with the same setting (the model file records it).
  bool use_link_grammar = false;
  // Entries of the Annotate cache (text -> annotation); 0 disables it.
  size_t cache_entries = 4096;
  // Longer texts get kInvalidArgument (the RPC byte limit allows ~1000 tokens).
  size_t max_tokens = 512;
};

// One argument of an instruction: tokens [begin, end).
struct ArgumentSpan {
  std::string role;  // "object", "beneficiary", "source", "goal", "device", "state", "area".
  std::string text;  // Tokens joined by spaces, preposition included ("from the kitchen").
  int begin = 0, end = 0;
  float confidence = 0;  // Mean CRF marginal over the span.
};

struct ParsedInstruction {
  std::string task;  // "bringing", "change_state", "check_state", "motion",
                     // "placing", "searching", "taking".
  float task_confidence = 0;  // Task-model probability.
  std::vector<ArgumentSpan> arguments;  // Sentence order.
  std::vector<common::Token> tokens;    // Lemma/pos filled; semantic_class = other.
};

// What an argument span describes, as a phrase to annotate and ground: the span
// without its leading preposition ("from the kitchen" -> "the kitchen", "to the
// red chair" -> "the red chair"); a one-word span is kept as it is.
std::string ArgumentDescription(absl::string_view span);

// SWI class weights indexed by common::SemanticClass.
using ClassWeights = std::array<float, common::kNumSemanticClasses>;

// SWI phrase vector: sum_c weights[c] * phrase.class_vectors[c]. Empty when the
// phrase has no class vectors (annotated without vectors).
std::vector<float> Swi(const common::AnnotatedPhrase& phrase, const ClassWeights& weights);

// The attributes of a labelled token sequence: maximal runs of attribute
// tokens (joined with "and"/"-"/"," between them) become one attribute
// ("red and white"), each with its kind. Exposed for the baseline and tests.
std::vector<common::Attribute> ExtractAttributes(const std::vector<common::Token>& tokens);

// Gives a phrase the CRF left without an object its head: the last word of the
// first attribute run, when that run ends the noun phrase, the word is a WordNet
// noun and its attribute kind is a material or unknown ("the glass"). Colour,
// size, pattern, shape and state words stay attributes ("the blue", "the big one").
void EnsureObjectHead(std::vector<common::Token>* tokens, const WordNet& wordnet);

class Analyzer {
 public:
  // Fails with kNotFound naming the file when a model or the vectors are missing.
  static absl::StatusOr<std::unique_ptr<Analyzer>> Load(const AnalyzerOptions& options);
  // Builds from models in memory (eval cross-validation, tests); `embeddings`
  // may be null (no vectors).
  static absl::StatusOr<std::unique_ptr<Analyzer>> FromModels(
      const AnalyzerOptions& options, std::unique_ptr<WordNet> wordnet, CrfModel classes,
      CrfModel task, CrfModel args, std::unique_ptr<Embeddings> embeddings);

  // Tokens with lemma, POS, class and confidence; object head (lemma of the
  // last object token of the first object run), attributes, landmark and (with
  // vectors) class vectors. kInvalidArgument for text with no tokens.
  // `cache_hit`, when given, says whether the annotation came from the cache.
  absl::StatusOr<common::AnnotatedPhrase> Annotate(absl::string_view text,
                                                   bool with_vectors = true,
                                                   bool* cache_hit = nullptr) const;
  // Task type and argument spans. kInvalidArgument for text with no tokens.
  absl::StatusOr<ParsedInstruction> ParseInstruction(absl::string_view text) const;

  // The same on tokens already split by the team convention (evaluation data).
  // `words` must not be empty.
  common::AnnotatedPhrase AnnotateWords(const std::vector<std::string>& words,
                                        bool with_vectors = true) const;
  ParsedInstruction ParseWords(const std::vector<std::string>& words) const;

  int dimension() const;  // 0 without embeddings.
  const Embeddings& embeddings() const { return *embeddings_; }
  bool has_embeddings() const { return embeddings_ != nullptr; }
  const WordNet& wordnet() const { return *wordnet_; }
  const FeatureExtractor& features() const { return *extractor_; }

 private:
  Analyzer() = default;
  // `text` tokenised; kInvalidArgument without a word or over options_.max_tokens.
  absl::StatusOr<std::vector<std::string>> Words(absl::string_view text) const;
  common::AnnotatedPhrase AnnotateUncached(const std::vector<std::string>& words,
                                           absl::string_view text, bool with_vectors) const;

  AnalyzerOptions options_;
  std::unique_ptr<WordNet> wordnet_;
  std::unique_ptr<FeatureExtractor> extractor_;
  CrfModel classes_, task_, args_;
  std::unique_ptr<Embeddings> embeddings_;

  // Bounded LRU caches keyed by text: annotations (with vectors) and parses.
  std::unique_ptr<common::LruCache<common::AnnotatedPhrase>> annotations_;
  std::unique_ptr<common::LruCache<ParsedInstruction>> parses_;
};

}  // namespace language

#endif  // TTR_SERVICES_LANGUAGE_ANALYZER_H_
