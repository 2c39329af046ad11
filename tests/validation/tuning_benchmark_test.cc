#include "ggk/validation/tuning_benchmark.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace ggk {
namespace {

TuningBenchmarkRow Row(const std::string& layout, const std::string& method, int p, double share,
                       double runs) {
  TuningBenchmarkRow r;
  r.layout = layout;
  r.split = TuningSplit(layout);
  r.comparison.method = method;
  r.comparison.kernels = p;
  r.comparison.share = share;
  r.comparison.tune_in_lspi_runs = runs;
  r.comparison.tuned.mean = 0.5 * share;
  r.comparison.best.mean = 0.5;
  return r;
}

TEST(TuningBenchmark, SummarisesEachHalfMethodAndP) {
  const std::vector<TuningBenchmarkRow> rows = {
      Row("tuning-design-00", "pv", 10, 1.0, 10), Row("tuning-design-02", "pv", 10, 0.5, 14),
      Row("tuning-design-04", "pv", 10, 0.9, 12), Row("tuning-heldout-01", "pv", 10, 0.7, 8),
      Row("tuning-design-00", "pv", 20, 1.2, 9),  Row("tuning-paper-sutton", "pv", 10, 1.0, 5)};
  const std::vector<TuningBenchmarkSummary> s = SummarizeTuningBenchmark(rows);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0].split, "design");
  EXPECT_EQ(s[0].kernels, 10);
  EXPECT_EQ(s[0].layouts, 3);
  EXPECT_NEAR(s[0].mean_share, 0.8, 1e-12);
  EXPECT_NEAR(s[0].median_share, 0.9, 1e-12);
  EXPECT_EQ(s[0].min_share, 0.5);
  EXPECT_EQ(s[0].worst_layout, "tuning-design-02");
  EXPECT_EQ(s[0].below_80, 1);
  EXPECT_NEAR(s[0].mean_lspi_runs, 12.0, 1e-12);
  EXPECT_NEAR(s[0].mean_tuned_optimal, 0.4, 1e-12);
  EXPECT_NEAR(s[0].mean_best_optimal, 0.5, 1e-12);
  EXPECT_EQ(s[1].split, "heldout");
  EXPECT_EQ(s[1].below_80, 1);
  EXPECT_EQ(s[2].kernels, 20);
  EXPECT_EQ(s[3].split, "paper");
  // The CSV files carry every row and every summary.
  const std::string csv = TuningBenchmarkCsv(rows);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7);
  const std::string summary = TuningBenchmarkSummaryCsv(s);
  EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), 5);
  EXPECT_NE(summary.find("design,pv,10,3,0.8,"), std::string::npos);
  EXPECT_NE(summary.find(",inconclusive,0.9,0.5,tuning-design-02,1,12,0.4,0.5\n"),
            std::string::npos);
}

// Student's t quantile for 2 degrees of freedom in closed form: (2q - 1) / sqrt(2 q (1 - q)).
double TQuantileDf2(double q) { return (2 * q - 1) / std::sqrt(2 * q * (1 - q)); }

TEST(TuningBenchmark, MeanShareIntervalDecidesTheTarget) {
  const auto summarise = [](const std::vector<double>& shares) {
    std::vector<TuningBenchmarkRow> rows;
    for (std::size_t i = 0; i < shares.size(); ++i)
      rows.push_back(Row("tuning-heldout-0" + std::to_string(i), "pv", 10, shares[i], 10));
    const std::vector<TuningBenchmarkSummary> s = SummarizeTuningBenchmark(rows);
    EXPECT_EQ(s.size(), 1u);
    return s.front();
  };
  // Three layouts: mean +- t(0.975, 2) sd / sqrt(3), the standard deviation by hand.
  const struct {
    std::vector<double> shares;
    double mean, sd;
    const char* verdict;
  } cases[] = {{{0.97, 0.98, 0.99}, 0.98, 0.01, "met"},
               {{0.5, 0.6, 0.7}, 0.6, 0.1, "missed"},
               {{1.0, 0.5, 0.9}, 0.8, std::sqrt(0.07), "inconclusive"}};
  for (const auto& c : cases) {
    const TuningBenchmarkSummary s = summarise(c.shares);
    const double half = TQuantileDf2(0.975) * c.sd / std::sqrt(3.0);
    EXPECT_NEAR(s.mean_share, c.mean, 1e-12);
    EXPECT_NEAR(s.share_low, c.mean - half, 1e-9);
    EXPECT_NEAR(s.share_high, c.mean + half, 1e-9);
    EXPECT_EQ(s.mean_verdict, c.verdict) << c.mean;
  }
  // One layout has no interval, and so no verdict however high its share.
  const TuningBenchmarkSummary one = summarise({1.5});
  EXPECT_TRUE(std::isnan(one.share_low) && std::isnan(one.share_high));
  EXPECT_EQ(one.mean_verdict, "inconclusive");
}

}  // namespace
}  // namespace ggk
