#include "ggk/solvers/width_search.h"

#include <fmt/format.h>

#include <cmath>

#include "ggk/core/error.h"

namespace ggk {

void WidthSearchOptions::Validate() const {
  if (!(min_sigma > 0.0 && max_sigma > min_sigma && std::isfinite(max_sigma))) {
    throw InvalidArgument(fmt::format(
        "WidthSearchOptions: need 0 < min_sigma < max_sigma, got {} and {}", min_sigma, max_sigma));
  }
  if (grid < 3 || grid > 1000) {
    throw InvalidArgument(fmt::format("WidthSearchOptions: grid = {} is outside 3 to 1000", grid));
  }
  if (refine < 0 || refine > 1000) {
    throw InvalidArgument(
        fmt::format("WidthSearchOptions: refine = {} is outside 0 to 1000", refine));
  }
  if (!(tie_tolerance >= 0.0)) {
    throw InvalidArgument(
        fmt::format("WidthSearchOptions: tie_tolerance = {} must be >= 0", tie_tolerance));
  }
}

WidthSearchResult MaximizeOverLogWidth(const std::function<double(double)>& score,
                                       const WidthSearchOptions& options) {
  options.Validate();
  WidthSearchResult out;
  const auto evaluate = [&](double log_sigma) {
    const double sigma = std::exp(log_sigma);
    const double value = score(sigma);
    out.tried.emplace_back(sigma, value);
    if (out.tried.size() == 1 || value > out.score) {
      out.sigma = sigma;
      out.score = value;
    }
    return value;
  };
  const double lo = std::log(options.min_sigma);
  const double hi = std::log(options.max_sigma);
  std::vector<double> grid(static_cast<std::size_t>(options.grid));
  std::vector<double> values(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    grid[i] = lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(grid.size() - 1);
    values[i] = evaluate(grid[i]);
  }
  std::size_t best = 0;
  for (std::size_t i = 1; i < values.size(); ++i) {
    if (values[i] > values[best]) best = i;
  }
  const double slack = options.tie_tolerance * std::max(1.0, std::abs(values[best]));
  const auto tied = [&](double v) { return v >= values[best] - slack; };
  std::size_t first = best;
  std::size_t last = best;
  while (first > 0 && tied(values[first - 1])) --first;
  while (last + 1 < values.size() && tied(values[last + 1])) ++last;
  if (last > first) {
    // A plateau: its geometric middle.
    const std::size_t length = last - first + 1;
    if (length % 2 == 1) {
      out.sigma = std::exp(grid[first + length / 2]);
      out.score = values[first + length / 2];
    } else {
      const double middle = 0.5 * (grid[first + length / 2 - 1] + grid[first + length / 2]);
      const double value = evaluate(middle);
      if (tied(value)) {
        out.sigma = std::exp(middle);
        out.score = value;
      } else {
        out.sigma = std::exp(grid[first + length / 2 - 1]);
        out.score = values[first + length / 2 - 1];
      }
    }
    return out;
  }
  // Golden-section search on [grid[best - 1], grid[best + 1]] for a maximum.
  double a = grid[best == 0 ? 0 : best - 1];
  double b = grid[best + 1 < grid.size() ? best + 1 : best];
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - ratio * (b - a);
  double d = a + ratio * (b - a);
  double fc = 0.0;
  double fd = 0.0;
  int steps = 0;
  if (steps < options.refine) {
    fc = evaluate(c);
    ++steps;
  }
  if (steps < options.refine) {
    fd = evaluate(d);
    ++steps;
  }
  while (steps < options.refine) {
    if (fc >= fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - ratio * (b - a);
      fc = evaluate(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + ratio * (b - a);
      fd = evaluate(d);
    }
    ++steps;
  }
  return out;
}

}  // namespace ggk
