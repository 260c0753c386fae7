#include "services/language/crf.h"

#include <LBFGS.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "absl/strings/str_cat.h"

namespace language {
namespace {

double LogSumExp(const double* v, int n) {
  double m = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) m = std::max(m, v[i]);
  if (!std::isfinite(m)) return m;
  double s = 0;
  for (int i = 0; i < n; ++i) s += std::exp(v[i] - m);
  return m + std::log(s);
}

struct Layout {
  int L, F;
  size_t W(int f, int y) const { return static_cast<size_t>(f) * L + y; }
  size_t T(int a, int b) const { return static_cast<size_t>(F) * L + a * L + b; }
  size_t S(int y) const { return static_cast<size_t>(F) * L + L * L + y; }
  size_t E(int y) const { return static_cast<size_t>(F) * L + L * L + L + y; }
  size_t size() const { return static_cast<size_t>(F) * L + L * L + 2 * L; }
};

// node[t*L+y] from feature ids.
void Nodes(const Layout& lay, const double* p, const std::vector<std::vector<int>>& ids,
           std::vector<double>* node) {
  const int n = static_cast<int>(ids.size()), L = lay.L;
  node->assign(static_cast<size_t>(n) * L, 0.0);
  for (int t = 0; t < n; ++t) {
    double* row = node->data() + static_cast<size_t>(t) * L;
    for (int f : ids[t]) {
      const double* w = p + lay.W(f, 0);
      for (int y = 0; y < L; ++y) row[y] += w[y];
    }
  }
  if (n > 0) {
    for (int y = 0; y < L; ++y) {
      (*node)[y] += p[lay.S(y)];
      (*node)[static_cast<size_t>(n - 1) * L + y] += p[lay.E(y)];
    }
  }
}

// Forward/backward in log space; returns log Z.
double ForwardBackward(const Layout& lay, const double* p, const std::vector<double>& node, int n,
                       std::vector<double>* alpha, std::vector<double>* beta) {
  const int L = lay.L;
  alpha->assign(static_cast<size_t>(n) * L, 0.0);
  beta->assign(static_cast<size_t>(n) * L, 0.0);
  std::vector<double> tmp(L);
  for (int y = 0; y < L; ++y) (*alpha)[y] = node[y];
  for (int t = 1; t < n; ++t) {
    for (int y = 0; y < L; ++y) {
      for (int a = 0; a < L; ++a) tmp[a] = (*alpha)[(t - 1) * L + a] + p[lay.T(a, y)];
      (*alpha)[t * L + y] = node[t * L + y] + LogSumExp(tmp.data(), L);
    }
  }
  for (int t = n - 2; t >= 0; --t) {
    for (int y = 0; y < L; ++y) {
      for (int b = 0; b < L; ++b) {
        tmp[b] = p[lay.T(y, b)] + node[(t + 1) * L + b] + (*beta)[(t + 1) * L + b];
      }
      (*beta)[t * L + y] = LogSumExp(tmp.data(), L);
    }
  }
  return LogSumExp(alpha->data() + static_cast<size_t>(n - 1) * L, L);
}

}  // namespace

double CrfModel::Objective(int num_labels, int num_features, const std::vector<IdExample>& data,
                           double l2, const std::vector<double>& params,
                           std::vector<double>* gradient) {
  const Layout lay{num_labels, num_features};
  const int L = num_labels;
  const double* p = params.data();
  gradient->assign(params.size(), 0.0);
  double* g = gradient->data();
  double nll = 0;
  std::vector<double> node, alpha, beta;
  for (const IdExample& ex : data) {
    const int n = static_cast<int>(ex.labels.size());
    if (n == 0) continue;
    Nodes(lay, p, ex.features, &node);
    const double log_z = ForwardBackward(lay, p, node, n, &alpha, &beta);
    // Gold score and empirical counts (subtracted).
    double gold = 0;
    for (int t = 0; t < n; ++t) {
      const int y = ex.labels[t];
      gold += node[t * L + y];
      for (int f : ex.features[t]) g[lay.W(f, y)] -= 1;
      if (t > 0) {
        gold += p[lay.T(ex.labels[t - 1], y)];
        g[lay.T(ex.labels[t - 1], y)] -= 1;
      }
    }
    g[lay.S(ex.labels[0])] -= 1;
    g[lay.E(ex.labels[n - 1])] -= 1;
    nll += log_z - gold;
    // Expected counts.
    for (int t = 0; t < n; ++t) {
      for (int y = 0; y < L; ++y) {
        const double m = std::exp(alpha[t * L + y] + beta[t * L + y] - log_z);
        for (int f : ex.features[t]) g[lay.W(f, y)] += m;
        if (t == 0) g[lay.S(y)] += m;
        if (t == n - 1) g[lay.E(y)] += m;
      }
      if (t > 0) {
        for (int a = 0; a < L; ++a) {
          for (int b = 0; b < L; ++b) {
            g[lay.T(a, b)] += std::exp(alpha[(t - 1) * L + a] + p[lay.T(a, b)] + node[t * L + b] +
                                       beta[t * L + b] - log_z);
          }
        }
      }
    }
  }
  double reg = 0;
  for (size_t i = 0; i < params.size(); ++i) {
    reg += params[i] * params[i];
    g[i] += l2 * params[i];
  }
  return nll + 0.5 * l2 * reg;
}

absl::StatusOr<CrfModel> CrfModel::Train(const std::vector<CrfExample>& examples,
                                         const CrfTrainOptions& options) {
  if (examples.empty()) return absl::InvalidArgumentError("crf: no training examples");
  CrfModel model;
  absl::flat_hash_map<std::string, int> label_index;
  absl::flat_hash_map<std::string, int> counts;
  for (size_t i = 0; i < examples.size(); ++i) {
    const CrfExample& ex = examples[i];
    if (ex.labels.empty() || ex.labels.size() != ex.features.size()) {
      return absl::InvalidArgumentError(
          absl::StrCat("crf: example ", i, " has ", ex.features.size(), " positions and ",
                       ex.labels.size(), " labels"));
    }
    for (const std::string& l : ex.labels) {
      if (label_index.try_emplace(l, static_cast<int>(model.labels_.size())).second) {
        model.labels_.push_back(l);
      }
    }
    for (const auto& fs : ex.features) {
      for (const std::string& f : fs) ++counts[f];
    }
  }
  // Features in first-seen order (deterministic).
  for (const CrfExample& ex : examples) {
    for (const auto& fs : ex.features) {
      for (const std::string& f : fs) {
        if (counts[f] < options.min_feature_count || model.feature_index_.contains(f)) continue;
        model.feature_index_.emplace(f, static_cast<int>(model.feature_names_.size()));
        model.feature_names_.push_back(f);
      }
    }
  }
  std::vector<IdExample> data;
  data.reserve(examples.size());
  for (const CrfExample& ex : examples) {
    IdExample id;
    id.features = model.MapFeatures(ex.features);
    for (const std::string& l : ex.labels) id.labels.push_back(label_index[l]);
    data.push_back(std::move(id));
  }
  const int L = model.num_labels(), F = model.num_features();
  const Layout lay{L, F};
  Eigen::VectorXd x = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(lay.size()));
  LBFGSpp::LBFGSParam<double> param;
  param.epsilon = options.epsilon;
  param.max_iterations = options.max_iterations;
  param.max_linesearch = 40;
  LBFGSpp::LBFGSSolver<double> solver(param);
  std::vector<double> params(lay.size()), grad;
  auto fn = [&](const Eigen::VectorXd& v, Eigen::VectorXd& g) {
    for (size_t i = 0; i < params.size(); ++i) params[i] = v[static_cast<Eigen::Index>(i)];
    const double f = Objective(L, F, data, options.l2, params, &grad);
    for (size_t i = 0; i < grad.size(); ++i) g[static_cast<Eigen::Index>(i)] = grad[i];
    return f;
  };
  double fx = 0;
  // LBFGS++ reports failure to converge further (line search) through an
  // exception; a model at the last accepted point is still the best we have.
  try {
    solver.minimize(fn, x, fx);
  } catch (const std::exception&) {
  }
  model.params_.assign(x.data(), x.data() + x.size());
  return model;
}

std::vector<std::vector<int>> CrfModel::MapFeatures(const FeatureSequence& features) const {
  std::vector<std::vector<int>> ids(features.size());
  for (size_t t = 0; t < features.size(); ++t) {
    ids[t].reserve(features[t].size());
    for (const std::string& f : features[t]) {
      auto it = feature_index_.find(f);
      if (it != feature_index_.end()) ids[t].push_back(it->second);
    }
  }
  return ids;
}

std::vector<double> CrfModel::NodeScores(const std::vector<std::vector<int>>& ids) const {
  std::vector<double> node;
  Nodes(Layout{num_labels(), num_features()}, params_.data(), ids, &node);
  return node;
}

CrfDecoding CrfModel::Decode(const FeatureSequence& features, bool with_marginals) const {
  CrfDecoding out;
  const int n = static_cast<int>(features.size()), L = num_labels();
  if (n == 0 || L == 0) return out;
  const Layout lay{L, num_features()};
  const double* p = params_.data();
  const std::vector<double> node = NodeScores(MapFeatures(features));
  // Viterbi.
  std::vector<double> delta(static_cast<size_t>(n) * L);
  std::vector<int> back(static_cast<size_t>(n) * L, 0);
  for (int y = 0; y < L; ++y) delta[y] = node[y];
  for (int t = 1; t < n; ++t) {
    for (int y = 0; y < L; ++y) {
      double best = -std::numeric_limits<double>::infinity();
      int arg = 0;
      for (int a = 0; a < L; ++a) {
        const double s = delta[(t - 1) * L + a] + p[lay.T(a, y)];
        if (s > best) {
          best = s;
          arg = a;
        }
      }
      delta[t * L + y] = best + node[t * L + y];
      back[t * L + y] = arg;
    }
  }
  out.labels.assign(n, 0);
  int y = static_cast<int>(std::max_element(delta.begin() + (n - 1) * L, delta.end()) -
                           (delta.begin() + (n - 1) * L));
  for (int t = n - 1; t >= 0; --t) {
    out.labels[t] = y;
    if (t > 0) y = back[t * L + y];
  }
  // Marginals.
  std::vector<double> alpha, beta;
  const double log_z = ForwardBackward(lay, p, node, n, &alpha, &beta);
  out.confidence.resize(n);
  if (with_marginals) out.marginals.assign(n, std::vector<double>(L));
  for (int t = 0; t < n; ++t) {
    out.confidence[t] = static_cast<float>(
        std::exp(alpha[t * L + out.labels[t]] + beta[t * L + out.labels[t]] - log_z));
    if (with_marginals) {
      for (int k = 0; k < L; ++k) {
        out.marginals[t][k] = std::exp(alpha[t * L + k] + beta[t * L + k] - log_z);
      }
    }
  }
  return out;
}

int CrfModel::LabelIndex(const std::string& name) const {
  for (int i = 0; i < num_labels(); ++i) {
    if (labels_[i] == name) return i;
  }
  return -1;
}

double CrfModel::Score(const FeatureSequence& features, const std::vector<int>& labels) const {
  const std::vector<double> node = NodeScores(MapFeatures(features));
  const Layout lay{num_labels(), num_features()};
  double s = 0;
  for (size_t t = 0; t < labels.size(); ++t) {
    s += node[t * lay.L + labels[t]];
    if (t > 0) s += params_[lay.T(labels[t - 1], labels[t])];
  }
  return s;
}

double CrfModel::LogPartition(const FeatureSequence& features) const {
  const int n = static_cast<int>(features.size());
  const Layout lay{num_labels(), num_features()};
  std::vector<double> alpha, beta;
  return ForwardBackward(lay, params_.data(), NodeScores(MapFeatures(features)), n, &alpha,
                         &beta);
}

CrfModel CrfModel::FromParameters(std::vector<std::string> labels,
                                  std::vector<std::string> features, std::vector<double> params) {
  CrfModel m;
  m.labels_ = std::move(labels);
  m.feature_names_ = std::move(features);
  for (size_t i = 0; i < m.feature_names_.size(); ++i) {
    m.feature_index_.emplace(m.feature_names_[i], static_cast<int>(i));
  }
  m.params_ = std::move(params);
  m.params_.resize(Layout{m.num_labels(), m.num_features()}.size(), 0.0);
  return m;
}

absl::Status CrfModel::Save(const std::string& path) const {
  std::ofstream out(path);
  if (!out) return absl::PermissionDeniedError(absl::StrCat("crf: cannot write ", path));
  const Layout lay{num_labels(), num_features()};
  out.precision(9);
  out << "ttr-crf " << kFormatVersion << "\n";
  out << "labels " << num_labels() << "\n";
  for (const std::string& l : labels_) out << l << "\n";
  // Features whose weights are all ~0 are dropped to keep the file small.
  int kept = 0;
  for (int f = 0; f < num_features(); ++f) {
    for (int y = 0; y < lay.L; ++y) {
      if (std::abs(params_[lay.W(f, y)]) > 1e-6) {
        ++kept;
        break;
      }
    }
  }
  out << "features " << kept << "\n";
  for (int f = 0; f < num_features(); ++f) {
    bool any = false;
    for (int y = 0; y < lay.L; ++y) any = any || std::abs(params_[lay.W(f, y)]) > 1e-6;
    if (!any) continue;
    out << feature_names_[f];
    for (int y = 0; y < lay.L; ++y) out << ' ' << static_cast<float>(params_[lay.W(f, y)]);
    out << "\n";
  }
  out << "transitions\n";
  for (size_t i = lay.T(0, 0); i < lay.size(); ++i) out << params_[i] << "\n";
  out.close();
  if (!out) return absl::DataLossError(absl::StrCat("crf: error writing ", path));
  return absl::OkStatus();
}

absl::StatusOr<CrfModel> CrfModel::Load(const std::string& path) {
  std::ifstream in(path);
  if (!in) return absl::NotFoundError(absl::StrCat("crf: cannot open ", path));
  int line_number = 0;
  std::string line;
  auto next = [&]() -> bool {
    ++line_number;
    return static_cast<bool>(std::getline(in, line));
  };
  auto bad = [&](const std::string& what) {
    return absl::DataLossError(absl::StrCat(path, ":", line_number, ": ", what));
  };
  if (!next() || line.rfind("ttr-crf ", 0) != 0) return bad("not a ttr-crf model");
  if (std::atoi(line.c_str() + 8) != kFormatVersion) {
    return absl::FailedPreconditionError(absl::StrCat(path, ": model format ", line.substr(8),
                                                      ", this build reads ", kFormatVersion));
  }
  int num_labels = 0;
  if (!next() || std::sscanf(line.c_str(), "labels %d", &num_labels) != 1 || num_labels <= 0 ||
      num_labels > 1000) {
    return bad("expected 'labels N'");
  }
  std::vector<std::string> labels;
  for (int i = 0; i < num_labels; ++i) {
    if (!next() || line.empty()) return bad("expected a label");
    labels.push_back(line);
  }
  int num_features = 0;
  if (!next() || std::sscanf(line.c_str(), "features %d", &num_features) != 1 ||
      num_features < 0) {
    return bad("expected 'features N'");
  }
  std::vector<std::string> names;
  names.reserve(num_features);
  std::vector<double> params(static_cast<size_t>(num_features) * num_labels);
  for (int f = 0; f < num_features; ++f) {
    if (!next()) return bad("missing feature rows");
    // The feature name is everything before the last num_labels fields.
    size_t pos = line.size();
    for (int y = 0; y < num_labels; ++y) {
      pos = line.rfind(' ', pos - 1);
      if (pos == std::string::npos || pos == 0) return bad("malformed feature row");
    }
    names.push_back(line.substr(0, pos));
    const char* p = line.c_str() + pos;
    for (int y = 0; y < num_labels; ++y) {
      char* end = nullptr;
      params[static_cast<size_t>(f) * num_labels + y] = std::strtod(p, &end);
      if (end == p) return bad("malformed weight");
      p = end;
    }
  }
  if (!next() || line != "transitions") return bad("expected 'transitions'");
  const size_t rest = static_cast<size_t>(num_labels) * num_labels + 2 * num_labels;
  for (size_t i = 0; i < rest; ++i) {
    if (!next()) return bad("missing transition weights");
    char* end = nullptr;
    params.push_back(std::strtod(line.c_str(), &end));
    if (end == line.c_str()) return bad("malformed transition weight");
  }
  return FromParameters(std::move(labels), std::move(names), std::move(params));
}

}  // namespace language
