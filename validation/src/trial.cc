#include "ggk/validation/trial.h"

#include <chrono>

#include "ggk/core/estimated_model.h"
#include "ggk/core/stopwatch.h"
#include "ggk/solvers/greedy_policy.h"
#include "ggk/solvers/lstdq.h"
#include "ggk/validation/trial_diagnostics.h"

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
  result.basis_nonzeros = features.state_basis().num_nonzeros();
  result.lspi_iterations = summary.iterations;
  result.termination = summary.termination;
  result.history = summary.history;
  if (!summary.history.empty()) {
    result.rank = summary.history.back().lstd.rank;
    for (const auto& it : summary.history)
      result.fallback_used = result.fallback_used || it.lstd.fallback_used;
  }
  result.metrics = EvaluatePolicy(domain, exact, result.lspi.q, result.lspi.policy);
  if (method.score_iterations) {
    for (const Lspi::Iteration& it : summary.history) {
      const Eigen::MatrixXd q = Lspi::QValues(features, it.weights, domain);
      std::vector<ActionId> policy(static_cast<std::size_t>(domain.num_states()));
      for (StateId s = 0; s < domain.num_states(); ++s) {
        policy[static_cast<std::size_t>(s)] = GreedyAction(
            domain.num_actions(), [&](ActionId a) { return domain.IsAllowed(s, a); },
            [&](ActionId a) { return q(s, a); }, method.lspi.tie_tolerance);
      }
      result.iteration_metrics.push_back(EvaluatePolicy(domain, exact, q, policy));
    }
  }
  if (!summary.history.empty() && summary.history.back().lstd.condition_estimate >= 0.0)
    result.condition = summary.history.back().lstd.condition_estimate;
  result.max_abs_weight =
      result.lspi.weights.size() > 0 ? result.lspi.weights.cwiseAbs().maxCoeff() : 0.0;
  RunDiagnostics diagnostics;
  DiagnoseFiniteRun(domain, samples, summary, result.lspi, gamma, &diagnostics);
  result.goals_entered = GoalsEntered(domain, samples);
  result.flags = std::move(diagnostics.flags);
  result.warnings = std::move(diagnostics.warnings);
  return result;
}

MemoryEstimate TrialMemory(const MethodSpec& method, double num_states, int num_actions,
                           double num_samples, int coordinate_dimension) {
  const BasisOptions& basis = method.basis;
  const double p = basis.FunctionCount(coordinate_dimension);
  const double k = p * num_actions;  // state-action features, copy and shift alike
  MemoryEstimate memory;
  memory.Add("samples", num_samples, sizeof(Sample))
      .Add("the sample graph and merged transitions", num_samples, 32)
      .Add("graph nodes, distances and per-state results", num_states, 136);
  memory.Add(basis.Memory(num_states, coordinate_dimension));
  if (basis.sparse()) {
    memory.Add("the sparse state-action rows", num_states * (num_actions - 1), 16)
        .Add(LstdQ::Memory(k, true, k * num_actions));
  } else {
    // The state-action rows evaluated per state: 4 m n p bytes (measured on room mazes).
    memory.Add("the state-action rows", num_states * p, 4.0 * num_actions)
        .Add(LstdQ::Memory(k, false));
  }
  return memory;
}

TrialResult RunTrial(const MethodSpec& method, const Domain& domain, const SampleSet& samples,
                     const ExactSolution& exact, double gamma, std::uint64_t seed,
                     std::uint64_t trial) {
  const Stopwatch started;
  const Graph graph = BuildSampleGraph(samples, domain, method.graph);
  const double graph_ms = started.ElapsedMs();

  const Stopwatch basis_started;
  Rng centers = Rng::ForStream(seed, trial, StreamPurpose::kCenters);
  std::shared_ptr<const StateBasis> basis = CreateStateBasis(method.basis, domain, graph, centers);
  const EstimatedModel model(samples, domain.num_states(), domain.num_actions());
  const StateActionBasis features(basis, domain.num_actions(), method.extension, &model);
  const double basis_ms = basis_started.ElapsedMs();

  TrialResult result = LearnAndScore(method, features, domain, samples, exact, gamma);
  RunDiagnostics graph_diagnostics;
  DiagnoseSampleGraph(samples, graph, &graph_diagnostics);
  for (std::size_t i = 0; i < graph_diagnostics.flags.size(); ++i) {
    result.flags.push_back(graph_diagnostics.flags[i]);
    result.warnings.push_back(graph_diagnostics.warnings[i]);
  }
  result.graph_ms = graph_ms;
  result.basis_ms = basis_ms;
  result.total_ms = started.ElapsedMs();
  return result;
}

MethodSpec MethodForBasis(std::string_view basis, int kernels, double sigma,
                          std::string_view centers, std::string_view extension, int num_states) {
  MethodSpec method;
  if (PeerBasisSpec::IsPeerSpec(basis)) {
    method.basis.peer = PeerBasisSpec::Parse(basis);
    method.basis.type = method.basis.peer.type;
    method.name = ToString(method.basis.type);
    method.extension = !extension.empty() ? ActionExtensionFromString(extension)
                                          : DefaultExtension(method.basis.type);
    return method;
  }
  const bool ggk_prime = basis == "ggk-copy";
  method.name = ggk_prime ? "GGK'" : std::string(basis);
  method.basis.type = BasisTypeFromString(ggk_prime ? "ggk" : basis);
  method.basis.num_features = method.basis.type == BasisType::kTabular ? num_states : kernels;
  method.basis.sigma = sigma;
  method.basis.centers.strategy = CenterStrategyFromString(!centers.empty() ? centers
                                                           : ggk_prime      ? "uniform"
                                                                            : "goals-uniform");
  method.extension = !extension.empty() ? ActionExtensionFromString(extension)
                     : ggk_prime        ? ActionExtension::kCopy
                                        : DefaultExtension(method.basis.type);
  return method;
}

}  // namespace ggk
