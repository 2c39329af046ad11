#pragma once
/// \file
/// Graph-Laplacian eigenbases (Mahadevan's proto-value functions; paper section 4.3).

#include <string>
#include <vector>

#include "ggk/bases/state_basis.h"
#include "ggk/graph/graph.h"

namespace ggk {

/// The p eigenvectors of smallest eigenvalue of L = D - W (or, normalized, I - D^-1/2 W D^-1/2)
/// of the symmetrised graph (W = max(A, A^T), so a one-way observed transition links both
/// states). Each vector has unit norm and its largest-magnitude entry positive; sorted by
/// eigenvalue. A graph with c components has c zero eigenvalues, and every isolated node
/// (a state the samples never visited) is a component of its own: its indicator vector is an
/// eigenvector of eigenvalue 0 (normalized: L_ii = 0 for isolated nodes, Chung's convention), so
/// sparse sampling spends the first eigenvectors on isolated states.
///
/// Solver: below dense_threshold states (default 200, near the measured crossover) the dense
/// SelfAdjointEigenSolver; otherwise ("lanczos") thick-restart Lanczos in shift-invert mode
/// around a small negative shift (L is singular, so a zero shift breaks the factorisation; the
/// shifted matrix is factorised by sparse LDLT), its reorthogonalisation on num_threads threads,
/// then Sylvester's inertia and, when it shows a missed eigenvalue, deflation passes (Spectra's
/// Lanczos on the shift-inverted operator projected off the vectors found) until no eigenvalue
/// below the p-th is missing: single-vector Lanczos alone can drop copies of the repeated
/// eigenvalues that grids have. Every returned pair is checked: ||L v - lambda v||
/// must be below residual_tolerance * max(1, ||L||_1) or NumericalError is thrown.
class LaplacianEigenBasis final : public StateBasis {
 public:
  struct Options {
    /// Number of eigenvectors p, in [1, n].
    int num_features = 20;
    /// Use I - D^-1/2 W D^-1/2 instead of D - W.
    bool normalized = false;
    /// States below which the dense solver is used; 0 forces Lanczos.
    int dense_threshold = 200;
    /// Lanczos: shift of the shift-invert transformation, < 0.
    double shift = -1e-3;
    /// Lanczos: convergence tolerance of the Ritz values (relative, as ARPACK's and Spectra's).
    double tolerance = 1e-12;
    /// Lanczos: restarts allowed.
    int max_iterations = 2000;
    /// Lanczos: threads of the reorthogonalisation, >= 0 (0: all); the basis is bit for bit the
    /// same for any count.
    int num_threads = 0;
    /// Run the first pass with Spectra's SymEigsShiftSolver (reorthogonalising on one core)
    /// instead of ggk's thick-restart Lanczos: for comparisons (basis_benchmark). The pairs agree
    /// to the tolerance, not bit for bit.
    bool spectra_first_pass = false;
    /// Accepted residual, relative to max(1, ||L||_1).
    double residual_tolerance = 1e-9;
    void Validate() const;
  };

  /// \throws InvalidArgument for invalid options or p > n; NumericalError when the eigensolver
  ///   fails or a residual is too large.
  LaplacianEigenBasis(const Graph& graph, const Options& options);
  BasisType type() const override { return BasisType::kLaplacianEigen; }

  /// Ascending eigenvalues of the returned vectors.
  const std::vector<double>& eigenvalues() const { return eigenvalues_; }
  /// ||L v_j - lambda_j v_j||_2 of each returned pair.
  const std::vector<double>& residuals() const { return residuals_; }
  /// "dense", "lanczos" or "spectra" (spectra_first_pass).
  const std::string& solver() const { return solver_; }

 private:
  std::vector<double> eigenvalues_;
  std::vector<double> residuals_;
  std::string solver_;
};

}  // namespace ggk
