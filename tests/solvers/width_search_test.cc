#include "ggk/solvers/width_search.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ggk/core/error.h"

namespace ggk {
namespace {

TEST(MaximizeOverLogWidth, FindsTheMaximumOfASmoothScore) {
  // Maximum at sigma = 4.2, between grid widths.
  const auto score = [](double sigma) { return -std::pow(std::log(sigma) - std::log(4.2), 2); };
  WidthSearchOptions options;
  options.refine = 12;
  const WidthSearchResult r = MaximizeOverLogWidth(score, options);
  EXPECT_NEAR(std::log(r.sigma), std::log(4.2), 0.02);
  EXPECT_LE(static_cast<int>(r.tried.size()), options.grid + options.refine + 1);
  // The best of the evaluations is the one returned.
  for (const auto& [sigma, value] : r.tried) EXPECT_LE(value, r.score);
  // Deterministic.
  const WidthSearchResult again = MaximizeOverLogWidth(score, options);
  EXPECT_EQ(again.sigma, r.sigma);
  EXPECT_EQ(again.tried, r.tried);
}

TEST(MaximizeOverLogWidth, TakesTheMiddleOfAPlateau) {
  // Widths 2 to 20 all give the best score (the same policy): the geometric middle of the grid
  // widths inside, not an edge.
  const auto score = [](double sigma) { return sigma >= 2.0 && sigma <= 20.0 ? 1.0 : 0.0; };
  WidthSearchOptions options;
  options.min_sigma = 0.5;
  options.max_sigma = 30.0;
  options.grid = 7;
  const WidthSearchResult r = MaximizeOverLogWidth(score, options);
  EXPECT_EQ(r.score, 1.0);
  std::vector<double> inside;
  for (int i = 0; i < options.grid; ++i) {
    const double sigma = 0.5 * std::pow(60.0, i / 6.0);
    if (sigma >= 2.0 && sigma <= 20.0) inside.push_back(sigma);
  }
  ASSERT_GE(inside.size(), 2u);
  EXPECT_NEAR(std::log(r.sigma), 0.5 * (std::log(inside.front()) + std::log(inside.back())), 1e-12);
  EXPECT_LE(static_cast<int>(r.tried.size()), options.grid + 1);
}

TEST(MaximizeOverLogWidth, AtTheBoundStaysInside) {
  const auto score = [](double sigma) { return sigma; };  // best at max_sigma
  const WidthSearchResult r = MaximizeOverLogWidth(score, WidthSearchOptions());
  EXPECT_LE(r.sigma, WidthSearchOptions().max_sigma * (1 + 1e-12));
  EXPECT_GT(r.sigma, 20.0);
}

TEST(MaximizeOverLogWidth, RejectsBadOptions) {
  const auto score = [](double) { return 0.0; };
  WidthSearchOptions options;
  options.min_sigma = 0.0;
  EXPECT_THROW(MaximizeOverLogWidth(score, options), InvalidArgument);
  options = WidthSearchOptions();
  options.grid = 2;
  EXPECT_THROW(MaximizeOverLogWidth(score, options), InvalidArgument);
  options = WidthSearchOptions();
  options.refine = -1;
  EXPECT_THROW(MaximizeOverLogWidth(score, options), InvalidArgument);
}

}  // namespace
}  // namespace ggk
