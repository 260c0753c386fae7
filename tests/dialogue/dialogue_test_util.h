// Test helpers shared by the dialogue tests: a candidate from a caption and a
// box, and a reply read as the session reads it (the question asked first).
// Header-only; thread-compatible.
#ifndef TTR_TESTS_DIALOGUE_DIALOGUE_TEST_UTIL_H_
#define TTR_TESTS_DIALOGUE_DIALOGUE_TEST_UTIL_H_

#include <string>
#include <utility>
#include <vector>

#include "gtest/gtest.h"
#include "services/dialogue/interpret.h"
#include "services/dialogue/question.h"

namespace dialogue_test {

inline dialogue::Candidate Cand(const std::string& caption, float x, float y = 200, float w = 50,
                                float h = 60) {
  dialogue::Candidate c;
  c.caption = caption;
  c.box = {x, y, w, h};
  return c;
}

// Asks the question for `state` as the session would, then reads `answer`.
// `image_width` 0 = unknown.
inline dialogue::Interpretation Read(dialogue::State state, const std::string& argument,
                                     std::vector<dialogue::Candidate> candidates,
                                     const std::string& answer, int image_width = 0) {
  dialogue::AskInput ask;
  ask.state = state;
  ask.argument.text = argument;
  ask.candidates = candidates;
  absl::StatusOr<dialogue::AskResult> asked = dialogue::Ask(ask, dialogue::AskOptions());
  EXPECT_TRUE(asked.ok()) << asked.status();
  dialogue::InterpretInput in;
  in.answer = answer;
  if (asked.ok() && asked->question.has_value()) in.question = *asked->question;
  in.candidates = std::move(candidates);
  in.argument.text = argument;
  in.image_width = image_width;
  return dialogue::Interpret(in, dialogue::InterpretOptions());
}

}  // namespace dialogue_test

#endif  // TTR_TESTS_DIALOGUE_DIALOGUE_TEST_UTIL_H_
