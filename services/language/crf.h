// A linear-chain conditional random field over string features: the score of
// a label sequence y for observations x is
//   sum_t [ sum_{f in x_t} W[f][y_t] + T[y_{t-1}][y_t] ] + S[y_0] + E[y_{n-1}],
// trained by L2-regularised maximum likelihood with L-BFGS (LBFGS++), decoded
// by Viterbi, with forward-backward marginals as per-token confidence. A
// sequence of length one is a maximum-entropy classifier (the task model).
// Training is deterministic (features are numbered in first-seen order, the
// optimiser is single-threaded). Immutable after Train/Load; thread-safe.
#ifndef TTR_SERVICES_LANGUAGE_CRF_H_
#define TTR_SERVICES_LANGUAGE_CRF_H_

#include <string>
#include <vector>

#include "absl/container/flat_hash_map.h"
#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace language {

// Observation features of each position (strings such as "w=cup", "pos-1=a").
using FeatureSequence = std::vector<std::vector<std::string>>;

struct CrfExample {
  FeatureSequence features;
  std::vector<std::string> labels;  // One per position.
};

struct CrfTrainOptions {
  double l2 = 1.0;          // L2 penalty lambda/2 * ||w||^2 (sum over examples, not averaged).
  int max_iterations = 200; // L-BFGS iterations.
  double epsilon = 1e-4;    // Relative gradient-norm stopping criterion.
  int min_feature_count = 1;  // Features seen fewer times in training are dropped.
};

// Decoded labels with the marginal probability of each chosen label.
struct CrfDecoding {
  std::vector<int> labels;          // Label indices, see CrfModel::label_name.
  std::vector<float> confidence;    // P(y_t = labels[t] | x), forward-backward.
  // Full marginals [t][label]; filled only when asked for.
  std::vector<std::vector<double>> marginals;
};

class CrfModel {
 public:
  static constexpr int kFormatVersion = 1;

  // Fails with kInvalidArgument on an empty set, a feature/label length mismatch
  // or an empty sequence.
  static absl::StatusOr<CrfModel> Train(const std::vector<CrfExample>& examples,
                                        const CrfTrainOptions& options);
  // Reads a model written by Save; kNotFound / kDataLoss (naming the line) on a
  // missing or malformed file, kFailedPrecondition on a different format version.
  static absl::StatusOr<CrfModel> Load(const std::string& path);
  absl::Status Save(const std::string& path) const;

  // Viterbi labels plus marginals of the chosen labels. An empty sequence gives
  // an empty decoding. Features unknown to the model are ignored.
  CrfDecoding Decode(const FeatureSequence& features, bool with_marginals = false) const;

  int num_labels() const { return static_cast<int>(labels_.size()); }
  int num_features() const { return static_cast<int>(feature_names_.size()); }
  const std::string& label_name(int i) const { return labels_[i]; }
  int LabelIndex(const std::string& name) const;  // -1 when unknown.

  // --- For tests (brute-force checks) and the trainer. ---
  // Unnormalised score of `labels` for `features`.
  double Score(const FeatureSequence& features, const std::vector<int>& labels) const;
  // log Z(x).
  double LogPartition(const FeatureSequence& features) const;
  // Number of parameters and the objective (NLL + L2) with its gradient at
  // `params`, over `examples` already mapped to ids.
  struct IdExample {
    std::vector<std::vector<int>> features;
    std::vector<int> labels;
  };
  static double Objective(int num_labels, int num_features, const std::vector<IdExample>& data,
                          double l2, const std::vector<double>& params,
                          std::vector<double>* gradient);
  // Builds a model with explicit parameters (tests). Layout of `params`:
  // W (num_features x L, row-major), T (L x L), S (L), E (L).
  static CrfModel FromParameters(std::vector<std::string> labels,
                                 std::vector<std::string> features, std::vector<double> params);

 private:
  std::vector<std::vector<int>> MapFeatures(const FeatureSequence& features) const;
  // Node potentials [t][y] = sum_f W[f][y] (+ S at 0, + E at n-1).
  std::vector<double> NodeScores(const std::vector<std::vector<int>>& ids) const;

  std::vector<std::string> labels_;
  std::vector<std::string> feature_names_;
  absl::flat_hash_map<std::string, int> feature_index_;
  std::vector<double> params_;
};

}  // namespace language

#endif  // TTR_SERVICES_LANGUAGE_CRF_H_
