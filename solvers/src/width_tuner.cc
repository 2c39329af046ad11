#include "ggk/solvers/width_tuner.h"

#include <ceres/ceres.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

#include "ggk/core/error.h"
#include "ggk/core/random.h"
#include "ggk/core/stopwatch.h"
#include "width_objective.h"

namespace ggk {
namespace {

using width_tuning::Objective;

// Ceres asks for residuals alone at a trial step and then, once the step is accepted, for
// residuals and Jacobian at the same point: each point is computed once, with its Jacobian, and
// kept for the repeat.
class TunerCost final : public ceres::CostFunction {
 public:
  TunerCost(const Objective& objective, const std::vector<ActionId>& policy, int* evaluations)
      : objective_(objective), policy_(policy), evaluations_(evaluations) {
    set_num_residuals(objective.num_residuals());
    mutable_parameter_block_sizes()->push_back(objective.num_params());
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const int params = objective_.num_params();
    const Eigen::VectorXd theta = Eigen::Map<const Eigen::VectorXd>(parameters[0], params);
    if (theta_.size() != params || theta != theta_) {
      objective_.Residuals(policy_, theta, &r_, &jac_);
      theta_ = theta;
      ++*evaluations_;
    }
    if (!r_.allFinite() || !jac_.allFinite()) return false;
    Eigen::Map<Eigen::VectorXd>(residuals, r_.size()) = r_;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          jacobians[0], r_.size(), params) = jac_;
    }
    return true;
  }

 private:
  const Objective& objective_;
  const std::vector<ActionId>& policy_;
  int* evaluations_;
  mutable Eigen::VectorXd theta_, r_;
  mutable Eigen::MatrixXd jac_;
};

}  // namespace

std::string ToString(WidthObjective objective) {
  return EnumToString(kWidthObjectiveNames, objective);
}

WidthObjective WidthObjectiveFromString(std::string_view text) {
  return EnumFromString(kWidthObjectiveNames, text, "width objective");
}

std::vector<int> AssignFolds(std::size_t num_samples, int folds, std::uint64_t seed) {
  if (folds < 1) throw InvalidArgument(fmt::format("AssignFolds: folds = {} must be >= 1", folds));
  std::vector<std::size_t> order(num_samples);
  for (std::size_t i = 0; i < num_samples; ++i) order[i] = i;
  Rng rng = Rng::ForStream(seed, 0, StreamPurpose::kGeneral);
  rng.Shuffle(std::span<std::size_t>(order));
  std::vector<int> fold_of(num_samples, 0);
  for (std::size_t r = 0; r < num_samples; ++r)
    fold_of[order[r]] = static_cast<int>(r % static_cast<std::size_t>(folds));
  return fold_of;
}

void WidthTuner::Options::Validate() const {
  if (!(min_sigma > 0.0 && min_sigma < max_sigma && std::isfinite(max_sigma))) {
    throw InvalidArgument(
        fmt::format("WidthTuner: need 0 < min_sigma ({}) < max_sigma ({})", min_sigma, max_sigma));
  }
  // policy-value searches the bounds and refines from the width it found: it has no starts.
  if (objective != WidthObjective::kPolicyValue) {
    if (starts.empty()) throw InvalidArgument("WidthTuner: starts must hold at least one width");
    for (double s : starts) {
      if (!(s >= min_sigma && s <= max_sigma)) {
        throw InvalidArgument(
            fmt::format("WidthTuner: start {} is outside [{}, {}]", s, min_sigma, max_sigma));
      }
    }
  }
  kFoldsRule.Check(folds, "WidthTuner: folds");
  if (!(ridge >= 0.0) || !std::isfinite(ridge))
    throw InvalidArgument(fmt::format("WidthTuner: ridge = {} must be finite and >= 0", ridge));
  if (!(projection_ridge > 0.0) || !std::isfinite(projection_ridge)) {
    throw InvalidArgument(
        fmt::format("WidthTuner: projection_ridge = {} must be finite and > 0", projection_ridge));
  }
  kShrinkageRule.Check(shrinkage, "WidthTuner: shrinkage");
  if (shrinkage > 0.0 && !per_kernel) {
    throw InvalidArgument(fmt::format(
        "WidthTuner: shrinkage = {} acts on per-kernel widths only: set per_kernel", shrinkage));
  }
  if (max_iterations < 1)
    throw InvalidArgument(
        fmt::format("WidthTuner: max_iterations = {} must be >= 1", max_iterations));
  if (refine_objective == WidthObjective::kPolicyValue) {
    throw InvalidArgument(
        "WidthTuner: the per-kernel refinement needs a differentiable objective (cv-td, mspbe or "
        "oracle-mse), not policy-value");
  }
  for (const auto& [name, value] : {std::pair{"function_tolerance", function_tolerance},
                                    std::pair{"parameter_tolerance", parameter_tolerance}}) {
    if (!(value > 0.0 && value < 1.0))
      throw InvalidArgument(fmt::format("WidthTuner: {} = {} must be in (0, 1)", name, value));
  }
}

WidthTuner::WidthTuner(const Options& options) : options_(options) {
  options_.Validate();
  if (options_.objective == WidthObjective::kPolicyValue) {
    throw InvalidArgument(
        "WidthTuner: policy-value is not smooth in the width, so it is searched over LSPI runs "
        "(RunTunedTrial, ggk tune) instead of minimised by Ceres; WidthTuner takes cv-td, "
        "mspbe or oracle-mse");
  }
}

void WidthTuner::Residuals(const Problem& problem, const std::vector<ActionId>& policy,
                           const Eigen::VectorXd& log_sigmas, Eigen::VectorXd* residuals,
                           Eigen::MatrixXd* jacobian) const {
  Objective(options_, problem).Residuals(policy, log_sigmas, residuals, jacobian);
}

double WidthTuner::Evaluate(const Problem& problem, const std::vector<ActionId>& policy,
                            const Eigen::VectorXd& log_sigmas, Eigen::VectorXd* gradient) const {
  const Objective objective(options_, problem);
  Eigen::VectorXd r;
  Eigen::MatrixXd jac;
  objective.Residuals(policy, log_sigmas, &r, gradient != nullptr ? &jac : nullptr);
  if (!r.allFinite() || (gradient != nullptr && !jac.allFinite())) {
    throw NumericalError(
        "WidthTuner: the objective is not finite at these widths (is LSTD-Q's A singular? "
        "set a ridge > 0)");
  }
  if (gradient != nullptr) *gradient = 2.0 * jac.transpose() * r;
  return r.squaredNorm() + objective.constant();
}

std::vector<double> WidthTuner::Tune(const Problem& problem, const std::vector<ActionId>& policy,
                                     Summary* summary, std::span<const double> warm_start) const {
  const Stopwatch started;
  const Objective objective(options_, problem);
  const int params = objective.num_params();
  std::vector<Eigen::VectorXd> starts;
  if (!warm_start.empty()) {
    if (warm_start.size() != 1 && static_cast<int>(warm_start.size()) != params) {
      throw InvalidArgument(fmt::format("WidthTuner: a warm start of {} widths, expected 1 or {}",
                                        warm_start.size(), params));
    }
    Eigen::VectorXd theta(params);
    for (int q = 0; q < params; ++q) {
      const double sigma = warm_start[warm_start.size() == 1 ? 0 : static_cast<std::size_t>(q)];
      if (!(sigma >= options_.min_sigma && sigma <= options_.max_sigma)) {
        throw InvalidArgument(fmt::format("WidthTuner: warm-start width {} is outside [{}, {}]",
                                          sigma, options_.min_sigma, options_.max_sigma));
      }
      theta[q] = std::log(sigma);
    }
    starts.push_back(theta);
  } else {
    for (double start : options_.starts)
      starts.push_back(Eigen::VectorXd::Constant(params, std::log(start)));
  }
  Summary local;
  Summary& s = summary != nullptr ? *summary : local;
  s = Summary();
  if (options_.screen_starts && starts.size() > 1) {
    Eigen::VectorXd r;
    double best = std::numeric_limits<double>::infinity();
    Eigen::VectorXd chosen = starts[0];
    for (const Eigen::VectorXd& theta : starts) {
      objective.Residuals(policy, theta, &r, nullptr);
      ++s.evaluations;
      if (r.allFinite() && r.squaredNorm() < best) {
        best = r.squaredNorm();
        chosen = theta;
      }
    }
    starts = {chosen};
  }
  double best_cost = std::numeric_limits<double>::infinity();
  std::string failure;
  for (Eigen::VectorXd theta : starts) {
    ceres::Problem ceres_problem;
    ceres_problem.AddResidualBlock(new TunerCost(objective, policy, &s.evaluations), nullptr,
                                   theta.data());
    for (int q = 0; q < params; ++q) {
      ceres_problem.SetParameterLowerBound(theta.data(), q, std::log(options_.min_sigma));
      ceres_problem.SetParameterUpperBound(theta.data(), q, std::log(options_.max_sigma));
    }
    ceres::Solver::Options solver;
    solver.linear_solver_type = ceres::DENSE_QR;
    solver.max_num_iterations = options_.max_iterations;
    solver.function_tolerance = options_.function_tolerance;
    solver.parameter_tolerance = options_.parameter_tolerance;
    solver.logging_type = ceres::SILENT;
    solver.num_threads = 1;
    ceres::Solver::Summary report;
    ceres::Solve(solver, &ceres_problem, &report);
    if (!report.IsSolutionUsable()) {  // a start where the objective is not finite
      failure = report.BriefReport();
      continue;
    }
    // Ceres' cost is half the squared residual norm.
    const double after = 2.0 * report.final_cost + objective.constant();
    if (after < best_cost) {
      best_cost = after;
      s.objective_before = 2.0 * report.initial_cost + objective.constant();
      s.objective_after = after;
      s.ceres_report = report.BriefReport();
      s.sigmas.assign(static_cast<std::size_t>(params), 0.0);
      // exp(log(max)) can round a hair above the bound: clamp to the declared interval.
      for (int q = 0; q < params; ++q) {
        s.sigmas[static_cast<std::size_t>(q)] =
            std::clamp(std::exp(theta[q]), options_.min_sigma, options_.max_sigma);
      }
    }
  }
  if (s.sigmas.empty()) {
    throw NumericalError(
        fmt::format("WidthTuner: the objective is not finite from any start: {}", failure));
  }
  s.time_ms = started.ElapsedMs();
  return s.sigmas;
}

}  // namespace ggk
