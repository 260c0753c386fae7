// Answer interpretation: what a person's reply to a pending question means
// (DESIGN.md section 2 step 3). General mechanisms only: cue lists for yes /
// no / any / abort (data/dialogue/cues/) with negation scope, typo correction
// against the words in play, matching of attribute and object words against
// the candidates, ordinal and position resolution from the boxes, relations to
// landmarks in the scene ("the one next to the laptop", relations.h), and new
// descriptions for re-grounding. The stages live in their own files (see
// interpret.cc).
//
//   InterpretInput in;
//   in.answer = "umm, i guess the red one?";
//   in.question = question;       // As Ask() returned it (options in order).
//   in.candidates = candidates;
//   Interpretation r = Interpret(in, InterpretOptions());
//   // r.act == Act::kSelect, r.choice == index of the red candidate.
//
// Pure functions; thread-safe.
#ifndef TTR_SERVICES_DIALOGUE_INTERPRET_H_
#define TTR_SERVICES_DIALOGUE_INTERPRET_H_

#include <optional>
#include <string>
#include <vector>

#include "common/phrase.h"
#include "lexicon/word_similarity.h"
#include "services/dialogue/dialogue_types.h"
#include "services/dialogue/relations.h"

namespace dialogue {

struct InterpretOptions {
  // Correct misspelt words against the cue lexicons, the candidates' and the
  // argument's words (edit distance by word length, see AllowedEdits). Default on.
  bool correct_typos = true;
  // Box thresholds for relations to landmarks (relations.h defaults).
  RelationOptions relations;
  // Word similarity for soft matching (soft_match.h: "couch" ~ "sofa", "massive"
  // ~ "big"), e.g. the language service's word vectors; null = exact words only.
  // Not owned; must outlive the calls.
  const lexicon::WordSimilarity* similarity = nullptr;
};

struct InterpretInput {
  std::string answer;                                 // The reply as typed or transcribed.
  std::optional<common::AnnotatedPhrase> annotated;   // The language service's analysis, if any.
  Question question;                                  // The pending question.
  std::vector<Candidate> candidates;                  // What the question was about.
  common::AnnotatedPhrase argument;                   // The argument being grounded.
  int image_width = 0;                                // Pixels; 0 when unknown.
  std::vector<Region> scene_regions;                  // Every region of the scene; may be empty.
};

// Reads the answer. Never fails: an answer it cannot read is Act::kUnclear.
// Choice indices refer to input.candidates.
Interpretation Interpret(const InterpretInput& input, const InterpretOptions& options);

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_INTERPRET_H_
