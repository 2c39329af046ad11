#include "ggk/validation/continuous_trial.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "ggk/core/error.h"
#include "ggk/core/stopwatch.h"
#include "ggk/graph/components.h"
#include "ggk/solvers/continuous_lspi.h"

namespace ggk {

UnitGraph BuildUnitGraphOf(const ContinuousSampleSet& samples,
                           const DiscretizationOptions& options) {
  const auto t = static_cast<Eigen::Index>(samples.size());
  // The SOM sees every observed state: each s and each s'.
  PointIndex::PointMatrix data(2 * t, samples.dimension());
  data.topRows(t) = samples.states();
  data.bottomRows(t) = samples.next_states();
  UnitGraph result;
  Stopwatch watch;
  // Consecutive samples share states (s'_i = s_{i+1} within a series) and many states repeat
  // (all sensors 0): the SOM trains on the distinct states, each weighted by its count.
  Eigen::VectorXd counts;
  std::vector<int> row_of;
  const PointIndex::PointMatrix distinct = DistinctRows(data, &counts, &row_of);
  result.discretization = Discretize(distinct, options, &counts);
  result.discretize_ms = watch.ElapsedMs();
  watch.Restart();
  const PointIndex index(result.discretization.units);
  const std::vector<int> unit_of = index.NearestAll(distinct, nullptr, options.num_threads);
  for (Eigen::Index i = 0; i < t; ++i) {
    result.from.push_back(unit_of[static_cast<std::size_t>(row_of[static_cast<std::size_t>(i)])]);
    result.to.push_back(unit_of[static_cast<std::size_t>(row_of[static_cast<std::size_t>(t + i)])]);
  }
  result.graph = BuildUnitGraph(result.discretization.units, result.from, result.to);
  for (NodeId u = 0; u < result.graph.num_nodes(); ++u) {
    const auto heads = result.graph.Neighbors(u);
    const auto weights = result.graph.Weights(u);
    for (std::size_t e = 0; e < heads.size(); ++e) {
      if (u < heads[e]) result.edges.push_back({u, heads[e], weights[e]});
    }
  }
  std::vector<int> sizes;
  ComponentLabels(result.graph, &sizes);
  result.components = static_cast<int>(sizes.size());
  result.largest_component = sizes.empty() ? 0 : *std::max_element(sizes.begin(), sizes.end());
  result.graph_ms = watch.ElapsedMs();
  return result;
}

std::vector<int> RandomUnits(int units, int p, Rng& rng) {
  if (p < 1 || p > units) {
    throw InvalidArgument(
        fmt::format("{} kernels on {} units: the number of kernels must be in "
                    "[1, {}]",
                    p, units, units));
  }
  std::vector<int> all(static_cast<std::size_t>(units));
  std::iota(all.begin(), all.end(), 0);
  // A partial Fisher-Yates shuffle: the first p entries are a uniform draw without replacement.
  for (int i = 0; i < p; ++i) {
    const auto j = static_cast<std::size_t>(
        i + static_cast<int>(rng.UniformInt(static_cast<std::uint64_t>(units - i))));
    std::swap(all[static_cast<std::size_t>(i)], all[j]);
  }
  all.resize(static_cast<std::size_t>(p));
  return all;
}

ContinuousLearning LearnContinuous(const ContinuousSampleSet& samples, const UnitGraph& units,
                                   const ContinuousMethodSpec& method,
                                   const std::vector<int>& centers, double gamma,
                                   std::vector<std::string> action_names,
                                   std::vector<std::string> state_names) {
  if (static_cast<int>(action_names.size()) != samples.num_actions()) {
    throw InvalidArgument(
        fmt::format("{} action names for {} actions", action_names.size(), samples.num_actions()));
  }
  ContinuousLearning result;
  Stopwatch watch;
  const PointIndex::PointMatrix& u = units.discretization.units;
  auto basis = std::make_shared<const ContinuousKernelBasis>(
      method.basis == BasisType::kGeodesicGaussian
          ? ContinuousKernelBasis::Geodesic(units.graph, u, centers, method.sigma)
          : ContinuousKernelBasis::Ordinary(u, centers, method.sigma));
  const Eigen::MatrixXd features = basis->Features(samples.states(), method.num_threads);
  const Eigen::MatrixXd next_features = basis->Features(samples.next_states(), method.num_threads);
  result.basis_ms = watch.ElapsedMs();
  if (method.basis == BasisType::kGeodesicGaussian) {
    const Eigen::MatrixXd& d = basis->center_distances();
    Eigen::Index unreachable = 0;
    for (Eigen::Index i = 0; i < d.size(); ++i) unreachable += std::isinf(d.data()[i]) ? 1 : 0;
    result.unreachable_fraction = static_cast<double>(unreachable) / static_cast<double>(d.size());
  }
  for (double r : samples.rewards()) result.rewarded_samples += r != 0.0 ? 1 : 0;
  watch.Restart();
  const ContinuousLspi lspi(method.lspi);
  const ContinuousLspi::Result learned =
      lspi.Run(features, next_features, samples, gamma, &result.lspi);
  result.lspi_ms = watch.ElapsedMs();
  result.sample_q = ContinuousLspi::QValues(features, learned.weights, samples.num_actions());
  if (!result.lspi.history.empty()) {
    result.rank = result.lspi.history.back().lstd.rank;
    result.condition_estimate = result.lspi.history.back().lstd.condition_estimate;
  }
  for (const Lspi::Iteration& it : result.lspi.history)
    result.fallback_used = result.fallback_used || it.lstd.fallback_used;
  result.model = std::make_shared<const ContinuousModel>(
      std::move(basis), learned.weights, std::move(action_names), std::move(state_names),
      units.edges, units.discretization, gamma);
  return result;
}

}  // namespace ggk
