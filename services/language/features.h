// Token analysis and CRF feature templates shared by training (tools), the
// analyzer and the evaluation: per token the lemma (WordNet morphology), a POS
// guess, WordNet POS mask and lexicographer file, suffixes, word shape,
// attribute-lexicon kind, the same for neighbours at -2..+2, and optionally
// link-grammar link labels to neighbours. Thread-safe (WordNet is serialised;
// link-grammar keeps one dictionary and parses under its own mutex).
#ifndef TTR_SERVICES_LANGUAGE_FEATURES_H_
#define TTR_SERVICES_LANGUAGE_FEATURES_H_

#include <memory>
#include <string>
#include <vector>

#include "absl/container/flat_hash_map.h"
#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "common/phrase.h"
#include "services/language/crf.h"
#include "lexicon/wordnet.h"

namespace language {

using lexicon::WordNet;
using lexicon::kWnAdj;
using lexicon::kWnAdv;
using lexicon::kWnNoun;
using lexicon::kWnVerb;

// What the feature templates see of one token.
struct TokenInfo {
  std::string word;     // Lowercased surface.
  std::string lemma;    // WordNet base form (word when none).
  std::string pos;      // "n", "v", "a", "r" or "x" (closed-class / unknown).
  int wn_mask = 0;      // kWn* bits.
  std::string lexfile;  // First-sense lexicographer file of the guessed POS.
  std::string link_left, link_right;  // Link-grammar labels to neighbours ("" when off).
  std::string lg_pos;   // Link-grammar subscript (n, v, a, ...), "" when off.
  // Every link of the token: (major label, other token index; -1 for a wall).
  std::vector<std::pair<std::string, int>> links;
};

// Closed-class words (determiners, prepositions, pronouns, auxiliaries,
// punctuation): their POS guess is "x" whatever WordNet says.
bool IsClosedClass(const std::string& word);

class LinkGrammarParser;  // features.cc
struct LinkState;         // class_features.cc

class FeatureExtractor {
 public:
  // `wordnet` must outlive the extractor. With `use_link_grammar`, opens the
  // English dictionary (kFailedPrecondition when missing).
  static absl::StatusOr<std::unique_ptr<FeatureExtractor>> Create(const WordNet* wordnet,
                                                                  bool use_link_grammar);
  ~FeatureExtractor();

  std::vector<TokenInfo> Analyze(const std::vector<std::string>& words) const;
  // Per-token features for the semantic-class and argument CRFs.
  FeatureSequence TokenFeatures(const std::vector<TokenInfo>& tokens) const;
  // TokenFeatures plus caption context, for the semantic-class CRF only (the
  // argument CRF keeps TokenFeatures): the word that links the token's noun
  // phrase to the phrase before it (a preposition, or a verb form such as
  // "wearing", "holds"), how many noun groups precede, lexicon word classes
  // (function, spatial, group words), WordNet noun/adjective evidence whatever
  // the POS guess, broad WordNet noun categories (person, garment, body part,
  // vehicle, ...), longer suffixes; the head noun before the linking word with
  // the link ("roof of", "pair of"), the link before a conjunction, the last
  // word (class_features.cc).
  FeatureSequence ClassFeatures(const std::vector<TokenInfo>& tokens) const;
  // One position with the bag of sentence features for the task model.
  FeatureSequence SentenceFeatures(const std::vector<TokenInfo>& tokens) const;
  bool use_link_grammar() const { return parser_ != nullptr; }

 private:
  FeatureExtractor() = default;
  // Broad categories among the noun's WordNet hypernyms (memoised, bounded).
  std::vector<std::string> NounCategories(const std::string& lemma) const;
  // Parts of ClassFeatures (class_features.cc).
  void AddLinkFeatures(const std::vector<TokenInfo>& tokens, int i, const LinkState& s,
                       std::vector<std::string>* f) const;
  void AddNounEvidence(const TokenInfo& t, std::vector<std::string>* f) const;

  const WordNet* wordnet_ = nullptr;
  mutable absl::Mutex categories_mu_;
  mutable absl::flat_hash_map<std::string, std::vector<std::string>> categories_
      ABSL_GUARDED_BY(categories_mu_);
  std::unique_ptr<LinkGrammarParser> parser_;
};

}  // namespace language

#endif  // TTR_SERVICES_LANGUAGE_FEATURES_H_
