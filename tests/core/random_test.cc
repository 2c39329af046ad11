#include "ggk/core/random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <thread>
#include <vector>

namespace ggk {
namespace {

std::vector<std::uint64_t> Draw(Rng rng, int count) {
  std::vector<std::uint64_t> values(count);
  for (auto& v : values) v = rng.NextU64();
  return values;
}

TEST(Rng, SameSeedGivesSameSequence) {
  EXPECT_EQ(Draw(Rng(42), 100), Draw(Rng(42), 100));
  EXPECT_NE(Draw(Rng(42), 100), Draw(Rng(43), 100));
}

TEST(Rng, StreamsDependOnlyOnSeedTrialAndPurpose) {
  // Streams made in other threads, in another order, after other streams, agree exactly.
  std::vector<std::vector<std::uint64_t>> sequential;
  for (int t = 0; t < 8; ++t)
    sequential.push_back(Draw(Rng::ForStream(7, t, StreamPurpose::kSampling), 50));
  std::vector<std::vector<std::uint64_t>> threaded(8);
  std::vector<std::thread> threads;
  for (int t = 7; t >= 0; --t) {
    threads.emplace_back(
        [t, &threaded] { threaded[t] = Draw(Rng::ForStream(7, t, StreamPurpose::kSampling), 50); });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(sequential, threaded);
}

TEST(Rng, DistinctTrialsAndPurposesGiveDistinctStreams) {
  std::vector<std::vector<std::uint64_t>> all;
  for (std::uint64_t t = 0; t < 20; ++t) {
    for (auto p : {StreamPurpose::kSampling, StreamPurpose::kCenters, StreamPurpose::kGeneral}) {
      all.push_back(Draw(Rng::ForStream(1, t, p), 4));
    }
  }
  std::sort(all.begin(), all.end());
  EXPECT_EQ(std::adjacent_find(all.begin(), all.end()), all.end());
}

TEST(Rng, UniformIntIsUniform) {
  // Chi-square goodness of fit with 6 bins and 60000 draws; the 99.9% quantile of chi2(5) is 20.5.
  Rng rng(3);
  std::vector<int> counts(6, 0);
  const int draws = 60000;
  for (int i = 0; i < draws; ++i) ++counts[rng.UniformInt(6)];
  double chi2 = 0.0;
  for (int c : counts) chi2 += (c - draws / 6.0) * (c - draws / 6.0) / (draws / 6.0);
  EXPECT_LT(chi2, 20.5);
  EXPECT_EQ(Rng(5).UniformInt(1), 0u);
}

TEST(Rng, UniformDoubleIsInUnitIntervalWithMeanOneHalf) {
  Rng rng(11);
  double sum = 0.0;
  const int draws = 100000;
  for (int i = 0; i < draws; ++i) {
    const double u = rng.UniformDouble();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  // Standard error of the mean is sqrt(1/12 / draws) ~ 9e-4; allow 5 of them.
  EXPECT_NEAR(sum / draws, 0.5, 5 * 9.2e-4);
}

TEST(Rng, NormalFollowsTheStandardNormalDistribution) {
  Rng rng(99);
  const int n = 100000;
  std::vector<double> x(n);
  double sum = 0.0, squares = 0.0, fourth = 0.0;
  for (double& v : x) {
    v = rng.Normal();
    sum += v;
    squares += v * v;
    fourth += v * v * v * v;
  }
  // Moments within five standard errors: mean 0 (se 1/sqrt n), variance 1 (se sqrt(2/n)),
  // fourth moment 3 (se sqrt(96/n)).
  EXPECT_NEAR(sum / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(squares / n, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(fourth / n, 3.0, 5.0 * std::sqrt(96.0 / n));
  // Kolmogorov-Smirnov against the closed-form CDF; 1.63 / sqrt(n) is the 1% critical value.
  std::sort(x.begin(), x.end());
  double d = 0.0;
  for (int i = 0; i < n; ++i) {
    const double cdf = 0.5 * std::erfc(-x[static_cast<std::size_t>(i)] / std::sqrt(2.0));
    d = std::max({d, std::abs(cdf - static_cast<double>(i) / n),
                  std::abs(cdf - static_cast<double>(i + 1) / n)});
  }
  EXPECT_LT(d, 1.63 / std::sqrt(n));
}

TEST(Rng, ShuffleIsAPermutation) {
  std::vector<int> values(100);
  std::iota(values.begin(), values.end(), 0);
  Rng rng(9);
  rng.Shuffle(std::span<int>(values));
  std::vector<int> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> expected(100);
  std::iota(expected.begin(), expected.end(), 0);
  EXPECT_EQ(sorted, expected);
  EXPECT_NE(values, expected);
}

}  // namespace
}  // namespace ggk
