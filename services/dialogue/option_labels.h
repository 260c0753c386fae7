// How a question names the things it is about: the fewest words that tell the
// options of an AA/AOA question apart (an attribute, else a type modifier,
// else a position among look-alikes), a landmark relation when the scene gives
// one ("cup next to the laptop"), attributes shown once and without a second
// colour set, the argument's number and possessive ("your gloves"), and no
// word twice in a row. Pure functions; thread-safe.
#ifndef TTR_SERVICES_DIALOGUE_OPTION_LABELS_H_
#define TTR_SERVICES_DIALOGUE_OPTION_LABELS_H_

#include <string>
#include <vector>

#include "common/phrase.h"
#include "services/dialogue/dialogue_types.h"
#include "services/dialogue/relations.h"

namespace dialogue {

// The attributes an option shows: duplicates (same canonical form) dropped, a
// colour covered by another of the candidate's colours dropped ("white" beside
// "red and white"), at most one colour attribute (the first remaining).
std::vector<common::Attribute> ShownAttributes(const std::vector<common::Attribute>& attributes);

struct OptionNames {
  std::vector<std::string> labels;           // Per member of the set: "red cup", "cup on the left".
  std::vector<std::string> landmark_labels;  // "cup next to the laptop", or "" when none tells it apart.
};

// Names the members of `set` (indices into candidates, whose heads and
// attributes are filled in). `head` stands in for a candidate without one.
OptionNames NameOptions(const std::vector<Candidate>& candidates, const std::vector<int>& set,
                        const std::vector<Region>& scene, const std::string& head,
                        const RelationOptions& options);

// The landmarks (relations.h FindLandmarks) of each member of `set`.
std::vector<std::vector<Landmark>> SetLandmarks(const std::vector<Candidate>& candidates,
                                                const std::vector<int>& set,
                                                const std::vector<Region>& scene,
                                                const RelationOptions& options);

// The relation (if any) that member k has with a region of some object and no
// other member has with a region of that object: "next to the laptop"; ""
// when none. `landmarks` are SetLandmarks(...). Relations are tried in the
// order next to, on, under, in front of, behind, left of, right of.
std::string UniqueLandmarkPhrase(const std::vector<std::vector<Landmark>>& landmarks, size_t k);

// The argument as the robot repeats it: attributes and head, plural when the
// argument was ("the gloves" -> "gloves"), possessive turned round ("my" ->
// "your").
struct ArgumentNoun {
  std::string noun;         // "red gloves".
  bool plural = false;
  bool possessive = false;  // "my gloves": say "your gloves".
};
ArgumentNoun NounOfArgument(const common::AnnotatedPhrase& argument);

// Drops a word that repeats the one before it (case-insensitive): "the white
// white chair" -> "the white chair".
std::string DropRepeatedWords(const std::string& text);

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_OPTION_LABELS_H_
