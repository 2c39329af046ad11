#include "ggk/validation/trial.h"

#include <chrono>

#include "ggk/core/estimated_model.h"
#include "ggk/core/stopwatch.h"

namespace ggk {
TrialResult LearnAndScore(const MethodSpec& method, const StateActionBasis& features,
                          const Domain& domain, const SampleSet& samples,
                          const ExactSolution& exact, double gamma) {
  TrialResult result;
  const Stopwatch started;
  Lspi::Summary summary;
  result.lspi = Lspi(method.lspi).Run(features, samples, domain, gamma, &summary);
  result.lspi_ms = started.ElapsedMs();
  result.num_features = features.num_features();
  result.lspi_iterations = summary.iterations;
  result.termination = summary.termination;
  result.history = summary.history;
  if (!summary.history.empty()) {
    result.rank = summary.history.back().lstd.rank;
    for (const auto& it : summary.history)
      result.fallback_used = result.fallback_used || it.lstd.fallback_used;
  }
  result.metrics = EvaluatePolicy(domain, exact, result.lspi.q, result.lspi.policy);
  return result;
}

TrialResult RunTrial(const MethodSpec& method, const Domain& domain, const SampleSet& samples,
                     const ExactSolution& exact, double gamma, std::uint64_t seed,
                     std::uint64_t trial) {
  const Stopwatch started;
  SampleGraphOptions graph_options;
  graph_options.weights = method.weights;
  const Graph graph = BuildSampleGraph(samples, domain, graph_options);
  const double graph_ms = started.ElapsedMs();

  const Stopwatch basis_started;
  Rng centers = Rng::ForStream(seed, trial, StreamPurpose::kCenters);
  std::shared_ptr<const StateBasis> basis = CreateStateBasis(method.basis, domain, graph, centers);
  const EstimatedModel model(samples, domain.num_states(), domain.num_actions());
  const StateActionBasis features(basis, domain.num_actions(), method.extension, &model);
  const double basis_ms = basis_started.ElapsedMs();

  TrialResult result = LearnAndScore(method, features, domain, samples, exact, gamma);
  result.graph_ms = graph_ms;
  result.basis_ms = basis_ms;
  result.total_ms = started.ElapsedMs();
  return result;
}

}  // namespace ggk
