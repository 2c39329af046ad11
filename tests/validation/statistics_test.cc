#include "ggk/validation/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "ggk/core/error.h"

namespace ggk {
namespace {

// Closed forms of Student's t CDF for 1, 2 and 4 degrees of freedom.
double Cdf1(double t) { return 0.5 + std::atan(t) / std::numbers::pi; }
double Cdf2(double t) { return 0.5 + t / (2.0 * std::sqrt(2.0 + t * t)); }
double Cdf4(double t) {
  const double x = t / std::sqrt(4.0 + t * t);  // sin of the angle with tan = t / 2
  return 0.5 + 0.75 * x * (1.0 - x * x / 3.0);
}

TEST(Statistics, StudentTCdfMatchesClosedForms) {
  for (double t : {-30.0, -4.2, -1.0, -0.3, 0.0, 0.2, 1.0, 2.5, 7.0, 100.0}) {
    EXPECT_NEAR(StudentTCdf(t, 1), Cdf1(t), 1e-12) << t;
    EXPECT_NEAR(StudentTCdf(t, 2), Cdf2(t), 1e-12) << t;
    EXPECT_NEAR(StudentTCdf(t, 4), Cdf4(t), 1e-12) << t;
  }
  // Large df approaches the normal: Phi(1.96) = 0.9750021048517795.
  EXPECT_NEAR(StudentTCdf(1.96, 1e7), 0.9750021048517795, 1e-7);
  EXPECT_THROW(StudentTCdf(1.0, 0.0), InvalidArgument);
}

TEST(Statistics, QuantilesInvertTheCdf) {
  // Tabulated two-sided 95% values.
  EXPECT_NEAR(StudentTQuantile(0.975, 1), 12.706204736174698, 1e-9);
  EXPECT_NEAR(StudentTQuantile(0.975, 4), 2.7764451051977987, 1e-10);
  EXPECT_NEAR(StudentTQuantile(0.975, 29), 2.045229642132703, 1e-10);
  // Closed form for df = 2: t = (2q - 1) sqrt(2 / (1 - (2q - 1)^2)).
  for (double q : {0.01, 0.2, 0.6, 0.99}) {
    const double a = 2 * q - 1;
    EXPECT_NEAR(StudentTQuantile(q, 2), a * std::sqrt(2.0 / (1.0 - a * a)), 1e-10) << q;
  }
  EXPECT_EQ(StudentTQuantile(0.5, 7), 0.0);
}

TEST(Statistics, PercentilesInterpolateLikeNumpy) {
  const std::vector<double> x = {4, 1, 3, 2, 5};
  EXPECT_EQ(Percentile(x, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(Percentile(x, 0.1), 1.4);  // position 0.4 between 1 and 2
  EXPECT_DOUBLE_EQ(Percentile(x, 0.9), 4.6);
  EXPECT_EQ(Percentile(x, 0.0), 1.0);
  EXPECT_EQ(Percentile(x, 1.0), 5.0);
  EXPECT_TRUE(std::isnan(Percentile({}, 0.5)));
}

TEST(Statistics, PairedDifferenceOfAKnownSample) {
  // Differences 1, 2, 3, 4, 5: mean 3, sd sqrt(2.5), se sqrt(0.5), t = 3 / sqrt(0.5), df 4.
  const std::vector<double> b = {10, 20, 30, 40, 50};
  const std::vector<double> a = {11, 22, 33, 44, 55};
  const Comparison c = ComparePaired(a, b);
  EXPECT_TRUE(c.paired);
  EXPECT_DOUBLE_EQ(c.difference, 3.0);
  EXPECT_NEAR(c.t, 3.0 / std::sqrt(0.5), 1e-12);
  EXPECT_EQ(c.df, 4.0);
  const double half = 2.7764451051977987 * std::sqrt(0.5);
  EXPECT_NEAR(c.low, 3.0 - half, 1e-9);
  EXPECT_NEAR(c.high, 3.0 + half, 1e-9);
  EXPECT_NEAR(c.p_value, 2.0 * Cdf4(-3.0 / std::sqrt(0.5)), 1e-12);
  // The t interval lies above 0, but five trials cannot reject by the signed-rank test (its
  // smallest two-sided p is 2 / 32), so neither claim is decided.
  EXPECT_GT(c.low, 0.0);
  EXPECT_DOUBLE_EQ(c.signed_rank.p_value, 2.0 / 32.0);
  EXPECT_EQ(Verdict(c, +1), "inconclusive");
  EXPECT_EQ(Verdict(c, -1), "inconclusive");
  // At the 90% level it can (0.0625 < 0.1), and both tests agree.
  EXPECT_EQ(Verdict(ComparePaired(a, b, 0.9), +1, 0.9), "reproduced");
  EXPECT_EQ(Verdict(ComparePaired(a, b, 0.9), -1, 0.9), "not reproduced");
  // Paired beats unpaired here: the between-trial spread cancels.
  EXPECT_EQ(Verdict(CompareWelch(a, b), +1), "inconclusive");
}

TEST(Statistics, WelchOfAKnownSample) {
  // a: mean 2.5, variance 5/3; b: mean 6, variance 10.
  const std::vector<double> a = {1, 2, 3, 4};
  const std::vector<double> b = {2, 4, 6, 8, 10};
  const Comparison c = CompareWelch(a, b);
  const double va = (5.0 / 3.0) / 4.0;
  const double vb = 10.0 / 5.0;
  EXPECT_FALSE(c.paired);
  EXPECT_DOUBLE_EQ(c.difference, -3.5);
  EXPECT_NEAR(c.t, -3.5 / std::sqrt(va + vb), 1e-12);
  EXPECT_NEAR(c.df, (va + vb) * (va + vb) / (va * va / 3.0 + vb * vb / 4.0), 1e-12);
  EXPECT_NEAR(c.p_value, 2.0 * StudentTCdf(c.t, c.df), 1e-15);
  EXPECT_GT(c.p_value, 0.05);
  EXPECT_EQ(Verdict(c, -1), "inconclusive");
  EXPECT_THROW(CompareWelch({1}, b), InvalidArgument);
  EXPECT_THROW(ComparePaired(a, b), InvalidArgument);
}

// Equal trials are an exact statement, not a t statistic: "A > B" is false when A = B in every
// trial, and a constant shift is A > B in every trial.
TEST(Statistics, IdenticalRunsGiveAZeroWidthInterval) {
  const Comparison same = ComparePaired({1, 2, 3}, {1, 2, 3});
  EXPECT_TRUE(same.constant);
  EXPECT_EQ(same.difference, 0.0);
  EXPECT_EQ(same.p_value, 1.0);
  EXPECT_EQ(Verdict(same, 1), "not reproduced");
  EXPECT_EQ(Verdict(same, -1), "not reproduced");
  const Comparison shifted = ComparePaired({2, 3, 4}, {1, 2, 3});
  EXPECT_TRUE(shifted.constant);
  EXPECT_EQ(shifted.low, 1.0);
  EXPECT_EQ(Verdict(shifted, 1), "reproduced");
  EXPECT_EQ(Verdict(shifted, -1), "not reproduced");
  const Comparison welch = CompareWelch({0.5, 0.5, 0.5}, {0.5, 0.5});
  EXPECT_TRUE(welch.constant);
  EXPECT_EQ(welch.difference, 0.0);
  EXPECT_EQ(Verdict(welch, 1), "not reproduced");
}

// Differences that are one number up to rounding (0.3 - 0.1 against 0.5 - 0.3, and so on) used to
// give t = 1e16 and "reproduced" from a spread of one ulp.
TEST(Statistics, DifferencesEqualUpToRoundingAreConstant) {
  const std::vector<double> a{0.1 + 0.2, 0.7, 1.1 + 2.2, 0.9};
  std::vector<double> b;
  for (double v : a) b.push_back(v - 0.2);
  const Comparison c = ComparePaired(a, b);
  EXPECT_TRUE(c.constant);
  EXPECT_DOUBLE_EQ(c.difference, a[0] - b[0]);
  EXPECT_EQ(c.low, c.high);
  EXPECT_EQ(Verdict(c, 1), "reproduced");
  // Equal up to rounding: the difference is 0, and A > B is not reproduced.
  std::vector<double> noisy;
  for (double v : a) noisy.push_back(v * (1.0 + 2e-16));
  const Comparison equal = ComparePaired(a, noisy);
  EXPECT_TRUE(equal.constant);
  EXPECT_EQ(equal.difference, 0.0);
  EXPECT_EQ(Verdict(equal, 1), "not reproduced");
  // A real spread is not constant.
  EXPECT_FALSE(ComparePaired({1.0, 2.0, 3.0}, {0.9, 2.0, 2.95}).constant);
}

// The oracle: W+ from ranks computed by counting (the number of smaller magnitudes plus half the
// equal ones), and the p-value by enumerating all 2^n sign patterns of those ranks.
struct BruteSignedRank {
  int n = 0;
  double w_plus = 0.0;
  double p_value = 1.0;
};

BruteSignedRank BruteForce(const std::vector<double>& d) {
  std::vector<double> m;
  std::vector<bool> positive;
  for (double v : d) {
    if (v == 0.0) continue;
    m.push_back(std::abs(v));
    positive.push_back(v > 0);
  }
  BruteSignedRank r;
  r.n = static_cast<int>(m.size());
  if (r.n == 0) return r;
  std::vector<double> rank(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) {
    double smaller = 0, equal = 0;
    for (double x : m) {
      if (x < m[i]) ++smaller;
      if (x == m[i]) ++equal;
    }
    rank[i] = smaller + (equal + 1) / 2;
  }
  for (std::size_t i = 0; i < m.size(); ++i)
    if (positive[i]) r.w_plus += rank[i];
  double below = 0, above = 0;
  const unsigned patterns = 1u << m.size();
  for (unsigned mask = 0; mask < patterns; ++mask) {
    double w = 0;
    for (std::size_t i = 0; i < m.size(); ++i)
      if (mask & (1u << i)) w += rank[i];
    if (w <= r.w_plus + 1e-9) ++below;
    if (w >= r.w_plus - 1e-9) ++above;
  }
  r.p_value = std::min(1.0, 2.0 * std::min(below, above) / patterns);
  return r;
}

TEST(Statistics, SignedRankMatchesEveryPatternOfSigns) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.3, 1.0);
  int checked = 0;
  for (int n = 1; n <= 14; ++n) {
    for (int repeat = 0; repeat < 6; ++repeat) {
      std::vector<double> d(n);
      // Rounded to one decimal in half of the cases: ties and zeros.
      for (double& v : d) v = repeat % 2 ? std::round(normal(rng) * 10) / 10 : normal(rng);
      const SignedRankTest test = WilcoxonSignedRank(d);
      const BruteSignedRank oracle = BruteForce(d);
      ASSERT_EQ(test.n, oracle.n);
      EXPECT_DOUBLE_EQ(test.w_plus, oracle.w_plus);
      EXPECT_NEAR(test.p_value, oracle.p_value, 1e-12) << "n " << n << " repeat " << repeat;
      EXPECT_TRUE(test.exact);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 84);
  // All positive: the smallest p-value of n = 5 is 2 / 32.
  EXPECT_DOUBLE_EQ(WilcoxonSignedRank({1, 2, 3, 4, 5}).p_value, 2.0 / 32.0);
  EXPECT_EQ(WilcoxonSignedRank({1, 2, 3, 4, 5}).direction(), 1);
  EXPECT_EQ(WilcoxonSignedRank({0, 0}).n, 0);
  EXPECT_EQ(WilcoxonSignedRank({0, 0}).p_value, 1.0);
  EXPECT_THROW(WilcoxonSignedRank({1.0, std::nan("")}), InvalidArgument);
}

// Beyond 50 nonzero differences: the normal approximation. Without ties at n = 60 it is within
// 0.01 of the exact tail, counted here over the 2^60 sign patterns of the ranks 1..60 by
// dynamic programming.
TEST(Statistics, SignedRankNormalApproximationAgreesWithTheExactTail) {
  std::mt19937_64 rng(11);
  const int n = 60;
  for (double shift : {0.0, 0.2, 0.4}) {
    std::normal_distribution<double> normal(shift, 1.0);
    std::vector<double> d(n);
    for (double& v : d) v = normal(rng);
    const SignedRankTest test = WilcoxonSignedRank(d);
    EXPECT_FALSE(test.exact);
    // Exact: ways[w] = the number of subsets of {1..n} with sum w.
    std::vector<double> ways(n * (n + 1) / 2 + 1, 0.0);
    ways[0] = 1;
    for (int r = 1; r <= n; ++r)
      for (int w = static_cast<int>(ways.size()) - 1; w >= r; --w) ways[w] += ways[w - r];
    double below = 0, above = 0, all = 0;
    for (std::size_t w = 0; w < ways.size(); ++w) {
      all += ways[w];
      if (w <= test.w_plus) below += ways[w];
      if (w >= test.w_plus) above += ways[w];
    }
    const double exact = std::min(1.0, 2 * std::min(below, above) / all);
    EXPECT_NEAR(test.p_value, exact, 0.01) << "shift " << shift;
  }
}

// A mean carried by one outlier: t and the signed-rank test disagree, so the verdict is
// inconclusive; n = 5 all positive: t significant, signed rank (smallest p 0.0625) not.
TEST(Statistics, VerdictNeedsTheSignedRankTestToAgree) {
  const Comparison consistent =
      ComparePaired({2, 3, 4, 5, 6, 7, 8, 9}, {1, 1.9, 3.1, 4, 4.8, 6.2, 7, 7.9});
  EXPECT_GT(consistent.low, 0.0);
  EXPECT_LT(consistent.signed_rank.p_value, 0.05);
  EXPECT_EQ(Verdict(consistent, 1), "reproduced");
  EXPECT_EQ(Verdict(consistent, -1), "not reproduced");
  const Comparison few = ComparePaired({2, 3.1, 4.2, 5.3, 6.4}, {1, 2, 3, 4, 5});
  EXPECT_GT(few.low, 0.0);
  EXPECT_GE(few.signed_rank.p_value, 0.05);
  EXPECT_EQ(Verdict(few, 1), "inconclusive");
  // Seven small negative differences and one huge positive one: the mean is positive, most
  // trials say the opposite.
  const Comparison outlier =
      ComparePaired({0, 0, 0, 0, 0, 0, 0, 100}, {1, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 0});
  EXPECT_GT(outlier.difference, 0.0);
  EXPECT_EQ(outlier.signed_rank.direction(), -1);
  EXPECT_EQ(Verdict(outlier, 1), "inconclusive");
}

TEST(Statistics, EquivalenceNeedsTheIntervalInsideTheBand) {
  EXPECT_EQ(EquivalenceVerdict(-0.1, 0.1, -0.25, 0.25), "reproduced");
  EXPECT_EQ(EquivalenceVerdict(-0.25, 0.25, -0.25, 0.25), "reproduced");
  // A wide interval that contains the value is not equivalence.
  EXPECT_EQ(EquivalenceVerdict(-2.8, 8.5, -0.25, 0.25), "inconclusive");
  EXPECT_EQ(EquivalenceVerdict(0.3, 0.9, -0.25, 0.25), "not reproduced");
  EXPECT_EQ(EquivalenceVerdict(-0.9, -0.3, -0.25, 0.25), "not reproduced");
  EXPECT_EQ(EquivalenceVerdict(0.2, 0.3, -0.25, 0.25), "inconclusive");
  EXPECT_THROW(EquivalenceVerdict(1, 0, -1, 1), InvalidArgument);
}

}  // namespace
}  // namespace ggk
