// Stage 3 of answer reading: what the reply refers to, outside its cue
// phrases: attribute words ("the white one"), object words ("the mug"),
// positions and sizes ("on the left", "the big one"), ordinals ("the second",
// "number 2", "second from the right"), relations to landmarks ("next to the
// laptop", "between the plate and the tv") and words that describe something
// new ("the green bottle"). Pure; thread-safe.
#ifndef TTR_SERVICES_DIALOGUE_REFERENCES_H_
#define TTR_SERVICES_DIALOGUE_REFERENCES_H_

#include <optional>
#include <string>
#include <vector>

#include "services/dialogue/answer_context.h"
#include "services/dialogue/cue_tagger.h"
#include "services/dialogue/geometry.h"
#include "services/dialogue/relations.h"
#include "services/dialogue/word_classes.h"

namespace dialogue {

enum class RefKind { kOrdinal, kPosition, kSize };

struct PositionalRef {
  RefKind kind = RefKind::kPosition;
  Position position = Position::kLeft;  // kPosition, kSize.
  int ordinal = -1;                     // kOrdinal: 0-based; -2 for "last".
  bool from_side = false;               // "second from the left/right": by boxes.
  bool from_right = false;
  std::string from_landmark;            // "second from the window": counted by distance to it.
};

// One relation phrase: "next to the silver laptop" -> {kNextTo, {"silver", "laptop"}}.
struct LandmarkRef {
  std::optional<Relation> relation;  // Empty for "in the kitchen", "with a lid".
  std::vector<std::string> words;    // Content words after the preposition (singular).
  int extreme = 0;  // +1 "closest to the door": the candidate nearest it; -1 "furthest from".
  bool negated = false;  // "not the one by the lamp", "the one that isn't beside the bottle".
  bool feature = false;  // "with a chip in it": something it has, not a place.
};

struct References {
  std::vector<std::string> attributes;     // Attribute words and phrases.
  std::vector<std::string> objects;        // Words naming a candidate's or the argument's object.
  std::vector<std::string> novel_objects;  // Nouns of something not in play ("the bottle").
  std::vector<LandmarkRef> landmarks;
  std::vector<PositionalRef> positional;
  std::vector<std::string> unknown_words;
  bool clause = false;  // A relative clause after "one" ("the one i use for tea").
  bool negated_clause = false;  // One inside a negation ("not the one i meant").
  bool fetch_one = false;  // "just grab one", "bring me one": any of them.
  // References inside a negation's scope (from "not" to the next punctuation or
  // "but"): "not the red one" -> negated_attributes {"red"}.
  std::vector<std::string> negated_attributes, negated_objects;
  std::vector<PositionalRef> negated_positional;

  bool AnyNegated() const {
    for (const LandmarkRef& l : landmarks) {
      if (l.negated) return true;
    }
    return !negated_attributes.empty() || !negated_objects.empty() || !negated_positional.empty();
  }

  bool Any() const {
    return !attributes.empty() || !objects.empty() || !novel_objects.empty() ||
           !landmarks.empty() || !positional.empty();
  }
};

References FindReferences(const std::vector<std::string>& tokens, const CueTags& tags,
                          const AnswerContext& ctx);

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_REFERENCES_H_
