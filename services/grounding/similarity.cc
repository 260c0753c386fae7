#include "services/grounding/similarity.h"

#include <cmath>
#include <cstdlib>
#include <string>

namespace grounding {

std::vector<float> SwiVector(const common::AnnotatedPhrase& phrase,
                             const std::array<float, common::kNumSemanticClasses>& weights) {
  size_t dim = 0;
  for (const auto& v : phrase.class_vectors) dim = std::max(dim, v.size());
  std::vector<float> out(dim, 0.0f);
  for (int c = 0; c < common::kNumSemanticClasses; ++c) {
    const auto& v = phrase.class_vectors[c];
    if (v.size() != dim || weights[c] == 0) continue;
    for (size_t i = 0; i < dim; ++i) out[i] += weights[c] * v[i];
  }
  return out;
}

void Normalise(std::vector<float>* v) {
  double n = 0;
  for (float x : *v) n += static_cast<double>(x) * x;
  if (n <= 0 || !std::isfinite(n)) return;
  const float inv = static_cast<float>(1.0 / std::sqrt(n));
  for (float& x : *v) x *= inv;
}

float Dot(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.empty() || a.size() != b.size()) return 0;
  float s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

float Cosine(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.empty() || a.size() != b.size()) return 0;
  double ab = 0, aa = 0, bb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    ab += static_cast<double>(a[i]) * b[i];
    aa += static_cast<double>(a[i]) * a[i];
    bb += static_cast<double>(b[i]) * b[i];
  }
  if (aa <= 0 || bb <= 0) return 0;
  const double c = ab / std::sqrt(aa * bb);
  return std::isfinite(c) ? static_cast<float>(c) : 0.0f;
}

namespace {

bool IsPunctuation(const std::string& t) {
  return t.size() == 1 && std::string(",.!?;:").find(t[0]) != std::string::npos;
}

std::vector<std::string> Words(const common::AnnotatedPhrase& phrase) {
  std::vector<std::string> out;
  for (const auto& t : phrase.tokens) {
    if (!t.text.empty() && !IsPunctuation(t.text)) out.push_back(t.text);
  }
  return out;
}

}  // namespace

float MeteorScore(const common::AnnotatedPhrase& reference, const common::AnnotatedPhrase& candidate,
                  const Lexicon& lexicon) {
  const std::vector<std::string> ref = Words(reference), hyp = Words(candidate);
  if (ref.empty() || hyp.empty()) return 0;
  std::vector<int> ref_to_hyp(ref.size(), -1);
  std::vector<bool> hyp_used(hyp.size(), false);
  std::vector<std::string> ref_stem(ref.size()), hyp_stem(hyp.size());
  for (size_t i = 0; i < ref.size(); ++i) ref_stem[i] = lexicon.Stem(ref[i]);
  for (size_t j = 0; j < hyp.size(); ++j) hyp_stem[j] = lexicon.Stem(hyp[j]);
  for (int stage = 0; stage < 3; ++stage) {
    int last = -1;  // Prefer the hypothesis position right after the previous alignment.
    for (size_t i = 0; i < ref.size(); ++i) {
      if (ref_to_hyp[i] >= 0) {
        last = ref_to_hyp[i];
        continue;
      }
      int best = -1, best_dist = 1 << 30;
      for (size_t j = 0; j < hyp.size(); ++j) {
        if (hyp_used[j]) continue;
        bool match = stage == 0   ? ref[i] == hyp[j]
                     : stage == 1 ? ref_stem[i] == hyp_stem[j]
                                  : lexicon.Synonyms(ref[i], hyp[j]);
        if (!match) continue;
        const int dist = std::abs(static_cast<int>(j) - (last + 1));
        if (dist < best_dist) {
          best = static_cast<int>(j);
          best_dist = dist;
        }
      }
      if (best >= 0) {
        ref_to_hyp[i] = best;
        hyp_used[best] = true;
        last = best;
      }
    }
  }
  int matches = 0, chunks = 0, prev = -2;
  for (size_t i = 0; i < ref.size(); ++i) {
    if (ref_to_hyp[i] < 0) {
      prev = -2;
      continue;
    }
    ++matches;
    if (ref_to_hyp[i] != prev + 1) ++chunks;
    prev = ref_to_hyp[i];
  }
  if (matches == 0) return 0;
  const double p = static_cast<double>(matches) / hyp.size();
  const double r = static_cast<double>(matches) / ref.size();
  const double fmean = 10 * p * r / (r + 9 * p);
  const double frag = static_cast<double>(chunks) / matches;
  const double penalty = 0.5 * frag * frag * frag;
  return static_cast<float>(fmean * (1 - penalty));
}

}  // namespace grounding
