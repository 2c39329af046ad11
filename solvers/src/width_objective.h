#pragma once
// The objective WidthTuner minimises, private to the solvers module: the samples merged by
// (fold, s, a, s', absorbing) and split into folds once, then per evaluation the residuals and
// their exact Jacobian (implicit differentiation through LSTD-Q and, for kMspbe, through the
// projection). See width_tuner.h for the definitions of the objectives.

#include <Eigen/Core>
#include <vector>

#include "ggk/core/merged_transitions.h"
#include "ggk/solvers/width_tuner.h"

namespace ggk::width_tuning {

// Samples merged by (fold, s, a, s', absorbing): counts, reward sums, the rows of each fold, and
// the constant part of the squared TD error that the rows cannot see (the spread of rewards
// inside a row). With one fold (no cross-validation) the only fold both trains and scores.
// The merged transitions (group = fold) with the fold bookkeeping.
struct Rows : MergedTransitions {
  std::vector<std::vector<Eigen::Index>> held_out;  // rows of each fold
  std::vector<std::vector<Eigen::Index>> train;     // rows of the other folds
  std::vector<double> fold_samples;                 // samples of each fold
  double reward_spread = 0.0;
  double reward_square_mean = 0.0;  // mean r^2 over the samples
  double num_samples = 0.0;
};

class Blocks;
struct RowFeatures;
struct Solution;

// The objective of one problem; the options and problem must outlive it.
class Objective {
 public:
  /// \throws InvalidArgument for an incomplete or inconsistent problem.
  Objective(const WidthTuner::Options& options, const WidthTuner::Problem& problem);

  int num_params() const { return options_.per_kernel ? p_ : 1; }
  int num_residuals() const { return num_data_residuals() + (shrinks() ? p_ : 0); }
  // What the residuals cannot see: the reward spread within merged rows (kCvTd only).
  double constant() const {
    return options_.objective == WidthObjective::kCvTd ? rows_.reward_spread / rows_.num_samples
                                                       : 0.0;
  }

  // Residuals (num_residuals()) and, when `jacobian` is given, their Jacobian
  // (num_residuals() x num_params()) at `log_sigmas` for the fixed `policy`.
  void Residuals(const std::vector<ActionId>& policy, const Eigen::VectorXd& log_sigmas,
                 Eigen::VectorXd* residuals, Eigen::MatrixXd* jacobian) const;

 private:
  int num_data_residuals() const {
    return options_.objective == WidthObjective::kOracleMse ? static_cast<int>(scored_.size())
                                                            : static_cast<int>(rows_.s.size());
  }
  bool shrinks() const { return options_.per_kernel && options_.shrinkage > 0.0; }
  void Shrinkage(const Eigen::VectorXd& theta, Eigen::VectorXd* residuals,
                 Eigen::MatrixXd* jacobian) const;
  void CvTd(const RowFeatures& f, const std::vector<Eigen::Index>& fold, const Solution& sol,
            Eigen::VectorXd* residuals, Eigen::MatrixXd* jacobian) const;
  void Mspbe(const RowFeatures& f, std::size_t k, const Solution& sol, Eigen::VectorXd* residuals,
             Eigen::MatrixXd* jacobian) const;
  void Oracle(const Blocks& blocks, const Solution& sol, Eigen::VectorXd* residuals,
              Eigen::MatrixXd* jacobian) const;

  const WidthTuner::Options& options_;
  const WidthTuner::Problem& problem_;
  int p_ = 0;
  int m_ = 0;
  Rows rows_;
  std::vector<StateId> scored_;
};

}  // namespace ggk::width_tuning
