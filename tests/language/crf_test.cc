// The CRF against brute-force enumeration on tiny sequences.
#include "services/language/crf.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace language {
namespace {

// A model with 3 labels and 4 features with fixed pseudo-random weights.
CrfModel RandomModel(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  const int L = 3, F = 4;
  std::vector<double> params(F * L + L * L + 2 * L);
  for (double& p : params) p = u(rng);
  return CrfModel::FromParameters({"a", "b", "c"}, {"f0", "f1", "f2", "f3"}, params);
}

const FeatureSequence kSeq = {{"f0", "f1"}, {"f2"}, {"f1", "f3", "unknown"}, {"f0"}};

// Calls fn(labels) for every labelling of n positions over L labels.
template <typename Fn>
void Enumerate(int n, int L, Fn fn) {
  std::vector<int> y(n, 0);
  while (true) {
    fn(y);
    int i = 0;
    while (i < n && ++y[i] == L) y[i++] = 0;
    if (i == n) return;
  }
}

TEST(CrfTest, LogPartitionEqualsBruteForceSum) {
  const CrfModel m = RandomModel(1);
  double z = 0;
  Enumerate(4, 3, [&](const std::vector<int>& y) { z += std::exp(m.Score(kSeq, y)); });
  EXPECT_NEAR(m.LogPartition(kSeq), std::log(z), 1e-9);
}

TEST(CrfTest, ViterbiIsTheArgmax) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const CrfModel m = RandomModel(seed);
    double best = -1e300;
    std::vector<int> arg;
    Enumerate(4, 3, [&](const std::vector<int>& y) {
      const double s = m.Score(kSeq, y);
      if (s > best) {
        best = s;
        arg = y;
      }
    });
    EXPECT_EQ(m.Decode(kSeq).labels, arg) << "seed " << seed;
  }
}

TEST(CrfTest, MarginalsMatchBruteForceAndSumToOne) {
  const CrfModel m = RandomModel(7);
  std::vector<std::vector<double>> brute(4, std::vector<double>(3, 0));
  const double log_z = m.LogPartition(kSeq);
  Enumerate(4, 3, [&](const std::vector<int>& y) {
    const double p = std::exp(m.Score(kSeq, y) - log_z);
    for (int t = 0; t < 4; ++t) brute[t][y[t]] += p;
  });
  const CrfDecoding d = m.Decode(kSeq, /*with_marginals=*/true);
  for (int t = 0; t < 4; ++t) {
    double sum = 0;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(d.marginals[t][k], brute[t][k], 1e-9);
      sum += d.marginals[t][k];
    }
    EXPECT_NEAR(sum, 1.0, 1e-9);
    EXPECT_NEAR(d.confidence[t], brute[t][d.labels[t]], 1e-6);
  }
}

TEST(CrfTest, GradientMatchesFiniteDifferences) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const int L = 3, F = 4;
  std::vector<double> params(F * L + L * L + 2 * L);
  for (double& p : params) p = u(rng);
  const std::vector<CrfModel::IdExample> data = {
      {{{0, 1}, {2}, {1, 3}}, {0, 2, 1}},
      {{{3}, {0, 2}}, {1, 1}},
      {{{1}}, {2}},
  };
  std::vector<double> grad, unused;
  CrfModel::Objective(L, F, data, 0.3, params, &grad);
  const double h = 1e-6;
  for (size_t i = 0; i < params.size(); ++i) {
    std::vector<double> plus = params, minus = params;
    plus[i] += h;
    minus[i] -= h;
    const double numeric = (CrfModel::Objective(L, F, data, 0.3, plus, &unused) -
                            CrfModel::Objective(L, F, data, 0.3, minus, &unused)) /
                           (2 * h);
    EXPECT_NEAR(grad[i], numeric, 1e-5) << "parameter " << i;
  }
}

std::vector<CrfExample> ToyData() {
  return {
      {{{"w=red"}, {"w=cup"}}, {"attr", "obj"}},
      {{{"w=blue"}, {"w=mug"}}, {"attr", "obj"}},
      {{{"w=the"}, {"w=red"}, {"w=mug"}}, {"other", "attr", "obj"}},
      {{{"w=the"}, {"w=cup"}}, {"other", "obj"}},
  };
}

TEST(CrfTest, TrainingFitsSeparableDataAndIsDeterministic) {
  CrfTrainOptions options;
  options.l2 = 0.1;
  auto a = CrfModel::Train(ToyData(), options);
  auto b = CrfModel::Train(ToyData(), options);
  ASSERT_TRUE(a.ok() && b.ok());
  const CrfDecoding d = a->Decode({{"w=the"}, {"w=blue"}, {"w=cup"}});
  ASSERT_EQ(d.labels.size(), 3u);
  EXPECT_EQ(a->label_name(d.labels[0]), "other");
  EXPECT_EQ(a->label_name(d.labels[1]), "attr");
  EXPECT_EQ(a->label_name(d.labels[2]), "obj");
  const FeatureSequence probe = {{"w=red"}, {"w=mug"}};
  EXPECT_EQ(a->Score(probe, {0, 1}), b->Score(probe, {0, 1}));
}

TEST(CrfTest, TrainRejectsMismatchedLabels) {
  std::vector<CrfExample> bad = {{{{"w=a"}, {"w=b"}}, {"x"}}};
  EXPECT_EQ(CrfModel::Train(bad, {}).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(CrfModel::Train({}, {}).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(CrfTest, SaveLoadRoundTripKeepsScores) {
  auto m = CrfModel::Train(ToyData(), {});
  ASSERT_TRUE(m.ok());
  const std::string path = ::testing::TempDir() + "/crf_roundtrip.crf";
  ASSERT_TRUE(m->Save(path).ok());
  auto loaded = CrfModel::Load(path);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  const FeatureSequence probe = {{"w=the"}, {"w=red"}, {"w=cup"}};
  for (int y0 = 0; y0 < 3; ++y0) {
    EXPECT_NEAR(loaded->Score(probe, {y0, 1, 2}), m->Score(probe, {y0, 1, 2}), 1e-5);
  }
  EXPECT_NEAR(loaded->LogPartition(probe), m->LogPartition(probe), 1e-5);
}

TEST(CrfTest, LoadReportsMissingAndMalformedFiles) {
  EXPECT_EQ(CrfModel::Load("/nonexistent/model.crf").status().code(), absl::StatusCode::kNotFound);
  const std::string path = ::testing::TempDir() + "/bad.crf";
  {
    std::ofstream out(path);
    out << "ttr-crf 1\nlabels 2\na\nb\nfeatures 1\nw=x 0.5\n";  // One weight short.
  }
  EXPECT_EQ(CrfModel::Load(path).status().code(), absl::StatusCode::kDataLoss);
  {
    std::ofstream out(path);
    out << "ttr-crf 99\n";
  }
  EXPECT_EQ(CrfModel::Load(path).status().code(), absl::StatusCode::kFailedPrecondition);
}

TEST(CrfTest, EmptySequenceDecodesToNothing) {
  EXPECT_TRUE(RandomModel(1).Decode({}).labels.empty());
}

}  // namespace
}  // namespace language
