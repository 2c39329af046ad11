#pragma once
/// \file
/// LSPI with tuned kernel widths: tune for the current policy, run LSPI, retune for the new
/// policy, until the widths settle (docs/tuning.md).

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "ggk/core/number_rule.h"
#include "ggk/solvers/width_tuner.h"
#include "ggk/validation/trial.h"

namespace ggk {

struct TunedTrialResult {
  /// Final widths (one, or one per kernel).
  std::vector<double> sigmas;
  /// Objective at the first round's start and after the last round.
  double objective_before = 0.0;
  double objective_after = 0.0;
  int rounds = 0;
  /// Objective evaluations over all rounds and starts.
  int evaluations = 0;
  double tune_ms = 0.0;
  std::string ceres_report;
  /// (sigma, objective) at the requested scan widths, one global width each, for the policy the
  /// last round tuned for: the landscape the tuner saw.
  std::vector<std::pair<double, double>> scan;
  /// policy-value with per_kernel: the estimated value of the Ceres-refined per-kernel widths'
  /// greedy policy (NaN otherwise), and whether the refinement was kept (that value at least the
  /// searched global width's score; otherwise `sigmas` is the global width).
  double refined_score = std::numeric_limits<double>::quiet_NaN();
  bool refined = false;
  /// The refinement's per-kernel widths, kept or not (empty without a refinement).
  std::vector<double> refined_sigmas;
  /// LSPI with the final widths, scored against the exact solution.
  TrialResult trial;

  /// The global width, or the median of the per-kernel widths (the upper one for an even count).
  double median_sigma() const;
};

/// The rule of the tune-then-LSPI rounds: the config's tune_rounds and `ggk tune --rounds`.
inline constexpr NumberRule kTuneRoundsRule{1, 100, false, false, true};

/// For a GGK or OGK `method` (centers, p, starting sigma, extension, LSPI options): distances from
/// the centers (shortest paths on the sample graph, or Euclidean), LSPI at the starting width,
/// then up to `max_rounds` of (tune for the current policy, LSPI with the tuned widths), stopping
/// early when no width moves by more than 1%. Later rounds start from the previous widths only.
/// `scan`: global widths at which to report the objective of the last round's policy.
/// With the policy-value objective there are no rounds: MaximizeOverLogWidth over
/// [tuning.min_sigma, tuning.max_sigma] runs LSPI at each width it tries, scores the greedy
/// policy by EstimatedPolicyValue, and keeps the best run; `scan` then lists every width tried
/// with its score, and `evaluations` counts the LSPI runs. With tuning.per_kernel as well,
/// WidthTuner (tuning.refine_objective) then fits one width per kernel from the searched width for
/// its greedy policy, LSPI runs once more at those widths, and the refined run replaces the
/// searched one only when its greedy policy's estimated value is at least as large.
/// A compact support (method.basis.support) is tuned only by policy-value with one width: each
/// run then uses the kernels cut beyond C sigma, as RunTrial builds them.
/// \throws InvalidArgument for a family other than GGK and OGK, or a compact support with
///   another objective or with tuning.per_kernel.
/// Whether `tuning` can tune a compact support: policy-value with one width (the other objectives
/// and the per-kernel refinement differentiate full kernels).
bool TunesCompactSupport(const WidthTuner::Options& tuning);

TunedTrialResult RunTunedTrial(const MethodSpec& method, const WidthTuner::Options& tuning,
                               const Domain& domain, const SampleSet& samples,
                               const ExactSolution& exact, double gamma, std::uint64_t seed,
                               std::uint64_t trial, int max_rounds = 3,
                               const std::vector<double>& scan = {});

}  // namespace ggk
