#pragma once
/// \file
/// One trial of the paper's protocol: samples -> graph -> basis -> LSPI -> metrics, timed.

#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ggk/bases/state_action_basis.h"
#include "ggk/bases/state_basis_factory.h"
#include "ggk/core/domain.h"
#include "ggk/core/memory_estimate.h"
#include "ggk/core/sample_set.h"
#include "ggk/graph/sample_graph.h"
#include "ggk/solvers/exact_solution.h"
#include "ggk/solvers/lspi.h"
#include "ggk/solvers/width_tuner.h"
#include "ggk/validation/policy_metrics.h"

namespace ggk {

/// A learning method: a basis family with its options, the action extension and LSPI's options.
struct MethodSpec {
  /// Label in result tables, for example "GGK" or "GGK'".
  std::string name = "GGK";
  /// Family, number of functions p, sigma, centers, GLE / DW options.
  BasisOptions basis;
  ActionExtension extension = ActionExtension::kShift;
  /// How the sample graph is built: its weights and construction (naive, or a robust one).
  SampleGraphOptions graph;
  Lspi::Options lspi;
  /// Tune the width per trial instead of using basis.sigma (which is then the starting width):
  /// RunTunedTrial with these options. Kernel bases only.
  bool tune = false;
  WidthTuner::Options tuning;
  int tune_rounds = 3;
  /// Score every LSPI iteration's greedy policy against the exact solution (learning curves,
  /// TrialResult::iteration_metrics); off by default, it costs one evaluation per iteration.
  bool score_iterations = false;
};

/// What one trial produced.
struct TrialResult {
  PolicyMetrics metrics;
  /// k = m p state-action features of the basis LSPI ran on.
  int num_features = 0;
  /// Stored entries of the state basis (n p dense; the non-zeros of a sparse basis).
  std::int64_t basis_nonzeros = 0;
  int lspi_iterations = 0;
  Lspi::Termination termination = Lspi::Termination::kMaxIterations;
  int rank = 0;
  bool fallback_used = false;
  double graph_ms = 0.0;
  double basis_ms = 0.0;
  double lspi_ms = 0.0;
  double total_ms = 0.0;
  /// Tuned methods: the tuned width (the median of per-kernel widths) and the tuning time.
  double tuned_sigma = 0.0;
  double tune_ms = 0.0;
  /// Distinct goal states the trial's samples enter (GoalsEntered); 0 on continuous domains.
  int goals_entered = 0;
  /// LSPI's per-iteration record.
  std::vector<Lspi::Iteration> history;
  /// Q-hat and the greedy policy, for per-state outputs.
  Lspi::Result lspi;
  /// Diagnostics (trial_diagnostics.h): LSTD-Q's condition estimate in the last iteration (NaN
  /// when not computed), the largest |weight|, the flags of this run (short names, also in
  /// trials.csv) and one sentence per flag or domain warning.
  double condition = NAN;
  /// With MethodSpec::score_iterations: the metrics of each iteration's greedy policy.
  std::vector<PolicyMetrics> iteration_metrics;
  double max_abs_weight = 0.0;
  std::vector<std::string> flags;
  std::vector<std::string> warnings;
};

/// LSPI with `method.lspi` on `features`, then the metrics against `exact`: the
/// learning-and-scoring step that RunTrial and RunTunedTrial share. Fills every field but graph_ms,
/// basis_ms, total_ms and the tuning fields.
TrialResult LearnAndScore(const MethodSpec& method, const StateActionBasis& features,
                          const Domain& domain, const SampleSet& samples,
                          const ExactSolution& exact, double gamma);

/// The method `ggk lspi --basis NAME` (and Python's ggk.lspi) runs, with the command line's
/// defaults: "ggk-copy" is the paper's GGK' (uniform centers, copy extension); "tabular" takes
/// p = `num_states`; an empty `centers` or `extension` takes the family's default (goals-uniform;
/// DefaultExtension). The name is the basis name ("GGK'" for ggk-copy). A peer spec
/// ("fourier:order=5", peer_basis_spec.h) takes its family on the domain's coordinates and
/// ignores kernels, sigma and centers. LSPI keeps its defaults.
/// \throws InvalidArgument for an unknown basis, center strategy or extension.
MethodSpec MethodForBasis(std::string_view basis, int kernels, double sigma,
                          std::string_view centers, std::string_view extension, int num_states);

/// The memory one trial of `method` needs on a domain of `num_states` states and `num_actions`
/// actions from `num_samples` samples, beside the domain and its exact solution
/// (DeterministicDomain::Memory, which callers add once however many trials run): samples, the
/// sample graph and merged transitions, the state and state-action bases (n p dense; one entry
/// per state for a sparse basis, a lower bound), LSTD-Q's system (LstdQ::Memory) and the
/// per-state results. The constants are ggk lspi's measured peaks on room
/// mazes (docs/reliability.md). ggk lspi, tune and experiment check it before they sample.
/// `coordinate_dimension` is the domain's (the peer bases' p depends on it).
MemoryEstimate TrialMemory(const MethodSpec& method, double num_states, int num_actions,
                           double num_samples, int coordinate_dimension);

/// Runs `method` on `samples` of `domain` and scores it against `exact`. Centers are drawn from
/// Rng::ForStream(seed, trial, kCenters), so two methods of one trial with the same center options
/// get the same centers.
TrialResult RunTrial(const MethodSpec& method, const Domain& domain, const SampleSet& samples,
                     const ExactSolution& exact, double gamma, std::uint64_t seed,
                     std::uint64_t trial);

}  // namespace ggk
