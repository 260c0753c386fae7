// The answer reader's word lists (data/dialogue/cues/, compiled in): cue
// phrases for yes / no / any / abort / unsure, fillers, hedges, intensifiers,
// ordinals, positions, sizes and relation words. Parsed once on first use;
// immutable afterwards, thread-safe.
//
//   const CueLexicon& cues = CueLexicon::Get();
//   cues.IsFiller("um");            // true
//   cues.OrdinalOf("2nd");          // 1
#ifndef TTR_SERVICES_DIALOGUE_CUES_H_
#define TTR_SERVICES_DIALOGUE_CUES_H_

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/container/flat_hash_map.h"
#include "absl/container/flat_hash_set.h"
#include "absl/status/statusor.h"
#include "services/dialogue/geometry.h"
#include "services/dialogue/relations.h"

namespace dialogue {

// What a cue phrase says about the answer.
enum class Cue { kNone, kYes, kNo, kAny, kAbort, kUnsure };

// Higher wins when two cue phrases of the same length start at one token.
int CuePriority(Cue cue);

struct CuePhrase {
  std::vector<std::string> words;  // Tokenised ("don't bother" -> do n't bother).
  Cue cue = Cue::kNone;
};

// A word that introduces a landmark ("next", "under", "in").
struct RelationWord {
  std::optional<Relation> relation;  // Empty for "in", "with": no box test.
  bool needs_of = false;             // "left", "front", "top": only as "left of".
  int extreme = 0;                   // +1 "closest to", -1 "furthest from": the one nearest / farthest.
};

class CueLexicon {
 public:
  // The compiled-in lists; a parse error there is a build defect and aborts.
  static const CueLexicon& Get();
  // Parses lists keyed by file name (as BuiltinCueSources()); fails with
  // kInvalidArgument naming file:line.
  static absl::StatusOr<std::unique_ptr<CueLexicon>> Parse(
      const std::map<std::string, std::string>& sources);

  const std::vector<CuePhrase>& phrases() const { return phrases_; }
  // Phrases whose first word is `word` (indices into phrases()).
  const std::vector<int>* PhrasesStartingWith(const std::string& word) const;
  bool IsCueWord(const std::string& w) const { return cue_words_.contains(w); }

  bool IsFiller(const std::string& w) const { return fillers_.contains(w); }
  bool IsGlue(const std::string& w) const { return glue_.contains(w); }
  bool IsHedge(const std::string& w) const { return hedges_.contains(w); }
  bool IsIntensifier(const std::string& w) const { return intensifiers_.contains(w); }
  bool IsKnownWord(const std::string& w) const { return known_.contains(w); }
  bool IsShortWord(const std::string& w) const { return short_words_.contains(w); }
  bool IsOneWord(const std::string& w) const { return one_words_.contains(w); }
  bool IsDeterminer(const std::string& w) const { return determiners_.contains(w); }
  bool IsClauseOpener(const std::string& w) const { return clause_openers_.contains(w); }
  bool IsQuestionOpener(const std::string& w) const { return question_openers_.contains(w); }
  bool IsTrailer(const std::string& w) const { return trailers_.contains(w); }
  bool IsFetchVerb(const std::string& w) const { return fetch_verbs_.contains(w); }
  bool IsSubject(const std::string& w) const { return subjects_.contains(w); }
  bool IsAnswerVerb(const std::string& w) const { return answer_verbs_.contains(w); }
  bool IsClauseBreak(const std::string& w) const { return clause_breaks_.contains(w); }
  bool IsVerbAdverb(const std::string& w) const { return verb_adverbs_.contains(w); }
  bool IsThanks(const std::string& w) const { return thanks_.contains(w); }
  bool IsCorrection(const std::string& w) const { return corrections_.contains(w); }
  bool IsRequestVerb(const std::string& w) const { return request_verbs_.contains(w); }
  bool IsEasyCriterion(const std::string& w) const { return easy_criteria_.contains(w); }
  const std::vector<std::string>& typo_targets() const { return typo_targets_; }
  const absl::flat_hash_set<std::string>& known_words() const { return known_; }
  const absl::flat_hash_set<std::string>& fillers() const { return fillers_; }

  // 0-based ordinal ("second" -> 1, "last" -> -2); -1 when not one.
  int OrdinalOf(const std::string& w) const;
  // 0-based index of a number word or digit ("two" / "2" -> 1); -1 when not one.
  int NumberOf(const std::string& w) const;
  // Position named by a word ("leftmost" -> kLeft); false when none.
  bool PositionOf(const std::string& w, Position* out) const;
  // kBiggest / kSmallest for a size word; false when none.
  bool SizeOf(const std::string& w, Position* out) const;
  // Every size word with its position (sizes.tsv), for soft matching.
  const absl::flat_hash_map<std::string, Position>& sizes() const { return sizes_; }
  // Relation a word introduces; nullptr when it introduces none.
  const RelationWord* RelationOf(const std::string& w) const;
  // Every word of relations.tsv ("next", "beside", ...), for typo correction.
  std::vector<std::string> RelationWords() const;

 private:
  CueLexicon() = default;
  absl::Status AddList(const std::string& name, const std::string& text);

  std::vector<CuePhrase> phrases_;
  absl::flat_hash_map<std::string, std::vector<int>> by_first_;
  absl::flat_hash_set<std::string> cue_words_, fillers_, glue_, hedges_, intensifiers_, known_,
      short_words_, one_words_, determiners_, clause_openers_, question_openers_, trailers_, fetch_verbs_,
      subjects_, answer_verbs_, clause_breaks_, verb_adverbs_, thanks_, corrections_,
      request_verbs_, easy_criteria_;
  std::vector<std::string> typo_targets_;
  absl::flat_hash_map<std::string, int> ordinals_, numbers_;
  absl::flat_hash_map<std::string, Position> positions_, sizes_;
  absl::flat_hash_map<std::string, RelationWord> relations_;
};

// The text of every file under data/dialogue/cues/, keyed by file name.
const std::map<std::string, std::string>& BuiltinCueSources();

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_CUES_H_
