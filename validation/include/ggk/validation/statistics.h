#pragma once
/// \file
/// The statistics behind every verdict: Student's t distribution, paired and Welch comparisons of
/// two methods over trials, percentiles, and the verdict rule of the reports.

#include <string>
#include <vector>

namespace ggk {

/// P(T <= t) for Student's t with df > 0 degrees of freedom (through the regularised incomplete
/// beta function; accurate to about 1e-12).
double StudentTCdf(double t, double df);
/// The q-quantile of Student's t with df degrees of freedom, q in (0, 1).
double StudentTQuantile(double q, double df);

/// The mean of x (0 for an empty list).
double Mean(const std::vector<double>& x);
/// The sample variance (n - 1) of x, and its square root; 0 for fewer than two values.
double SampleVariance(const std::vector<double>& x);
double SampleStdDev(const std::vector<double>& x);

/// The q-quantile of `values` (q in [0, 1]) by linear interpolation between order statistics, as
/// numpy's default: position q (n - 1). NaN for an empty list.
double Percentile(std::vector<double> values, double q);

/// Wilcoxon's signed-rank test of "the paired differences are symmetric about 0", the robust
/// companion of the paired t (an outlier moves a rank by at most n, not the mean by its size).
/// Zero differences are dropped (Wilcoxon's method, scipy's default), ties get their average rank.
struct SignedRankTest {
  /// Nonzero differences ranked.
  int n = 0;
  /// The sum of the ranks of the positive differences, in [0, n (n + 1) / 2].
  double w_plus = 0.0;
  /// Two-sided p-value: twice the smaller tail of W+, at most 1; 1 when n = 0.
  double p_value = 1.0;
  /// The exact distribution of W+ under random signs given these ranks (n <= kExactLimit, ties
  /// included), else the normal approximation with the tie correction (no continuity correction,
  /// as scipy.stats.wilcoxon).
  bool exact = true;
  static constexpr int kExactLimit = 50;
  /// +1 when W+ lies above its null mean n (n + 1) / 4, -1 below, 0 at it.
  int direction() const;
};

/// The signed-rank test of `differences` (any length; NaN is an InvalidArgument).
SignedRankTest WilcoxonSignedRank(const std::vector<double>& differences);

/// A comparison of method A against method B on one metric.
struct Comparison {
  /// Paired on common trials (the runner gives both methods the same samples per trial), or
  /// Welch's unequal-variance t when there is nothing to pair.
  bool paired = false;
  int n_a = 0;
  int n_b = 0;
  double mean_a = 0.0;
  double mean_b = 0.0;
  /// mean(A - B) and its 95% confidence interval.
  double difference = 0.0;
  double low = 0.0;
  double high = 0.0;
  double t = 0.0;
  double df = 0.0;
  /// Two-sided p-value of "no difference".
  double p_value = 1.0;
  /// Every paired difference is the same number (or, unpaired, each side is one number), up to
  /// rounding (8 ulps of the largest value): A - B = `difference` in every trial. There is no
  /// spread to test, so t is 0 or +-inf, the interval is that number, and ggk compare prints an
  /// exact statement instead of a t statistic.
  bool constant = false;
  /// Paired only: the signed-rank test of the same differences.
  SignedRankTest signed_rank;
};

/// Paired t on a[i] - b[i] (equal lengths, at least 2), with the signed-rank test beside it.
/// Constant differences (Comparison::constant) give an interval of width 0 and p = 0 (or 1 when
/// the difference is 0).
Comparison ComparePaired(const std::vector<double>& a, const std::vector<double>& b,
                         double confidence = 0.95);
/// Welch's t for independent samples (at least 2 each).
Comparison CompareWelch(const std::vector<double>& a, const std::vector<double>& b,
                        double confidence = 0.95);

/// The reports' rule for a claim "A > B" (expected_sign +1) or "A < B" (-1), at the significance
/// level alpha = 1 - the interval's confidence:
/// - constant differences: "reproduced" when the one difference has the claimed sign, else "not
///   reproduced" (equal in every trial is not A > B);
/// - paired: "reproduced" when the t interval lies on the claimed side of 0 *and* the signed-rank
///   test rejects at alpha in the same direction; "not reproduced" when both say the other side;
///   "inconclusive" otherwise, including when the two tests disagree (a mean carried by outliers);
/// - unpaired (Welch): the t interval alone.
std::string Verdict(const Comparison& comparison, int expected_sign, double confidence = 0.95);

/// The rule for "A equals a value up to a margin" (a printed value, or no difference between two
/// methods): "reproduced" when the interval [low, high] lies inside [band_low, band_high], "not
/// reproduced" when the two do not overlap, "inconclusive" otherwise. With a 95% interval this is
/// the two one-sided tests (TOST) of equivalence, each at level 0.025.
std::string EquivalenceVerdict(double low, double high, double band_low, double band_high);

}  // namespace ggk
