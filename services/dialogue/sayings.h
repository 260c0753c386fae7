// The sentences the robot says besides questions about candidates and NQ
// acknowledgements (question.h): what it will do, why it stops, and requests
// for a description. The session decides which saying a turn needs and fills
// the slots; the words are chosen here. Pure functions; thread-safe.
//
//   SayingInput in;
//   in.kind = SayingKind::kWillLook;
//   in.object = "the red cup";
//   in.area = "kitchen";
//   Say(in)->text;  // "OK, I'll look for the red cup in the kitchen."
#ifndef TTR_SERVICES_DIALOGUE_SAYINGS_H_
#define TTR_SERVICES_DIALOGUE_SAYINGS_H_

#include <cstdint>
#include <string>

#include "absl/status/statusor.h"

namespace dialogue {

enum class SayingKind {
  kWillDo,               // Nothing to look for: "OK, I'll go to the corridor."
  kWillLook,             // "OK, I'll look for the red cup in the kitchen."
  kAskDescription,       // After a "no": "OK, not that one. What should I look for instead?"
  kAskDescriptionAgain,  // The description could not be read: "Sorry, I didn't get that. ..."
  kAskObject,            // The words name no object ("bring me that"): "Which object do you mean?"
  kNotUnderstood,        // The instruction is no task.
  kCannotPlan,           // "Sorry, I can't plan that: <reason>."
  kTooManyQuestions,     // Too many questions without agreeing on an object.
  kDeclined,             // The person said no to what the robot found.
  kStopped,              // The person asked to stop.
  kStillUnclear,         // Two unreadable answers in a row.
  kCancelled,            // The robot cancelled the task.
};

struct SayingInput {
  SayingKind kind = SayingKind::kStopped;
  std::string task_text;  // kWillDo: the instruction as given ("Switch on the lamp").
  std::string goal;       // kWillDo: a motion task's goal as said ("to the corridor"); wins over task_text.
  std::string object;     // kWillLook: what to look for ("the red cup").
  std::string area;       // kWillLook: the map's name of the area ("kitchen").
  std::string place;      // kWillLook: where, as said, when no area is known ("on the table").
  std::string reason;     // kCannotPlan: the planner's reason.
  uint64_t seed = 0;      // Chooses the phrasing; same seed -> same text.
};

struct Saying {
  std::string text;
  int phrasing = 0;  // Index of the phrasing chosen among the kind's phrasings.
};

// The sentence for `in`. INVALID_ARGUMENT naming the slot when one the kind
// needs is empty (kWillDo: task_text or goal; kWillLook: object; kCannotPlan: reason).
absl::StatusOr<Saying> Say(const SayingInput& in);

// How many phrasings `kind` has (>= 1); Say picks seed % PhrasingCount(kind).
int PhrasingCount(SayingKind kind);

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_SAYINGS_H_
