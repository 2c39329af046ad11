#pragma once
/// \file
/// Tuning Gaussian kernel widths from samples with Ceres (docs/tuning.md; the paper's section 7
/// leaves the width open).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ggk/bases/state_action_basis.h"
#include "ggk/core/domain.h"
#include "ggk/core/enum_names.h"
#include "ggk/core/estimated_model.h"
#include "ggk/core/number_rule.h"
#include "ggk/core/sample_set.h"
#include "ggk/solvers/exact_solution.h"

namespace ggk {

/// Objectives of WidthTuner. Both sample-based ones are cross-validated: the samples are split
/// into K folds (AssignFolds), the LSTD-Q weights w_-k for the fixed policy are fitted on the
/// other folds, and the fold's own samples score them; TD error delta = r + gamma Q-hat(s',
/// pi(s')) - Q-hat(s, a).
/// - kCvTd: the mean squared held-out TD error, sum_k sum_{i in k} delta_i^2 / t.
/// - kMspbe: the held-out mean squared projected Bellman error: on each fold, the TD errors
///   projected onto the features by least squares on that fold's samples, ||Pi_k delta||^2,
///   summed over folds and divided by t. Pi_k = Phi_k (Phi_k^T Phi_k + t_k lambda I)^-1 Phi_k^T,
///   lambda = Options::projection_ridge. Why held out: on the samples LSTD-Q was fitted on,
///   Phi^T delta = b - A w = 0, so the in-sample MSPBE of the LSTD-Q solution is zero (up to the
///   ridge) for every width and cannot rank widths.
/// - kOracleMse: for studies only, never from samples alone: the mean squared error of
///   V-hat(s) = Q-hat(s, pi-hat(s)) against V* over non-goal states, w fitted on all samples.
/// - kPolicyValue (the default of ggk tune): policy-aware and not smooth in the width, so it is
///   not a WidthTuner objective but a search (MaximizeOverLogWidth, width_search.h) run by
///   RunTunedTrial: each width's LSPI greedy policy is scored by its value on the model the
///   samples estimate (EstimatedPolicyValue), from samples alone.
enum class WidthObjective { kCvTd, kMspbe, kOracleMse, kPolicyValue };
/// The names of WidthObjective, in the order the command line and configs list them.
inline constexpr std::array<EnumName<WidthObjective>, 4> kWidthObjectiveNames = {{
    {WidthObjective::kCvTd, "cv-td"},
    {WidthObjective::kMspbe, "mspbe"},
    {WidthObjective::kOracleMse, "oracle-mse"},
    {WidthObjective::kPolicyValue, "policy-value"},
}};
/// "cv-td", "mspbe", "oracle-mse" or "policy-value".
std::string ToString(WidthObjective objective);
WidthObjective WidthObjectiveFromString(std::string_view text);

/// The fold (0 .. folds-1) of each of `num_samples` samples: a seeded shuffle dealt round-robin,
/// so fold sizes differ by at most one.
std::vector<int> AssignFolds(std::size_t num_samples, int folds, std::uint64_t seed);

/// Tunes log sigma (one global width, or one per kernel) of Gaussian kernels K(s, c_j) =
/// exp(-D(s, c_j)^2 / (2 sigma_j^2)), where D is any distance table (shortest paths for GGK,
/// Euclidean for OGK), for LSTD-Q with the copy or shift extension. The objectives are sums of
/// squares, minimised by Ceres' Levenberg-Marquardt within the sigma bounds from several starts.
/// Derivatives are exact: d w / d theta = A^-1 (d b / d theta - d A / d theta w) (implicit
/// differentiation through the LSTD-Q solve), with d K / d log sigma_j = K D^2 / sigma_j^2.
class WidthTuner {
 public:
  /// The rules of folds and shrinkage, read by Options::Validate, the config (tune_folds,
  /// tune_shrinkage) and the flags (--folds, --shrinkage).
  static constexpr NumberRule kFoldsRule{2, 100, false, false, true};
  static constexpr NumberRule kShrinkageRule{0.0, 1e6};

  struct Options {
    WidthObjective objective = WidthObjective::kCvTd;
    /// One global width (false) or one per kernel (true). With kPolicyValue (RunTunedTrial),
    /// per-kernel widths are a Ceres refinement of the searched global width by
    /// `refine_objective`, kept only when its greedy policy scores at least as well.
    bool per_kernel = false;
    /// The differentiable objective of that refinement: kCvTd, kMspbe or kOracleMse (studies).
    WidthObjective refine_objective = WidthObjective::kCvTd;
    /// Per kernel only, >= 0: adds shrinkage * mean(r^2) * sum_j (log sigma_j - mean log
    /// sigma)^2 to the objective, pulling the widths toward a common one (mean(r^2) over the
    /// samples makes it independent of the reward scale). 0: no penalty.
    double shrinkage = 0.0;
    /// Bounds on sigma, 0 < min_sigma < max_sigma.
    double min_sigma = 0.25;
    double max_sigma = 30.0;
    /// Global starting widths (multi-start).
    std::vector<double> starts = {1.0, 4.0, 12.0};
    /// true: evaluate the objective at every start and run Levenberg-Marquardt from the best one
    /// only; false: run it from every start and keep the best end (costlier, rarely better).
    bool screen_starts = true;
    /// Folds of kCvTd and kMspbe, >= 2.
    int folds = 5;
    /// Ridge of the LSTD-Q solves inside the objective, >= 0 (keeps A invertible so the
    /// derivative exists).
    double ridge = 1e-8;
    /// lambda of kMspbe's projection, > 0: added to the fold's mean Gram matrix
    /// Phi_k^T Phi_k / t_k, whose entries are at most 1 for Gaussian kernels.
    double projection_ridge = 1e-6;
    /// Levenberg-Marquardt iterations per start.
    int max_iterations = 50;
    /// Ceres' stopping tolerances, in (0, 1): a run stops when a step changes the objective by
    /// a relative `function_tolerance`, or log sigma by about a relative `parameter_tolerance`.
    double function_tolerance = 1e-6;
    double parameter_tolerance = 1e-8;
    /// Seed of the fold assignment.
    std::uint64_t seed = 1;
    void Validate() const;
  };

  /// What the objective needs; pointers must outlive the tuner's calls.
  struct Problem {
    /// n x p distances from each state to each center (+infinity when unreachable).
    const Eigen::MatrixXd* distances = nullptr;
    ActionExtension extension = ActionExtension::kShift;
    /// Required for kShift.
    const EstimatedModel* model = nullptr;
    const SampleSet* samples = nullptr;
    /// For the allowed actions and goals.
    const Domain* domain = nullptr;
    /// Required for kOracleMse.
    const ExactSolution* exact = nullptr;
    double gamma = 0.9;
  };

  struct Summary {
    std::vector<double> sigmas;
    double objective_before = 0.0;  // at the best start's initial widths
    double objective_after = 0.0;
    /// Objective evaluations (residuals, with or without the Jacobian) over all starts.
    int evaluations = 0;
    double time_ms = 0.0;
    /// Ceres' brief report of the winning start.
    std::string ceres_report;
  };

  explicit WidthTuner(const Options& options);

  /// The objective at log-widths `log_sigmas` (size 1 or p) for the fixed `policy`, and its exact
  /// gradient when `gradient` is given.
  /// \throws NumericalError when it is not finite (a singular LSTD-Q system without a ridge).
  double Evaluate(const Problem& problem, const std::vector<ActionId>& policy,
                  const Eigen::VectorXd& log_sigmas, Eigen::VectorXd* gradient = nullptr) const;

  /// Minimises the objective for `policy`; returns the widths (size 1 or p). With `warm_start`
  /// (widths of size 1 or p, within the bounds) a single start from those widths replaces the
  /// multi-start, as when retuning for a slightly changed policy.
  /// \throws NumericalError when the objective is not finite from any start.
  std::vector<double> Tune(const Problem& problem, const std::vector<ActionId>& policy,
                           Summary* summary = nullptr,
                           std::span<const double> warm_start = {}) const;

  /// Residuals and Jacobian (residuals x parameters) whose squared norm is the objective, less
  /// for kCvTd a width-independent constant (the spread of rewards among identical
  /// transitions, which are merged into one residual); exposed for Ceres and tests.
  void Residuals(const Problem& problem, const std::vector<ActionId>& policy,
                 const Eigen::VectorXd& log_sigmas, Eigen::VectorXd* residuals,
                 Eigen::MatrixXd* jacobian) const;

 private:
  Options options_;
};

}  // namespace ggk
