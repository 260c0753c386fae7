// Question generation (DESIGN.md section 3 templates, paper section 4.5): one
// question per ambiguity state, at least three phrasings each, slots filled from
// the argument and the candidates; NQ gets an acknowledgement naming the task.
//
//   AskInput in;
//   in.state = State::kAA;
//   in.argument = argument;  // common::AnnotatedPhrase; object_head may be empty.
//   in.candidates = candidates;
//   absl::StatusOr<AskResult> r = Ask(in, AskOptions());
//   // r->question->text == "I see a red cup and a white cup. Which one did you mean?"
//
// Pure functions; thread-safe.
#ifndef TTR_SERVICES_DIALOGUE_QUESTION_H_
#define TTR_SERVICES_DIALOGUE_QUESTION_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/phrase.h"
#include "services/dialogue/dialogue_types.h"
#include "services/dialogue/relations.h"

namespace dialogue {

struct AskOptions {
  // Most candidates a question may be about; more is INVALID_ARGUMENT. Default 64.
  int max_candidates = 64;
  // Candidates named one by one in an AA question; beyond it the rest are
  // summarised ("or one of the 2 others", "or one other"). Default 3.
  int max_listed = 3;
  // Box thresholds for naming an option by a landmark (relations.h defaults).
  RelationOptions relations;
};

struct AskInput {
  State state = State::kUnspecified;
  common::AnnotatedPhrase argument;  // Its text is enough; head/attributes read from it if empty.
  std::vector<Candidate> candidates;
  TaskType task = TaskType::kUnspecified;
  std::string task_text;             // The instruction ("switch on the lamp"), may be empty.
  uint64_t seed = 0;                 // Chooses the phrasing: same seed -> same text.
  int attempt = 0;                   // 1 asks again in other words.
  int image_width = 0;               // Pixels; 0 when unknown.
  std::vector<Region> scene_regions; // Every region of the scene; landmarks for options.
};

struct AskResult {
  std::optional<Question> question;  // Every state but NQ.
  std::string acknowledgement;       // NQ only: "OK, I'll bring the red cup."
};

// Number of phrasings kept for `state` (NQ: acknowledgements).
int NumPhrasings(State state);

// Renders the question (or the NQ acknowledgement). Fails with INVALID_ARGUMENT
// naming the field when the state is unspecified, there are more candidates
// than options.max_candidates, a candidate box is not finite and positive, or
// the state needs candidates that are missing (AA/AOA: 2, IMA/AM/ANF: 1).
absl::StatusOr<AskResult> Ask(const AskInput& input, const AskOptions& options);

// Fills an empty object_head / attribute list from the caption; keeps given ones.
Candidate CompleteCandidate(Candidate candidate);

// The argument's object head and attributes, read from its text when the
// annotation leaves them empty.
common::AnnotatedPhrase CompleteArgument(common::AnnotatedPhrase argument);

// Indices of the candidates an AA/AOA question is about: those that name the
// argument's object (all when fewer than 2 do), narrowed to those matching the
// argument's attributes when at least 2 match.
std::vector<int> QuestionCandidates(const common::AnnotatedPhrase& argument,
                                    const std::vector<Candidate>& candidates);

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_QUESTION_H_
