// Don't-care words that introduce a criterion: "whichever is fluffiest",
// "whatever one has charge", "whichever my wife used" say which one by a
// property the person knows and the robot may not see, so they are no
// don't-care; "whichever you can reach", "whichever is easier" leave the pick
// to the robot (easy_criteria.txt), and "whichever, they both work" or
// "whichever works" carry no criterion. Read by decide.h after the references:
// a criterion they settle ("whichever's closest") is a select. Pure; thread-safe.
#ifndef TTR_SERVICES_DIALOGUE_CRITERIA_H_
#define TTR_SERVICES_DIALOGUE_CRITERIA_H_

#include <string>
#include <vector>

#include "services/dialogue/cue_tagger.h"

namespace dialogue {

enum class Criterion {
  kNone,         // No criterion follows the don't-care word.
  kConvenience,  // The robot's choice: "whichever you can reach", "whichever is easier".
  kProperty,     // A property of the object: "whichever is full", "whatever one has charge".
};

// What follows the first "whichever" / "whatever" (then perhaps "one" / "ones"):
// a verb ("is", "'s", "has", "looks", a negated auxiliary) or a subject and
// its verb ("my wife used") opens a criterion, up to the next punctuation.
// "whichever ones, i need to cut a tag" has none (the comma closes it).
Criterion DontCareCriterion(const std::vector<std::string>& tokens, const CueTags& tags);

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_CRITERIA_H_
