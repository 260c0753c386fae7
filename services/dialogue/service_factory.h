// Builds the dialogue service from its flags. Shared by ttr-dialogue and ttr-stack so
// both binaries take the same flags (each also settable as TTR_<FLAG>).
#ifndef TTR_SERVICES_DIALOGUE_SERVICE_FACTORY_H_
#define TTR_SERVICES_DIALOGUE_SERVICE_FACTORY_H_

#include <memory>

#include "absl/status/statusor.h"
#include "lexicon/word_similarity.h"
#include "services/dialogue/dialogue_service.h"

namespace dialogue {

// Dialogue options from --dialogue_max_candidates, --dialogue_max_listed and
// --dialogue_correct_typos; INVALID_ARGUMENT naming the flag when out of range.
absl::StatusOr<DialogueOptions> DialogueOptionsFromFlags();

// Loads whatever the service needs (models, params) as the flags say. Fails with
// a message naming the flag when a file is missing or malformed. `similarity`
// (ttr-stack: the language service's word vectors; not owned, must outlive the
// service) turns on soft matching of answer words (soft_match.h); null = off.
absl::StatusOr<std::unique_ptr<DialogueServiceImpl>> NewServiceFromFlags(
    const lexicon::WordSimilarity* similarity = nullptr);

}  // namespace dialogue

#endif  // TTR_SERVICES_DIALOGUE_SERVICE_FACTORY_H_
