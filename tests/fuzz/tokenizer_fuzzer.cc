// libFuzzer target for the shared tokenizer and the answer normaliser behind it:
// lexicon::Tokenize, the lexicon's noun forms of each token, and dialogue's
// normalisation stages (runs collapsed, self-corrections, typo correction against
// a small fixed scene). Every input must end in a value: no crash, no sanitizer report.
//   build-fuzz/tests/tokenizer_fuzzer tests/fuzz/corpus/tokenizer
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "lexicon/lexicon.h"
#include "lexicon/tokenizer.h"
#include "services/dialogue/answer_context.h"
#include "services/dialogue/interpret.h"
#include "services/dialogue/normalize.h"

namespace {

const dialogue::AnswerContext& Context() {
  static const dialogue::AnswerContext* ctx = [] {
    dialogue::InterpretInput in;
    in.argument.text = "the cup";
    dialogue::Candidate red, white;
    red.caption = "a red coffee cup";
    red.box = {10, 20, 50, 60};
    white.caption = "a white mug";
    white.box = {200, 20, 50, 60};
    in.candidates = {red, white};
    return new dialogue::AnswerContext(dialogue::MakeContext(in));
  }();
  return *ctx;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const lexicon::Lexicon& lex = lexicon::Lexicon::Get();
  std::vector<std::string> tokens = lexicon::Tokenize(text);
  for (const std::string& t : tokens) {
    (void)lex.Singular(t);
    (void)lex.Plural(t);
    (void)lex.KindOf(t);
    (void)dialogue::CollapseRuns(t);
  }
  (void)lexicon::NormaliseCompound(text);
  (void)lexicon::ListLines(text);
  const dialogue::AnswerContext& ctx = Context();
  std::vector<std::string> raw = dialogue::RawTokens(ctx, text);
  (void)dialogue::Normalize(dialogue::KeepSelfCorrection(raw), ctx, /*correct_typos=*/true);
  return 0;
}
