// Answer reading as a pipeline of pure stages over plain structs:
//   normalize.h (tokens, typos) -> cue_tagger.h (yes/no/any/abort/unsure and
//   their scope) -> references.h (attributes, objects, positions, ordinals,
//   landmarks) -> soft_match.h (words the captions lack, by meaning) -> resolve.h (against the candidates and the scene) ->
//   decide.h (the act) -> rewrite.h (the new description, for rephrase).
#include "services/dialogue/interpret.h"

#include "services/dialogue/answer_context.h"
#include "services/dialogue/decide.h"
#include "services/dialogue/normalize.h"
#include "services/dialogue/soft_match.h"

namespace dialogue {

Interpretation Interpret(const InterpretInput& input, const InterpretOptions& options) {
  const AnswerContext ctx = MakeContext(input);
  NormalizedAnswer normalized =
      Normalize(RawTokens(ctx, input.answer), ctx, options.correct_typos);
  Reading reading;
  reading.tokens = std::move(normalized.tokens);
  reading.corrections = normalized.corrections;
  reading.tags = TagCues(reading.tokens, ctx);
  reading.refs = FindReferences(reading.tokens, reading.tags, ctx);
  SoftMatchOptions soft;
  soft.similarity = options.similarity;
  SoftMatch(ctx, soft, &reading.refs);
  reading.resolution = Resolve(reading.refs, ctx, options.relations);
  return Decide(reading, ctx);
}

}  // namespace dialogue
