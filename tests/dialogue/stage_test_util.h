// Helpers shared by the answer-reading stage tests: candidates from captions
// and a context as Interpret builds it.
#ifndef TTR_TESTS_DIALOGUE_STAGE_TEST_UTIL_H_
#define TTR_TESTS_DIALOGUE_STAGE_TEST_UTIL_H_

#include <string>
#include <vector>

#include "services/dialogue/answer_context.h"
#include "services/dialogue/text.h"

namespace dialogue {

inline Candidate StageCand(const std::string& caption, float x, float y = 200, float w = 50,
                           float h = 60) {
  Candidate c;
  c.caption = caption;
  c.box = {x, y, w, h};
  return c;
}

// A context for `argument` over `candidates`, all offered, answering `expected`.
inline AnswerContext StageContext(const std::string& argument, std::vector<Candidate> candidates,
                                  AnswerKind expected, std::vector<Region> scene = {}) {
  InterpretInput in;
  in.argument.text = argument;
  in.candidates = std::move(candidates);
  in.question.expected_answer = expected;
  for (size_t i = 0; i < in.candidates.size(); ++i) {
    in.question.options.push_back({static_cast<int>(i), ""});
  }
  in.scene_regions = std::move(scene);
  in.image_width = 640;
  return MakeContext(in);
}

inline std::vector<std::string> Toks(const std::string& text) { return Tokenize(text); }

}  // namespace dialogue

#endif  // TTR_TESTS_DIALOGUE_STAGE_TEST_UTIL_H_
