// Domain types of the dialogue library: candidates as the question sees them,
// questions with their options, and what an answer means. Plain structs, no
// generated code (services/dialogue/proto_convert.h converts at the edge).
#ifndef TTR_SERVICES_DIALOGUE_DIALOGUE_TYPES_H_
#define TTR_SERVICES_DIALOGUE_DIALOGUE_TYPES_H_

#include <cstdint>
#include <string>
#include <vector>

#include "common/phrase.h"

namespace dialogue {

// The ambiguity states of DESIGN.md section 3.
enum class State { kUnspecified, kNQ, kAA, kIMA, kAM, kANF, kAOA, kNF };
// "NQ", "AA", ... ("" for kUnspecified).
const char* StateName(State state);
// Parses "NQ", "AA", ...; false when unknown.
bool ParseState(const std::string& name, State* out);

// Task types (paper Table 1), for the NQ acknowledgement.
enum class TaskType {
  kUnspecified, kBringing, kChangeState, kCheckState, kMotion, kPlacing, kSearching, kTaking
};

// How the robot expects the person to answer.
enum class AnswerKind { kUnspecified, kYesNo, kChoice, kDescription };

// What an answer means (DESIGN.md section 4 answers format).
enum class Act { kUnspecified, kAffirm, kDeny, kSelect, kAny, kRephrase, kAbort, kUnclear };
// "affirm", "deny", "select", "any", "rephrase", "abort", "unclear".
const char* ActName(Act act);
bool ParseAct(const std::string& name, Act* out);

// DenseCap box: [x, y, w, h] in pixels, top-left origin.
struct Box {
  float x = 0, y = 0, w = 0, h = 0;
  float center_x() const { return x + w / 2; }
  float bottom() const { return y + h; }
  float area() const { return w * h; }
};

// One physical object the grounding found. object_head and attributes may be
// empty; they are then read from the caption (CompleteCandidate).
struct Candidate {
  Box box;
  std::string caption;                         // "a red and white mug".
  std::string object_head;                     // "mug".
  std::vector<common::Attribute> attributes;   // {"red and white", colour}.
  bool matches_argument = true;                // Names the argument's object.
  std::vector<int> region_indices;             // Scene regions merged into it, best first.
};

// One region of the scene as the captioner described it (every region, not
// only the candidates): landmarks for "the cup next to the laptop".
struct Region {
  Box box;
  std::string caption;  // "a silver laptop".
};

// One choice offered by a question.
struct Option {
  int candidate_index = -1;  // Index into the candidates the question was about.
  std::string label;         // "red cup", "the one on the left".
};

struct Question {
  std::string text;
  AnswerKind expected_answer = AnswerKind::kUnspecified;
  std::vector<Option> options;  // In the order the question names them.
  State state = State::kUnspecified;
  int phrasing = 0;             // Index of the template phrasing used.
};

// The reading of one answer.
struct Interpretation {
  Act act = Act::kUnclear;
  int choice = -1;              // Candidate index for kSelect (and kRephrase when it picks one).
  std::string new_description;  // For kRephrase: the description to ground again.
  float confidence = 0;         // In [0, 1].
};

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_DIALOGUE_TYPES_H_
