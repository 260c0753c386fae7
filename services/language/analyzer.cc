#include "services/language/analyzer.h"

#include <algorithm>
#include <iterator>
#include <optional>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/status_macros.h"
#include "lexicon/lexicon.h"
#include "services/language/corpus.h"
#include "lexicon/tokenizer.h"

namespace language {

std::string ArgumentDescription(absl::string_view span) {
  static constexpr absl::string_view kPrepositions[] = {
      "to", "from", "in", "into", "on", "onto", "at", "near", "toward", "towards",
      "inside", "for", "by"};
  std::vector<absl::string_view> words = absl::StrSplit(span, ' ', absl::SkipEmpty());
  if (words.size() > 1 &&
      std::find(std::begin(kPrepositions), std::end(kPrepositions), words[0]) !=
          std::end(kPrepositions)) {
    words.erase(words.begin());
  }
  return absl::StrJoin(words, " ");
}
namespace {

using common::SemanticClass;

bool IsColourModifier(absl::string_view w) { return lexicon::Lexicon::Get().IsColourModifier(w); }

bool IsColourWord(const std::string& w) {
  return lexicon::Lexicon::Get().KindOf(w) == common::AttributeKind::kColour;
}

// Joined text of the last token of the first run of `cls`, as lemma; "" if none.
std::string HeadOfFirstRun(const std::vector<common::Token>& tokens, SemanticClass cls) {
  for (size_t i = 0; i < tokens.size(); ++i) {
    if (tokens[i].semantic_class != cls) continue;
    size_t j = i;
    while (j + 1 < tokens.size() && tokens[j + 1].semantic_class == cls) ++j;
    return tokens[j].lemma;
  }
  return "";
}

// False when every token is a punctuation mark (or there are none).
bool HasWord(const std::vector<std::string>& words) {
  for (const std::string& w : words) {
    if (w.size() != 1 || std::string(",.!?;:").find(w[0]) == std::string::npos) return true;
  }
  return false;
}

std::string ModelPath(const AnalyzerOptions& o, const char* name) {
  return absl::StrCat(o.models_dir, "/", name, o.use_link_grammar ? "-lg" : "", ".crf");
}

}  // namespace

// Every noun phrase has a head. When the CRF labelled no token `object` but the
// first attribute run ends the phrase (or is followed by a word of class `other`
// other than "one"/"ones", e.g. a preposition) and the run's last word is a noun
// whose attribute kind is a material or unknown, that word is the head: "bring
// me the glass", "the glass on the shelf". Colour, size and other kinds stay
// attributes ("the blue", "the big one" are elliptical answers).
void EnsureObjectHead(std::vector<common::Token>* tokens, const WordNet& wordnet) {
  for (const common::Token& t : *tokens) {
    if (t.semantic_class == SemanticClass::kObject) return;
  }
  for (size_t i = 0; i < tokens->size(); ++i) {
    if ((*tokens)[i].semantic_class != SemanticClass::kAttribute) continue;
    size_t j = i;
    while (j + 1 < tokens->size() && (*tokens)[j + 1].semantic_class == SemanticClass::kAttribute) {
      ++j;
    }
    if (j + 1 < tokens->size()) {
      const common::Token& next = (*tokens)[j + 1];
      if (next.semantic_class != SemanticClass::kOther || next.text == "one" ||
          next.text == "ones") {
        return;
      }
    }
    common::Token& last = (*tokens)[j];
    const common::AttributeKind kind = lexicon::Lexicon::Get().KindOf(last.lemma);
    if ((kind == common::AttributeKind::kMaterial || kind == common::AttributeKind::kUnspecified) &&
        (wordnet.PosMask(last.text) & kWnNoun) != 0) {
      last.semantic_class = SemanticClass::kObject;
    }
    return;
  }
}

std::vector<float> Swi(const common::AnnotatedPhrase& phrase, const ClassWeights& weights) {
  std::vector<float> out;
  for (int c = 0; c < common::kNumSemanticClasses; ++c) {
    const std::vector<float>& v = phrase.class_vectors[c];
    if (v.empty()) continue;
    if (out.empty()) out.assign(v.size(), 0.0f);
    for (size_t i = 0; i < v.size() && i < out.size(); ++i) out[i] += weights[c] * v[i];
  }
  return out;
}

std::vector<common::Attribute> ExtractAttributes(const std::vector<common::Token>& tokens) {
  std::vector<common::Attribute> out;
  const size_t n = tokens.size();
  auto is_attr = [&](size_t i) {
    return i < n && tokens[i].semantic_class == SemanticClass::kAttribute;
  };
  auto is_connector = [&](size_t i) {
    const std::string& w = tokens[i].text;
    return w == "and" || w == "&" || w == "/" || w == "," || w == "or" || w == "with";
  };
  for (size_t i = 0; i < n; ++i) {
    if (!is_attr(i) || is_connector(i)) continue;
    std::string text = tokens[i].text;
    bool colour = IsColourWord(text);
    // "light blue": a colour modifier joins the colour after it.
    while (IsColourModifier(tokens[i].text) && is_attr(i + 1) && IsColourWord(tokens[i + 1].text)) {
      ++i;
      text = absl::StrCat(text, " ", tokens[i].text);
      colour = true;
    }
    // "red and white": colours joined by "and" (or "&", "/") are one attribute.
    while (colour && i + 2 < n &&
           (tokens[i + 1].text == "and" || tokens[i + 1].text == "&" ||
            tokens[i + 1].text == "/" || tokens[i + 1].text == "or") &&
           is_attr(i + 2) && IsColourWord(tokens[i + 2].text)) {
      text = absl::StrCat(text, " ", tokens[i + 1].text, " ", tokens[i + 2].text);
      i += 2;
    }
    common::Attribute a;
    a.text = std::move(text);
    a.kind = lexicon::Lexicon::Get().KindOf(a.text);
    out.push_back(std::move(a));
  }
  return out;
}

absl::StatusOr<std::unique_ptr<Analyzer>> Analyzer::Load(const AnalyzerOptions& options) {
  TTR_ASSIGN_OR_RETURN(std::unique_ptr<WordNet> wordnet, WordNet::Open());
  TTR_ASSIGN_OR_RETURN(CrfModel classes, CrfModel::Load(ModelPath(options, "classes")));
  TTR_ASSIGN_OR_RETURN(CrfModel task, CrfModel::Load(ModelPath(options, "task")));
  TTR_ASSIGN_OR_RETURN(CrfModel args, CrfModel::Load(ModelPath(options, "args")));
  const std::string vectors_path =
      options.vectors_path.empty() ? options.models_dir + "/vectors.txt" : options.vectors_path;
  TTR_ASSIGN_OR_RETURN(std::unique_ptr<Embeddings> embeddings, Embeddings::Load(vectors_path));
  return FromModels(options, std::move(wordnet), std::move(classes), std::move(task),
                    std::move(args), std::move(embeddings));
}

absl::StatusOr<std::unique_ptr<Analyzer>> Analyzer::FromModels(
    const AnalyzerOptions& options, std::unique_ptr<WordNet> wordnet, CrfModel classes,
    CrfModel task, CrfModel args, std::unique_ptr<Embeddings> embeddings) {
  if (wordnet == nullptr) return absl::InvalidArgumentError("analyzer: wordnet is required");
  for (const char* name : {"object", "attribute", "spatial_landmark", "other"}) {
    if (classes.LabelIndex(name) < 0 && classes.num_labels() > 0 &&
        std::string(name) == "other") {
      return absl::FailedPreconditionError("analyzer: class model has no 'other' label");
    }
  }
  std::unique_ptr<Analyzer> a(new Analyzer());
  a->options_ = options;
  a->annotations_ = std::make_unique<common::LruCache<common::AnnotatedPhrase>>(options.cache_entries);
  a->parses_ = std::make_unique<common::LruCache<ParsedInstruction>>(options.cache_entries);
  TTR_ASSIGN_OR_RETURN(a->extractor_,
                       FeatureExtractor::Create(wordnet.get(), options.use_link_grammar));
  a->wordnet_ = std::move(wordnet);
  a->classes_ = std::move(classes);
  a->task_ = std::move(task);
  a->args_ = std::move(args);
  a->embeddings_ = std::move(embeddings);
  return a;
}

int Analyzer::dimension() const { return embeddings_ ? embeddings_->dimension() : 0; }

common::AnnotatedPhrase Analyzer::AnnotateUncached(const std::vector<std::string>& words,
                                                   absl::string_view text,
                                                   bool with_vectors) const {
  common::AnnotatedPhrase phrase;
  phrase.text = std::string(text);
  const std::vector<TokenInfo> info = extractor_->Analyze(words);
  const CrfDecoding dec = PredictClasses(*extractor_, classes_, info);
  phrase.tokens.resize(info.size());
  for (size_t i = 0; i < info.size(); ++i) {
    common::Token& t = phrase.tokens[i];
    t.text = info[i].word;
    t.lemma = info[i].lemma;
    t.pos = info[i].pos;
    SemanticClass c = SemanticClass::kOther;
    common::ParseSemanticClass(classes_.label_name(dec.labels[i]), &c);
    t.semantic_class = c;
    t.confidence = dec.confidence[i];
  }
  EnsureObjectHead(&phrase.tokens, *wordnet_);
  phrase.object_head = HeadOfFirstRun(phrase.tokens, SemanticClass::kObject);
  phrase.landmark = HeadOfFirstRun(phrase.tokens, SemanticClass::kSpatialLandmark);
  phrase.attributes = ExtractAttributes(phrase.tokens);
  if (with_vectors && embeddings_ != nullptr) {
    embeddings_->ClassVectors(phrase.tokens, &phrase.class_vectors);
  }
  return phrase;
}

absl::StatusOr<std::vector<std::string>> Analyzer::Words(absl::string_view text) const {
  std::vector<std::string> words = lexicon::Tokenize(text);
  if (!HasWord(words)) {
    return absl::InvalidArgumentError("text: has no words (only spaces or punctuation)");
  }
  if (words.size() > options_.max_tokens) {
    return absl::InvalidArgumentError(absl::StrCat("text: ", words.size(),
                                                   " tokens exceeds the limit of ",
                                                   options_.max_tokens, " tokens"));
  }
  return words;
}

absl::StatusOr<common::AnnotatedPhrase> Analyzer::Annotate(absl::string_view text,
                                                           bool with_vectors,
                                                           bool* cache_hit) const {
  std::optional<common::AnnotatedPhrase> cached = annotations_->Get(text);
  if (cache_hit != nullptr) *cache_hit = cached.has_value();
  if (!cached) {
    absl::StatusOr<std::vector<std::string>> words = Words(text);
    if (!words.ok()) return words.status();
    // Cached entries always carry vectors so one entry serves both kinds of call.
    cached = AnnotateUncached(*words, text, true);
    annotations_->Put(text, *cached);
  }
  if (!with_vectors) {
    for (auto& v : cached->class_vectors) v.clear();
  }
  return *std::move(cached);
}

common::AnnotatedPhrase Analyzer::AnnotateWords(const std::vector<std::string>& words,
                                                bool with_vectors) const {
  return AnnotateUncached(words, absl::StrJoin(words, " "), with_vectors);
}

absl::StatusOr<ParsedInstruction> Analyzer::ParseInstruction(absl::string_view text) const {
  if (std::optional<ParsedInstruction> cached = parses_->Get(text)) return *std::move(cached);
  absl::StatusOr<std::vector<std::string>> words = Words(text);
  if (!words.ok()) return words.status();
  ParsedInstruction parsed = ParseWords(*words);
  parses_->Put(text, parsed);
  return parsed;
}

ParsedInstruction Analyzer::ParseWords(const std::vector<std::string>& words) const {
  ParsedInstruction out;
  if (words.empty()) return out;
  const std::vector<TokenInfo> info = extractor_->Analyze(words);
  const InstructionPrediction pred = PredictInstruction(*extractor_, task_, args_, info);
  out.task = pred.task;
  out.task_confidence = pred.task_confidence;
  for (const TokenInfo& t : info) {
    common::Token token;
    token.text = t.word;
    token.lemma = t.lemma;
    token.pos = t.pos;
    out.tokens.push_back(std::move(token));
  }
  const std::vector<float>& conf = pred.confidence;
  for (const Span& s : SpansFromTags(pred.tags)) {
    ArgumentSpan span;
    span.role = s.role;
    span.begin = s.begin;
    span.end = s.end;
    std::vector<std::string> span_words(words.begin() + s.begin, words.begin() + s.end);
    span.text = absl::StrJoin(span_words, " ");
    float sum = 0;
    for (int k = s.begin; k < s.end; ++k) sum += conf[k];
    span.confidence = sum / static_cast<float>(s.end - s.begin);
    out.arguments.push_back(std::move(span));
  }
  return out;
}

}  // namespace language
