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
};

/// Paired t on a[i] - b[i] (equal lengths, at least 2). A zero standard deviation gives an
/// interval of width 0 and p = 0 (or 1 when the difference is 0).
Comparison ComparePaired(const std::vector<double>& a, const std::vector<double>& b,
                         double confidence = 0.95);
/// Welch's t for independent samples (at least 2 each).
Comparison CompareWelch(const std::vector<double>& a, const std::vector<double>& b,
                        double confidence = 0.95);

/// The reports' rule for a claim "A > B" (expected_sign +1) or "A < B" (-1): "reproduced" when
/// the confidence interval lies on the claimed side of 0, "not reproduced" when it lies on the
/// other side, "inconclusive" otherwise.
std::string Verdict(const Comparison& comparison, int expected_sign);

}  // namespace ggk
