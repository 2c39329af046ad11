#pragma once
/// \file
/// Tuning Gaussian kernel widths from samples with Ceres (issue 6; the paper's section 7 leaves
/// the width open).

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ggk/bases/state_action_basis.h"
#include "ggk/core/domain.h"
#include "ggk/core/estimated_model.h"
#include "ggk/core/sample_set.h"
#include "ggk/solvers/exact_solution.h"

namespace ggk {

/// Objectives of WidthTuner.
/// - kCvTd: K-fold cross-validated mean squared TD error r + gamma Q-hat(s', pi(s')) - Q-hat(s, a)
///   of the LSTD-Q solution for a fixed policy, each fold's weights trained on the other folds.
/// - kOracleMse: for studies only, never from samples alone: the mean squared error of
///   V-hat(s) = Q-hat(s, pi-hat(s)) against V* over non-goal states.
enum class WidthObjective { kCvTd, kOracleMse };
/// "cv-td" or "oracle-mse".
std::string ToString(WidthObjective objective);
WidthObjective WidthObjectiveFromString(std::string_view text);

/// Tunes log sigma (one global width, or one per kernel) of Gaussian kernels K(s, c_j) =
/// exp(-D(s, c_j)^2 / (2 sigma_j^2)), where D is any distance table (shortest paths for GGK,
/// Euclidean for OGK), for LSTD-Q with the copy or shift extension. The objectives are sums of
/// squares, minimised by Ceres' Levenberg-Marquardt within the sigma bounds from several starts.
/// Derivatives are exact: d w / d theta = A^-1 (d b / d theta - d A / d theta w) (implicit
/// differentiation through the LSTD-Q solve), with d K / d log sigma_j = K D^2 / sigma_j^2.
class WidthTuner {
 public:
  struct Options {
    WidthObjective objective = WidthObjective::kCvTd;
    /// One global width (false) or one per kernel (true).
    bool per_kernel = false;
    /// Bounds on sigma, 0 < min_sigma < max_sigma.
    double min_sigma = 0.25;
    double max_sigma = 30.0;
    /// Global starting widths (multi-start); the best result wins.
    std::vector<double> starts = {1.0, 4.0, 12.0};
    /// Folds of kCvTd, >= 2.
    int folds = 5;
    /// Ridge of the LSTD-Q solves inside the objective, >= 0 (keeps A invertible so the
    /// derivative exists).
    double ridge = 1e-8;
    /// Levenberg-Marquardt iterations per start.
    int max_iterations = 50;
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
    int evaluations = 0;
    double time_ms = 0.0;
    /// Ceres' brief report of the winning start.
    std::string ceres_report;
  };

  explicit WidthTuner(const Options& options);

  /// The objective at log-widths `log_sigmas` (size 1 or p) for the fixed `policy`, and its exact
  /// gradient when `gradient` is given.
  double Evaluate(const Problem& problem, const std::vector<ActionId>& policy,
                  const Eigen::VectorXd& log_sigmas, Eigen::VectorXd* gradient = nullptr) const;

  /// Minimises the objective for `policy`; returns the widths (size 1 or p).
  std::vector<double> Tune(const Problem& problem, const std::vector<ActionId>& policy,
                           Summary* summary = nullptr) const;

  /// Residuals and Jacobian (rows x parameters) whose squared norm is the objective times its
  /// normaliser; exposed for Ceres and tests.
  void Residuals(const Problem& problem, const std::vector<ActionId>& policy,
                 const Eigen::VectorXd& log_sigmas, Eigen::VectorXd* residuals,
                 Eigen::MatrixXd* jacobian) const;

 private:
  Options options_;
};

}  // namespace ggk
