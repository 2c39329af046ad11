#pragma once
/// \file
/// Policy iteration with exact policy evaluation by a sparse direct solve.

#include "ggk/core/mdp.h"
#include "ggk/solvers/exact_solution.h"

namespace ggk {

/// Howard's policy iteration. Evaluation solves (I - gamma P_pi) V = R_pi exactly with a sparse LU
/// factorisation (SuiteSparse UMFPACK); terminal states get V = 0. Improvement is greedy over
/// allowed actions and keeps the current action unless another is better by more than
/// `improvement_tolerance`, which rules out cycling between tied actions. Starts from the greedy
/// policy of V = 0 (the immediate reward, lowest index on ties).
class PolicyIteration {
 public:
  struct Options {
    /// Cap on improvement steps, >= 1.
    int max_iterations = 10000;
    /// A state switches action only when the gain exceeds this (absolute), >= 0.
    double improvement_tolerance = 1e-12;
    void Validate() const;
  };

  explicit PolicyIteration(const Options& options);

  /// Solves `mdp`. Each iteration costs one sparse LU of an n x n matrix.
  /// \throws NumericalError when the evaluation system is singular or gives non-finite values.
  ExactSolution Solve(const Mdp& mdp, ExactSolverSummary* summary = nullptr) const;

 private:
  Options options_;
};

}  // namespace ggk
