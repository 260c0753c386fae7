// Cost of the dialogue library per call (what one Resolve turn spends in the
// dialogue service besides the RPC): rendering questions and reading answers.
#include <benchmark/benchmark.h>

#include "services/dialogue/interpret.h"
#include "services/dialogue/question.h"

namespace dialogue {
namespace {

std::vector<Candidate> Candidates(int n) {
  static const char* kColours[] = {"red", "blue", "green", "white", "black", "yellow"};
  std::vector<Candidate> out;
  for (int i = 0; i < n; ++i) {
    Candidate c;
    c.caption = std::string("a ") + kColours[i % 6] + " plastic cup on the table";
    c.box = {10.0f * i, 200, 40, 50 + static_cast<float>(i)};
    out.push_back(c);
  }
  return out;
}

void BM_AskAmbiguousAttribute(benchmark::State& state) {
  AskInput in;
  in.state = State::kAA;
  in.argument.text = "the cup";
  in.candidates = Candidates(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    uint64_t seed = in.seed++;
    benchmark::DoNotOptimize(seed);
    benchmark::DoNotOptimize(Ask(in, AskOptions()));
  }
}
BENCHMARK(BM_AskAmbiguousAttribute)->Arg(2)->Arg(6)->Arg(60);

void BM_Interpret(benchmark::State& state, const char* answer) {
  AskInput ask;
  ask.state = State::kAA;
  ask.argument.text = "the cup";
  ask.candidates = Candidates(3);
  InterpretInput in;
  in.answer = answer;
  in.question = *Ask(ask, AskOptions())->question;
  in.candidates = ask.candidates;
  in.argument = ask.argument;
  for (auto _ : state) benchmark::DoNotOptimize(Interpret(in, InterpretOptions()));
}
BENCHMARK_CAPTURE(BM_Interpret, Select, "the blue one");
BENCHMARK_CAPTURE(BM_Interpret, TyposAndHedges, "umm i gess teh bleu one on the rihgt?");
BENCHMARK_CAPTURE(BM_Interpret, Rephrase, "no, the mug next to the laptop");
BENCHMARK_CAPTURE(BM_Interpret, Yes, "yeah, go ahead");

}  // namespace
}  // namespace dialogue

BENCHMARK_MAIN();
