// libFuzzer target for the answer interpreter (services/dialogue/interpret.h): each
// input is a reply read against two fixed pending questions, one about three cups
// on a table with a laptop (AA, options by colour and position) and one confirming a
// single mug (IMA). Every input must end in an Interpretation whose choice indexes
// the candidates: no crash, no sanitizer report.
//   build-fuzz/tests/answer_fuzzer tests/fuzz/corpus/answer
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "services/dialogue/interpret.h"
#include "services/dialogue/question.h"

namespace {

dialogue::Candidate Cand(const std::string& caption, float x) {
  dialogue::Candidate c;
  c.caption = caption;
  c.box = {x, 200, 50, 60};
  return c;
}

// The input to Interpret with the question Ask() gives for `state`, answer unset.
dialogue::InterpretInput Pending(dialogue::State state, std::vector<dialogue::Candidate> cands) {
  dialogue::AskInput ask;
  ask.state = state;
  ask.argument.text = "the cup";
  ask.candidates = cands;
  ask.image_width = 640;
  ask.scene_regions = {{{300, 150, 200, 120}, "a silver laptop"}};
  absl::StatusOr<dialogue::AskResult> asked = dialogue::Ask(ask, dialogue::AskOptions());
  if (!asked.ok() || !asked->question.has_value()) std::abort();  // The fixed setup is valid.
  dialogue::InterpretInput in;
  in.question = *asked->question;
  in.candidates = std::move(cands);
  in.argument.text = ask.argument.text;
  in.image_width = ask.image_width;
  in.scene_regions = ask.scene_regions;
  return in;
}

void Check(const dialogue::Interpretation& r, const dialogue::InterpretInput& in) {
  if (r.choice < -1 || r.choice >= static_cast<int>(in.candidates.size())) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static dialogue::InterpretInput* several = new dialogue::InterpretInput(Pending(
      dialogue::State::kAA,
      {Cand("a red cup", 20), Cand("a white coffee cup", 250), Cand("a blue plastic cup", 520)}));
  static dialogue::InterpretInput* one =
      new dialogue::InterpretInput(Pending(dialogue::State::kIMA, {Cand("a white mug", 100)}));
  const std::string answer(reinterpret_cast<const char*>(data), size);
  const dialogue::InterpretOptions options;
  for (dialogue::InterpretInput* in : {several, one}) {
    in->answer = answer;
    Check(dialogue::Interpret(*in, options), *in);
  }
  return 0;
}
