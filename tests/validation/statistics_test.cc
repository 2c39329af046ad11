#include "ggk/validation/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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
  EXPECT_EQ(Verdict(c, +1), "reproduced");
  EXPECT_EQ(Verdict(c, -1), "not reproduced");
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

TEST(Statistics, IdenticalRunsGiveAZeroWidthInterval) {
  const Comparison same = ComparePaired({1, 2, 3}, {1, 2, 3});
  EXPECT_EQ(same.difference, 0.0);
  EXPECT_EQ(same.p_value, 1.0);
  EXPECT_EQ(Verdict(same, 1), "inconclusive");
  const Comparison shifted = ComparePaired({2, 3, 4}, {1, 2, 3});
  EXPECT_EQ(shifted.low, 1.0);
  EXPECT_EQ(Verdict(shifted, 1), "reproduced");
}

}  // namespace
}  // namespace ggk
