// Ground with 100 regions on one core, with and without the language work that
// precedes it (annotating + SWI-encoding the 100 captions, cache off), on real
// captions from data/grounding/dev.jsonl. Reports p50/p99 per call of the
// thread's CPU time (what one core spends; the shared build machine's load
// inflates wall-clock tails, which Google Benchmark's "Time" column shows).
//   taskset -c 0 build/bench/grounding_benchmark   (models: $TTR_MODELS or build/models)
#include <algorithm>
#include <ctime>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "benchmark/benchmark.h"
#include "nlohmann/json.hpp"
#include "services/grounding/grounder.h"
#include "services/grounding/wordnet_lexicon.h"
#include "services/language/analyzer.h"

namespace {

struct Fixture {
  std::unique_ptr<language::Analyzer> analyzer;     // Cache on (for preparing).
  std::unique_ptr<language::Analyzer> uncached;     // Cache off (for the timed Annotate).
  std::unique_ptr<grounding::WordNetLexicon> lexicon;
  std::vector<std::string> captions;                // 100 captions.
  std::vector<grounding::Box> boxes;
  std::vector<std::string> arguments = {"the red cup", "the lamp", "a plastic bottle", "the white pillow"};
  std::string error;
};

Fixture& Get() {
  static Fixture* f = [] {
    auto* f = new Fixture;
    const char* env = std::getenv("TTR_MODELS");
    language::AnalyzerOptions options;
    options.models_dir = env ? env : "build/models";
    auto a = language::Analyzer::Load(options);
    options.cache_entries = 0;
    auto u = language::Analyzer::Load(options);
    if (!a.ok() || !u.ok()) {
      f->error = std::string(a.ok() ? u.status().message() : a.status().message());
      return f;
    }
    f->analyzer = *std::move(a);
    f->uncached = *std::move(u);
    f->lexicon = std::make_unique<grounding::WordNetLexicon>(&f->analyzer->wordnet());
    std::ifstream in("data/grounding/dev.jsonl");
    std::string line;
    while (f->captions.size() < 100 && std::getline(in, line)) {
      auto j = nlohmann::json::parse(line, nullptr, false);
      if (j.is_discarded()) continue;
      for (const auto& r : j["regions"]) {
        if (f->captions.size() >= 100) break;
        const std::string c = r["caption"].get<std::string>();
        if (std::find(f->captions.begin(), f->captions.end(), c) != f->captions.end()) continue;
        f->captions.push_back(c);
        f->boxes.push_back({r["box"][0].get<float>(), r["box"][1].get<float>(), r["box"][2].get<float>(),
                            r["box"][3].get<float>()});
      }
    }
    if (f->captions.size() < 100) f->error = "data/grounding/dev.jsonl: fewer than 100 distinct captions";
    return f;
  }();
  return *f;
}

grounding::ParamsByVariant Params() {
  grounding::GroundingParams p;
  p.alpha = 0.3f;
  p.beta = 0.3f;
  grounding::ParamsByVariant all;
  all.fill(p);
  return all;
}

double ThreadMicros() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e6 + ts.tv_nsec / 1e3;
}

void ReportP99(benchmark::State& state, std::vector<double>* micros) {
  std::sort(micros->begin(), micros->end());
  if (micros->empty()) return;
  state.counters["p99_ms"] = (*micros)[static_cast<size_t>(0.99 * (micros->size() - 1))] / 1000.0;
  state.counters["p50_ms"] = (*micros)[micros->size() / 2] / 1000.0;
}

// Grounding only: captions annotated beforehand.
void BM_Ground100(benchmark::State& state) {
  Fixture& f = Get();
  if (!f.error.empty()) {
    state.SkipWithError(f.error.c_str());
    return;
  }
  std::vector<grounding::Region> regions;
  for (size_t i = 0; i < f.captions.size(); ++i) {
    grounding::Region r;
    r.box = f.boxes[i];
    r.caption = *f.analyzer->Annotate(f.captions[i]);
    regions.push_back(std::move(r));
  }
  std::vector<common::AnnotatedPhrase> args;
  for (const auto& a : f.arguments) args.push_back(*f.analyzer->Annotate(a));
  const grounding::Grounder grounder(f.lexicon.get(), Params());
  std::vector<double> micros;
  size_t k = 0;
  for (auto _ : state) {
    const double t0 = ThreadMicros();
    auto result = grounder.Ground(args[k++ % args.size()], regions, grounding::Variant::kTtr);
    benchmark::DoNotOptimize(result);
    micros.push_back(ThreadMicros() - t0);
  }
  ReportP99(state, &micros);
}
BENCHMARK(BM_Ground100)->Unit(benchmark::kMicrosecond);

// The language part alone: annotate and SWI-encode the 100 captions (no cache).
void BM_Annotate100(benchmark::State& state) {
  Fixture& f = Get();
  if (!f.error.empty()) {
    state.SkipWithError(f.error.c_str());
    return;
  }
  std::vector<double> micros;
  for (auto _ : state) {
    const double t0 = ThreadMicros();
    for (const auto& c : f.captions) benchmark::DoNotOptimize(f.uncached->Annotate(c));
    micros.push_back(ThreadMicros() - t0);
  }
  ReportP99(state, &micros);
}
BENCHMARK(BM_Annotate100)->Unit(benchmark::kMicrosecond);

// Both: what a Ground on a fresh scene costs end to end inside one process.
void BM_AnnotateAndGround100(benchmark::State& state) {
  Fixture& f = Get();
  if (!f.error.empty()) {
    state.SkipWithError(f.error.c_str());
    return;
  }
  const grounding::Grounder grounder(f.lexicon.get(), Params());
  std::vector<double> micros;
  size_t k = 0;
  std::vector<grounding::Region> regions(f.captions.size());
  for (auto _ : state) {
    const double t0 = ThreadMicros();
    auto arg = f.uncached->Annotate(f.arguments[k++ % f.arguments.size()]);
    for (size_t i = 0; i < f.captions.size(); ++i) {
      regions[i].box = f.boxes[i];
      regions[i].caption = *f.uncached->Annotate(f.captions[i]);
    }
    auto result = grounder.Ground(*arg, regions, grounding::Variant::kTtr);
    benchmark::DoNotOptimize(result);
    micros.push_back(ThreadMicros() - t0);
  }
  ReportP99(state, &micros);
}
BENCHMARK(BM_AnnotateAndGround100)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
