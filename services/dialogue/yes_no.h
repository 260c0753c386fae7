// Which way a reply's yes and no cues point once their order and strength are
// weighed: the later of yes / no wins ("no wait, yes"), an intensified no
// outweighs a later yes ("absolutely not, that's my sister's"), a yes phrase
// after a no that says what the offered object is stays a no ("no, that's the
// one for the bins"), a no to every candidate ("neither", "none") outweighs a
// don't-care word, and an unsure phrase after the last yes holds it back.
// Read by decide.h. Pure; thread-safe.
#ifndef TTR_SERVICES_DIALOGUE_YES_NO_H_
#define TTR_SERVICES_DIALOGUE_YES_NO_H_

#include <string>
#include <vector>

#include "services/dialogue/cue_tagger.h"

namespace dialogue {

// Cue::kYes, Cue::kNo or Cue::kNone.
Cue YesNo(const std::vector<std::string>& tokens, const CueTags& tags);

// "neither, they're both wrong", "none of them, any other cup": a no that
// rejects every offered candidate, unless a yes follows.
bool RejectsAll(const std::vector<std::string>& tokens, const CueTags& tags);

// "yes, i'm not sure", "sure? no idea": an unsure phrase at or after the last
// yes; one before it ("let me think... please do") was a pause.
bool UnsureAfterYes(const CueTags& tags);

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_YES_NO_H_
