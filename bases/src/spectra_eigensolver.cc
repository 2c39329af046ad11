// The smallest Laplacian eigenpairs (see graph_operators.h); the Spectra instantiations of ggk
// are kept in this one translation unit.
//
// Single-vector Lanczos finds, in exact arithmetic, one vector per distinct eigenvalue; grids have
// many repeated eigenvalues, so a plain run can return lambda_{p+1} in place of a second copy of
// lambda_p (seen on the three-room maze). The first pass is ggk's thick-restart Lanczos
// (thick_restart_lanczos.h) on the shift-inverted operator: the same method as Spectra's
// SymEigsShiftSolver, with its reorthogonalisation on all cores (docs/performance.md).
// Sylvester's inertia then counts the eigenvalues below the p-th value; only when one is missing,
// deflation passes run Spectra's Lanczos on the shift-inverted operator projected onto the
// orthogonal complement of the vectors found so far. When the complement's smallest eigenvalue is
// not below the current p-th value, nothing below it was missed.

#include <Spectra/SymEigsShiftSolver.h>
#include <Spectra/SymEigsSolver.h>
#include <fmt/format.h>

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <numeric>

#include "graph_operators.h"
#include "thick_restart_lanczos.h"

namespace ggk::internal {
namespace {

// Shift-invert operator of the first pass: y = (L - sigma I)^-1 x by a sparse LDLT
// factorisation. L - sigma I is symmetric positive definite for sigma < 0, so LDLT (without
// pivoting) is stable, and on maze Laplacians it is several times faster than the SparseLU of
// Spectra's SparseSymShiftSolve.
class LdltShiftSolve {
 public:
  using Scalar = double;
  explicit LdltShiftSolve(const Eigen::SparseMatrix<double>& matrix) : matrix_(matrix) {}
  Eigen::Index rows() const { return matrix_.rows(); }
  Eigen::Index cols() const { return matrix_.cols(); }
  void set_shift(double sigma) {
    Eigen::SparseMatrix<double> shifted = matrix_;
    for (Eigen::Index i = 0; i < shifted.rows(); ++i) shifted.coeffRef(i, i) -= sigma;
    factor_.compute(shifted);
    ok_ = factor_.info() == Eigen::Success;
  }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<Eigen::VectorXd>(y_out, rows()) =
        factor_.solve(Eigen::Map<const Eigen::VectorXd>(x_in, rows()));
  }
  bool ok() const { return ok_; }
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>& factor() const { return factor_; }

 private:
  const Eigen::SparseMatrix<double>& matrix_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> factor_;
  bool ok_ = false;
};

// y = P (L - shift I)^-1 P x with P = I - V V^T.
class ProjectedShiftInvert {
 public:
  using Scalar = double;
  ProjectedShiftInvert(const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>& factor,
                       const Eigen::MatrixXd& v)
      : factor_(factor), v_(v) {}
  Eigen::Index rows() const { return v_.rows(); }
  Eigen::Index cols() const { return v_.rows(); }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::VectorXd t = x - v_ * (v_.transpose() * x);
    t = factor_.solve(t);
    t -= v_ * (v_.transpose() * t);
    Eigen::Map<Eigen::VectorXd>(y_out, rows()) = t;
  }

 private:
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>& factor_;
  const Eigen::MatrixXd& v_;
};

}  // namespace

bool SmallestEigenpairs(const Eigen::SparseMatrix<double>& laplacian, int count, double shift,
                        double tolerance, int max_iterations, int num_threads,
                        bool spectra_first_pass, Eigen::VectorXd* values, Eigen::MatrixXd* vectors,
                        std::string* message) {
  const auto n = static_cast<int>(laplacian.rows());
  const int extra = std::max(5, count / 4);
  // Pass 1: thick-restart Lanczos on (L - shift I)^-1 for a few more pairs than asked.
  const int first = std::min(count + extra, n - 2);
  LdltShiftSolve op(laplacian);
  op.set_shift(shift);
  if (!op.ok()) {
    *message = "the sparse LDLT factorisation of L - shift I failed";
    return false;
  }
  const int ncv = std::min(n, std::max(2 * first + 1, first + 20));
  Eigen::VectorXd found_values;
  Eigen::MatrixXd found;
  if (spectra_first_pass) {
    // The same method in Spectra, for comparisons: it reorthogonalises on one core.
    Spectra::SymEigsShiftSolver<LdltShiftSolve> eigs(op, first, ncv, shift);  // refactorises
    eigs.init();
    eigs.compute(Spectra::SortRule::LargestMagn, max_iterations, tolerance,
                 Spectra::SortRule::SmallestAlge);
    if (eigs.info() != Spectra::CompInfo::Successful) {
      *message = fmt::format(
          "Spectra shift-invert Lanczos did not converge ({} pairs, ncv {}, shift {}, {} "
          "restarts)",
          first, ncv, shift, max_iterations);
      return false;
    }
    found_values = eigs.eigenvalues();
    found = eigs.eigenvectors();
  } else {
    ThickRestartLanczos::Options lanczos;
    lanczos.nev = first;
    lanczos.ncv = ncv;
    lanczos.tolerance = tolerance;
    lanczos.max_restarts = max_iterations;
    lanczos.num_threads = num_threads;
    const ThickRestartLanczos::Result first_pass = ThickRestartLanczos(lanczos).Compute(
        [&](const double* x, double* y) { op.perform_op(x, y); }, n);
    if (!first_pass.converged) {
      *message = fmt::format(
          "shift-invert Lanczos did not converge ({} pairs, {} vectors, shift {}, {} restarts)",
          first, ncv, shift, max_iterations);
      return false;
    }
    // mu = 1 / (lambda - shift).
    found_values = (shift + first_pass.values.array().inverse()).matrix();
    found = first_pass.vectors;
  }

  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>& factor = op.factor();
  for (int pass = 0; pass < 20; ++pass) {
    std::vector<double> sorted(found_values.data(), found_values.data() + found_values.size());
    std::sort(sorted.begin(), sorted.end());
    const double pth = sorted[std::min<std::size_t>(count, sorted.size()) - 1];
    // The inertia check first: when L has exactly as many eigenvalues below the p-th value (less
    // the tolerance of the deflation test below) as were found there, nothing was missed, at the
    // cost of one factorisation instead of a Lanczos run on the complement.
    const double below = pth - 1e-9 * std::max(1.0, std::abs(pth));
    const int inertia = EigenvaluesBelow(laplacian, below);
    const auto found_below =
        std::count_if(sorted.begin(), sorted.end(), [&](double v) { return v < below; });
    if (inertia >= 0 && inertia == found_below) break;
    const int complement = n - static_cast<int>(found.cols());
    if (complement < 3)
      break;  // nothing left worth a Lanczos run: the dense check catches the rest
    const int want = std::min(extra, complement - 2);
    ProjectedShiftInvert projected(factor, found);
    const int pass_ncv = std::min(complement, std::max(2 * want + 1, want + 20));
    Spectra::SymEigsSolver<ProjectedShiftInvert> deflated(projected, want, pass_ncv);
    deflated.init();
    deflated.compute(Spectra::SortRule::LargestAlge, max_iterations, tolerance,
                     Spectra::SortRule::LargestAlge);
    if (deflated.info() != Spectra::CompInfo::Successful) {
      *message = fmt::format("Spectra deflation pass {} did not converge", pass + 1);
      return false;
    }
    // mu = 1 / (lambda - shift) on the complement.
    const Eigen::VectorXd mu = deflated.eigenvalues();
    std::vector<int> missed;
    for (int k = 0; k < mu.size(); ++k) {
      const double lambda = shift + 1.0 / mu[k];
      if (lambda < pth - 1e-9 * std::max(1.0, std::abs(pth))) missed.push_back(k);
    }
    if (missed.empty()) break;
    const Eigen::Index old = found.cols();
    found.conservativeResize(Eigen::NoChange, old + static_cast<Eigen::Index>(missed.size()));
    found_values.conservativeResize(old + static_cast<Eigen::Index>(missed.size()));
    for (std::size_t i = 0; i < missed.size(); ++i) {
      found.col(old + static_cast<Eigen::Index>(i)) = deflated.eigenvectors().col(missed[i]);
      found_values[old + static_cast<Eigen::Index>(i)] = shift + 1.0 / mu[missed[i]];
    }
  }
  std::vector<int> order(found_values.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return found_values[a] < found_values[b]; });
  values->resize(count);
  vectors->resize(n, count);
  for (int j = 0; j < count; ++j) {
    (*values)[j] = found_values[order[j]];
    vectors->col(j) = found.col(order[j]);
  }
  return true;
}

}  // namespace ggk::internal
