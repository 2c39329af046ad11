#include "ggk/validation/statistics.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>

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

// Rounding: 8 ulps of `scale`.
double Slack(double scale) { return 8.0 * std::numeric_limits<double>::epsilon() * scale; }

// Whether every value of x equals x[0] up to rounding of `scale`.
bool AllEqual(const std::vector<double>& x, double scale) {
  const double slack = Slack(scale);
  return std::all_of(x.begin(), x.end(), [&](double v) { return std::abs(v - x[0]) <= slack; });
}

double LargestMagnitude(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (double v : a) m = std::max(m, std::abs(v));
  for (double v : b) m = std::max(m, std::abs(v));
  return m;
}

// P(Z <= z) for the standard normal.
double NormalCdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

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

int SignedRankTest::direction() const {
  const double null_mean = n * (n + 1.0) / 4.0;
  return w_plus > null_mean ? 1 : w_plus < null_mean ? -1 : 0;
}

SignedRankTest WilcoxonSignedRank(const std::vector<double>& differences) {
  std::vector<double> magnitude;
  std::vector<bool> positive;
  for (double d : differences) {
    if (std::isnan(d)) throw InvalidArgument("the signed-rank test got a NaN difference");
    if (d == 0.0) continue;
    magnitude.push_back(std::abs(d));
    positive.push_back(d > 0.0);
  }
  SignedRankTest test;
  test.n = static_cast<int>(magnitude.size());
  if (test.n == 0) return test;
  // Average ranks, doubled so that they are integers (a tie of k values at ranks r..r+k-1 gets
  // 2r + k - 1 each).
  std::vector<std::size_t> order(magnitude.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t i, std::size_t j) { return magnitude[i] < magnitude[j]; });
  std::vector<long> rank2(magnitude.size());
  double tie_term = 0.0;  // sum of t^3 - t over tie groups
  for (std::size_t start = 0; start < order.size();) {
    std::size_t end = start;
    while (end + 1 < order.size() && magnitude[order[end + 1]] == magnitude[order[start]]) ++end;
    const long k = static_cast<long>(end - start + 1);
    for (std::size_t i = start; i <= end; ++i)
      rank2[order[i]] = 2 * static_cast<long>(start + 1) + k - 1;
    tie_term += static_cast<double>(k * k * k - k);
    start = end + 1;
  }
  long w2 = 0;
  for (std::size_t i = 0; i < rank2.size(); ++i)
    if (positive[i]) w2 += rank2[i];
  test.w_plus = 0.5 * static_cast<double>(w2);
  const double n = test.n;
  if (test.n <= SignedRankTest::kExactLimit) {
    // The number of sign patterns giving each doubled sum (at most 2^50, exact in a double).
    const long total = std::accumulate(rank2.begin(), rank2.end(), 0L);
    std::vector<double> ways(static_cast<std::size_t>(total) + 1, 0.0);
    ways[0] = 1.0;
    long reach = 0;
    for (long r : rank2) {
      for (long s = reach; s >= 0; --s) ways[static_cast<std::size_t>(s + r)] += ways[s];
      reach += r;
    }
    double below = 0.0, above = 0.0, all = 0.0;
    for (long s = 0; s <= total; ++s) {
      all += ways[s];
      if (s <= w2) below += ways[s];
      if (s >= w2) above += ways[s];
    }
    test.p_value = std::min(1.0, 2.0 * std::min(below, above) / all);
    return test;
  }
  test.exact = false;
  const double variance = n * (n + 1.0) * (2.0 * n + 1.0) / 24.0 - tie_term / 48.0;
  const double z = (test.w_plus - n * (n + 1.0) / 4.0) / std::sqrt(variance);
  test.p_value = std::min(1.0, 2.0 * NormalCdf(-std::abs(z)));
  return test;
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
  c.df = static_cast<double>(d.size() - 1);
  c.signed_rank = WilcoxonSignedRank(d);
  const double scale = LargestMagnitude(a, b);
  c.constant = AllEqual(d, scale);
  if (c.constant) {
    c.difference = std::abs(d[0]) <= Slack(scale) ? 0.0 : d[0];
    Finish(c, 0.0, confidence);
    return c;
  }
  c.difference = Mean(d);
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
  c.constant = AllEqual(a, LargestMagnitude(a, a)) && AllEqual(b, LargestMagnitude(b, b));
  if (c.constant) {
    c.mean_a = a[0];
    c.mean_b = b[0];
    c.difference = std::abs(a[0] - b[0]) <= Slack(LargestMagnitude(a, b)) ? 0.0 : a[0] - b[0];
    c.df = static_cast<double>(c.n_a + c.n_b - 2);
    Finish(c, 0.0, confidence);
    return c;
  }
  c.difference = c.mean_a - c.mean_b;
  const double va = SampleVariance(a) / c.n_a;
  const double vb = SampleVariance(b) / c.n_b;
  const double se2 = va + vb;
  c.df = se2 > 0.0 ? se2 * se2 / (va * va / (c.n_a - 1) + vb * vb / (c.n_b - 1))
                   : static_cast<double>(c.n_a + c.n_b - 2);
  Finish(c, std::sqrt(se2), confidence);
  return c;
}

std::string Verdict(const Comparison& c, int expected_sign, double confidence) {
  if (expected_sign != 1 && expected_sign != -1)
    throw InvalidArgument(fmt::format("expected sign {} must be +1 or -1", expected_sign));
  CheckConfidence(confidence);
  if (c.constant) return c.difference * expected_sign > 0.0 ? "reproduced" : "not reproduced";
  const double low = expected_sign > 0 ? c.low : -c.high;
  const double high = expected_sign > 0 ? c.high : -c.low;
  int t_side = low > 0.0 ? 1 : high < 0.0 ? -1 : 0;
  if (c.paired) {
    const bool rejects = c.signed_rank.p_value < 1.0 - confidence;
    const int rank_side = rejects ? c.signed_rank.direction() * expected_sign : 0;
    if (rank_side != t_side) t_side = 0;
  }
  if (t_side > 0) return "reproduced";
  if (t_side < 0) return "not reproduced";
  return "inconclusive";
}

std::string EquivalenceVerdict(double low, double high, double band_low, double band_high) {
  if (!(low <= high) || !(band_low <= band_high)) {
    throw InvalidArgument(fmt::format("equivalence needs low <= high, not [{}, {}] in [{}, {}]",
                                      low, high, band_low, band_high));
  }
  if (low >= band_low && high <= band_high) return "reproduced";
  if (high < band_low || low > band_high) return "not reproduced";
  return "inconclusive";
}

}  // namespace ggk
