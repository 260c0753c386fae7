// ttr-eval words --pairs F [--vectors V] [--json]: Spearman correlation between
// the cosine of word vectors and human similarity scores ("w1<TAB>w2<TAB>score",
// '#' comments). A word is looked up as is, then by its WordNet lemma; a
// multi-word entry ("trash can") missing as a whole is the mean of its words'
// vectors. Pairs with a word that has no vector count against coverage and are
// left out of the correlation.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "absl/flags/flag.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_split.h"
#include "nlohmann/json.hpp"
#include "services/language/embeddings.h"
#include "lexicon/wordnet.h"
#include "tools/eval/eval_flags.h"
#include "tools/eval/eval_tasks.h"

ABSL_FLAG(std::string, vectors, "", "words: GloVe-format vectors; \"\" = <models>/vectors.txt");

namespace eval {
namespace {

std::vector<double> Ranks(const std::vector<double>& x) {
  std::vector<size_t> order(x.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return x[a] < x[b]; });
  std::vector<double> r(x.size());
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() && x[order[j + 1]] == x[order[i]]) ++j;
    for (size_t k = i; k <= j; ++k) r[order[k]] = (i + j) / 2.0 + 1;  // Ties share the mean rank.
    i = j + 1;
  }
  return r;
}

double Pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t n = a.size();
  if (n < 2) return 0;
  double ma = 0, mb = 0;
  for (size_t i = 0; i < n; ++i) {
    ma += a[i];
    mb += b[i];
  }
  ma /= n;
  mb /= n;
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < n; ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0;
}

// The vector of an entry, or empty when none of its words has one.
std::vector<float> VectorOf(const language::Embeddings& e, const lexicon::WordNet& wn,
                            const std::string& entry) {
  const int d = e.dimension();
  auto single = [&](const std::string& w) -> const float* {
    if (const float* v = e.Find(w)) return v;
    return e.Find(wn.AnyLemma(w));
  };
  if (const float* v = single(entry)) return std::vector<float>(v, v + d);
  std::vector<std::string> words = absl::StrSplit(entry, ' ', absl::SkipEmpty());
  if (words.size() < 2) return {};
  std::vector<float> sum(d, 0.0f);
  for (const std::string& w : words) {
    const float* v = single(w);
    if (v == nullptr) return {};
    for (int i = 0; i < d; ++i) sum[i] += v[i];
  }
  return sum;
}

int RunWords() {
  const std::string pairs = absl::GetFlag(FLAGS_pairs);
  if (pairs.empty()) {
    std::cerr << "ttr-eval words: --pairs is required\n";
    return 2;
  }
  std::string path = absl::GetFlag(FLAGS_vectors);
  if (path.empty()) path = absl::GetFlag(FLAGS_models) + "/vectors.txt";
  auto embeddings = language::Embeddings::Load(path);
  auto wordnet = lexicon::WordNet::Open();
  if (!embeddings.ok() || !wordnet.ok()) {
    std::cerr << "ttr-eval words: "
              << (embeddings.ok() ? wordnet.status() : embeddings.status()) << "\n";
    return 1;
  }
  std::ifstream in(pairs);
  if (!in) {
    std::cerr << "ttr-eval words: cannot open " << pairs << "\n";
    return 1;
  }
  std::vector<double> human, model;
  int items = 0, line_number = 0;
  std::string line;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f = absl::StrSplit(line, '\t');
    double score = 0;
    if (f.size() != 3 || f[0].empty() || f[1].empty() || !absl::SimpleAtod(f[2], &score) ||
        !std::isfinite(score)) {
      std::cerr << pairs << ":" << line_number << ": expected word1<TAB>word2<TAB>score (skipped)\n";
      continue;
    }
    ++items;
    const std::vector<float> a = VectorOf(**embeddings, **wordnet, f[0]);
    const std::vector<float> b = VectorOf(**embeddings, **wordnet, f[1]);
    if (a.empty() || b.empty()) continue;
    human.push_back(score);
    model.push_back((*embeddings)->Cosine(a.data(), b.data()));
  }
  const double spearman = Pearson(Ranks(human), Ranks(model));
  const double coverage = items ? static_cast<double>(human.size()) / items : 0;
  if (absl::GetFlag(FLAGS_json)) {
    nlohmann::json j = {{"task", "words"}, {"data", pairs}, {"items", items}};
    j["systems"] = nlohmann::json::array(
        {{{"name", "vectors"}, {"vectors", path}, {"spearman", spearman}, {"coverage", coverage}}});
    std::cout << j.dump() << "\n";
  } else {
    std::printf("task: words   data: %s   items: %d\n\n", pairs.c_str(), items);
    std::printf("%-10s | %-40s | %-8s | %-8s | %s\n", "system", "vectors", "spearman", "coverage",
                "pairs");
    std::printf("%-10s | %-40s | %-8.3f | %-8.3f | %zu\n", "vectors", path.c_str(), spearman,
                coverage, human.size());
  }
  return 0;
}

const bool kWordsRegistered = RegisterTask("words", &RunWords);

}  // namespace
}  // namespace eval
