// Benchmarks of the language analyzer with the default models
// ($TTR_MODELS_DIR, default build/models): Annotate of 100 captions the
// process has not seen (cache off, every iteration new texts), the same warm
// (cache on), ParseInstruction, and model load. Run on one core:
//   taskset -c 0 build/bench/language_benchmark
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "services/language/analyzer.h"

namespace language {
namespace {

std::string ModelsDir() {
  const char* dir = std::getenv("TTR_MODELS_DIR");
  return dir != nullptr ? dir : "build/models";
}

// Distinct DenseCap-style captions: colour x material x object x relation x landmark.
std::string Caption(size_t i) {
  static const char* const kColour[] = {"red", "blue", "white", "black", "green", "gray",
                                        "yellow", "brown", "pink", "orange", "silver", "purple"};
  static const char* const kMaterial[] = {"plastic", "wooden", "metal", "glass", "ceramic",
                                          "paper", "leather", "cotton"};
  static const char* const kObject[] = {"cup", "mug", "bottle", "bowl", "plate", "chair",
                                        "lamp", "book", "box", "vase", "towel", "remote",
                                        "pillow", "bag", "jar", "spoon", "knife", "phone"};
  static const char* const kRel[] = {"on", "near", "under", "next to", "behind", "in"};
  static const char* const kLandmark[] = {"the table", "a shelf", "the sink", "the desk",
                                          "the counter", "a bed", "the floor", "the sofa",
                                          "the window", "the fridge"};
  std::string s = std::string("a ") + kColour[i % 12] + " " + kMaterial[(i / 12) % 8] + " " +
                  kObject[(i / 96) % 18];
  const size_t r = i / 1728;
  s += std::string(" ") + kRel[r % 6] + " " + kLandmark[(r / 6) % 10];
  return s;
}

const Analyzer& Shared(bool cache, bool link_grammar = false) {
  static Analyzer* cold = nullptr;
  static Analyzer* warm = nullptr;
  static Analyzer* parsed = nullptr;
  Analyzer*& slot = link_grammar ? parsed : (cache ? warm : cold);
  if (slot == nullptr) {
    AnalyzerOptions options;
    options.models_dir = ModelsDir();
    options.cache_entries = cache ? 4096 : 0;
    options.use_link_grammar = link_grammar;
    auto a = Analyzer::Load(options);
    if (!a.ok()) {
      std::fprintf(stderr, "language_benchmark: %s\n", a.status().ToString().c_str());
      std::exit(1);
    }
    slot = a->release();
  }
  return *slot;
}

void Annotate100(benchmark::State& state, const Analyzer& analyzer, bool unseen) {
  size_t next = 0;
  for (auto _ : state) {
    const size_t base = unseen ? next : 0;
    for (size_t i = 0; i < 100; ++i) {
      auto p = analyzer.Annotate(Caption((base + i * 7919) % 103680));
      benchmark::DoNotOptimize(p);
    }
    next += 100;
  }
}

void BM_Annotate100UnseenCaptions(benchmark::State& state) {
  Annotate100(state, Shared(false), true);
}
BENCHMARK(BM_Annotate100UnseenCaptions)->Unit(benchmark::kMillisecond);

void BM_Annotate100CachedCaptions(benchmark::State& state) {
  Annotate100(state, Shared(true), false);
}
BENCHMARK(BM_Annotate100CachedCaptions)->Unit(benchmark::kMillisecond);

void BM_Annotate100UnseenCaptionsLinkGrammar(benchmark::State& state) {
  // Needs the *-lg.crf models (ttr-train-language --link_grammar), which setup does
  // not build; without them this case is skipped, not the whole run.
  if (!std::ifstream(ModelsDir() + "/classes-lg.crf").good()) {
    state.SkipWithError("no classes-lg.crf: run ttr-train-language --link_grammar");
    for (auto _ : state) {
    }
    return;
  }
  Annotate100(state, Shared(false, true), true);
}
BENCHMARK(BM_Annotate100UnseenCaptionsLinkGrammar)->Unit(benchmark::kMillisecond);

void BM_ParseInstruction(benchmark::State& state) {
  const Analyzer& analyzer = Shared(false);
  const std::vector<std::string> texts = {
      "could you bring me the red cup from the kitchen table please",
      "take the book to the bedroom", "go to the living room", "find my keys in the hall",
      "turn off the lamp next to the sofa", "put the plate on the shelf"};
  size_t i = 0;
  for (auto _ : state) {
    auto p = analyzer.ParseInstruction(texts[i++ % texts.size()]);
    benchmark::DoNotOptimize(p);
  }
}
BENCHMARK(BM_ParseInstruction)->Unit(benchmark::kMicrosecond);

void BM_LoadModels(benchmark::State& state) {
  for (auto _ : state) {
    AnalyzerOptions options;
    options.models_dir = ModelsDir();
    auto a = Analyzer::Load(options);
    if (!a.ok()) state.SkipWithError("models missing");
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_LoadModels)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace language

BENCHMARK_MAIN();
