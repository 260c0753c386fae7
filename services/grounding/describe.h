// What one analysed phrase says about its object, as grounding reads it: the
// object term (head noun and compound modifier), the attributes that describe
// the object and not its landmark (with a noun-compound modifier as an
// attribute of kind type: "steak knife" -> type "steak"), and whether the phrase
// is about several objects ("two chairs", "cars parked on the street"). Pure
// functions over the shared lexicon; thread-safe when the Lexicon is.
#ifndef TTR_SERVICES_GROUNDING_DESCRIBE_H_
#define TTR_SERVICES_GROUNDING_DESCRIBE_H_

#include <string>
#include <vector>

#include "common/phrase.h"
#include "services/grounding/lexicon.h"
#include "services/grounding/matching.h"

namespace grounding {

struct ObjectDescription {
  ObjectTerm object;
  // Known-kind attributes of the object, no duplicates, in phrase order; a
  // compound modifier ("coffee" in "coffee table") comes first as kind type.
  std::vector<common::Attribute> attributes;
  // About several objects: a plural head ("chairs") or a count or collective
  // word before it ("two", "a row of"). Evidence of several, not one candidate.
  bool group = false;
  // The object is only mentioned, not described: "a man wearing a backpack"
  // read for "backpack" (DescribeMention).
  bool mention = false;
};

// The attributes of a caption that describe its object, not its landmark:
// "a cup on a wooden table" -> {} (wooden belongs to the table).
std::vector<common::Attribute> ObjectAttributes(const common::AnnotatedPhrase& phrase);

// The object term, with an attribute-labelled modifier folded into it when the
// lexicon knows the compound ("mobile phone") or it is a noun of no attribute
// kind ("steak" in "steak knife"); attributes of a known kind; the modifier as
// a type attribute; group.
ObjectDescription DescribeObject(const common::AnnotatedPhrase& phrase, const Lexicon& lexicon);

// The phrase read for a noun it mentions outside its head ("backpack" in "a man
// wearing a silver backpack", "table" in "plates on the table"): that noun as the
// object, the known-kind attribute words right before it as its attributes.
// `object.empty()` when the phrase does not mention `object`.
ObjectDescription DescribeMention(const common::AnnotatedPhrase& phrase, const ObjectTerm& object,
                                  const Lexicon& lexicon);

// The argument as the grounding reads it: when no token is labelled object (a
// goal or area span such as "to the red chair" is often labelled as a landmark),
// its landmark tokens and their class vector become the object's.
common::AnnotatedPhrase ArgumentForGrounding(const common::AnnotatedPhrase& argument);

// The argument's object, falling back to its last noun when the labeller marked none.
ObjectTerm ArgumentObject(const common::AnnotatedPhrase& argument);

}  // namespace grounding

#endif  // TTR_SERVICES_GROUNDING_DESCRIBE_H_
