#include "ggk/validation/trial.h"

#include <chrono>

#include "ggk/core/estimated_model.h"

namespace ggk {
namespace {
using Clock = std::chrono::steady_clock;
double Ms(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}
}  // namespace

TrialResult RunTrial(const MethodSpec& method, const Domain& domain, const SampleSet& samples,
                     const ExactSolution& exact, double gamma, std::uint64_t seed,
                     std::uint64_t trial) {
  TrialResult result;
  const auto started = Clock::now();
  SampleGraphOptions graph_options;
  graph_options.weights = method.weights;
  const Graph graph = BuildSampleGraph(samples, domain, graph_options);
  result.graph_ms = Ms(started);

  const auto basis_started = Clock::now();
  Rng centers = Rng::ForStream(seed, trial, StreamPurpose::kCenters);
  std::shared_ptr<const StateBasis> basis = CreateStateBasis(method.basis, domain, graph, centers);
  const EstimatedModel model(samples, domain.num_states(), domain.num_actions());
  const StateActionBasis features(basis, domain.num_actions(), method.extension, &model);
  result.basis_ms = Ms(basis_started);

  const auto lspi_started = Clock::now();
  Lspi::Summary summary;
  result.lspi = Lspi(method.lspi).Run(features, samples, domain, gamma, &summary);
  result.lspi_ms = Ms(lspi_started);
  result.lspi_iterations = summary.iterations;
  result.termination = summary.termination;
  result.history = summary.history;
  if (!summary.history.empty()) {
    result.rank = summary.history.back().lstd.rank;
    for (const auto& it : summary.history)
      result.fallback_used = result.fallback_used || it.lstd.fallback_used;
  }
  result.metrics = EvaluatePolicy(domain, exact, result.lspi.q, result.lspi.policy);
  result.total_ms = Ms(started);
  return result;
}

}  // namespace ggk
