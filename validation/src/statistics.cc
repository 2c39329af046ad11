#include "ggk/validation/statistics.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "ggk/core/error.h"

namespace ggk {
namespace {

// Continued fraction of the incomplete beta function (modified Lentz), Numerical Recipes 6.4.
double BetaContinuedFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  constexpr double kEpsilon = 1e-15;
  double c = 1.0;
  double d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 10000; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((a - 1.0 + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + 1.0 + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < kEpsilon) break;
  }
  return h;
}

// I_x(a, b), the regularised incomplete beta function.
double RegularizedBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * BetaContinuedFraction(a, b, x) / a;
  return 1.0 - front * BetaContinuedFraction(b, a, 1.0 - x) / b;
}

void Finish(Comparison& c, double se, double confidence) {
  if (se == 0.0) {
    c.t = c.difference == 0.0
              ? 0.0
              : std::copysign(std::numeric_limits<double>::infinity(), c.difference);
    c.low = c.high = c.difference;
    c.p_value = c.difference == 0.0 ? 1.0 : 0.0;
    return;
  }
  c.t = c.difference / se;
  const double half = StudentTQuantile(0.5 + confidence / 2.0, c.df) * se;
  c.low = c.difference - half;
  c.high = c.difference + half;
  c.p_value = 2.0 * StudentTCdf(-std::abs(c.t), c.df);
}

void CheckConfidence(double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0))
    throw InvalidArgument(fmt::format("confidence {} must be in (0, 1)", confidence));
}

}  // namespace

double Mean(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v;
  return x.empty() ? 0.0 : s / static_cast<double>(x.size());
}

double SampleVariance(const std::vector<double>& x) {
  if (x.size() < 2) return 0.0;
  const double m = Mean(x);
  double s = 0.0;
  for (double v : x) s += (v - m) * (v - m);
  return s / static_cast<double>(x.size() - 1);
}

double SampleStdDev(const std::vector<double>& x) { return std::sqrt(SampleVariance(x)); }

double StudentTCdf(double t, double df) {
  if (!(df > 0.0)) throw InvalidArgument(fmt::format("Student t: df = {} must be > 0", df));
  if (std::isnan(t)) return std::numeric_limits<double>::quiet_NaN();
  if (std::isinf(t)) return t > 0 ? 1.0 : 0.0;
  const double tail = 0.5 * RegularizedBeta(df / 2.0, 0.5, df / (df + t * t));
  return t > 0 ? 1.0 - tail : tail;
}

double StudentTQuantile(double q, double df) {
  if (!(q > 0.0 && q < 1.0)) throw InvalidArgument(fmt::format("quantile {} must be in (0, 1)", q));
  if (q == 0.5) return 0.0;
  // Bisection on the monotone CDF, bracketed by doubling.
  double lo = -1.0;
  double hi = 1.0;
  while (StudentTCdf(lo, df) > q) lo *= 2.0;
  while (StudentTCdf(hi, df) < q) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-14 * std::max(1.0, std::abs(hi)); ++i) {
    const double mid = 0.5 * (lo + hi);
    (StudentTCdf(mid, df) < q ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double Percentile(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  if (!(q >= 0.0 && q <= 1.0))
    throw InvalidArgument(fmt::format("percentile {} must be in [0, 1]", q));
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return values[below] + fraction * (values[above] - values[below]);
}

Comparison ComparePaired(const std::vector<double>& a, const std::vector<double>& b,
                         double confidence) {
  CheckConfidence(confidence);
  if (a.size() != b.size() || a.size() < 2) {
    throw InvalidArgument(
        fmt::format("a paired comparison needs two lists of equal length >= 2, not {} and {}",
                    a.size(), b.size()));
  }
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  Comparison c;
  c.paired = true;
  c.n_a = c.n_b = static_cast<int>(a.size());
  c.mean_a = Mean(a);
  c.mean_b = Mean(b);
  c.difference = Mean(d);
  c.df = static_cast<double>(d.size() - 1);
  Finish(c, std::sqrt(SampleVariance(d) / static_cast<double>(d.size())), confidence);
  return c;
}

Comparison CompareWelch(const std::vector<double>& a, const std::vector<double>& b,
                        double confidence) {
  CheckConfidence(confidence);
  if (a.size() < 2 || b.size() < 2) {
    throw InvalidArgument(fmt::format(
        "Welch's t needs at least 2 values on each side, not {} and {}", a.size(), b.size()));
  }
  Comparison c;
  c.n_a = static_cast<int>(a.size());
  c.n_b = static_cast<int>(b.size());
  c.mean_a = Mean(a);
  c.mean_b = Mean(b);
  c.difference = c.mean_a - c.mean_b;
  const double va = SampleVariance(a) / c.n_a;
  const double vb = SampleVariance(b) / c.n_b;
  const double se2 = va + vb;
  c.df = se2 > 0.0 ? se2 * se2 / (va * va / (c.n_a - 1) + vb * vb / (c.n_b - 1))
                   : static_cast<double>(c.n_a + c.n_b - 2);
  Finish(c, std::sqrt(se2), confidence);
  return c;
}

std::string Verdict(const Comparison& c, int expected_sign) {
  if (expected_sign != 1 && expected_sign != -1)
    throw InvalidArgument(fmt::format("expected sign {} must be +1 or -1", expected_sign));
  const double low = expected_sign > 0 ? c.low : -c.high;
  const double high = expected_sign > 0 ? c.high : -c.low;
  if (low > 0.0) return "reproduced";
  if (high < 0.0) return "not reproduced";
  return "inconclusive";
}

}  // namespace ggk
