#include "ggk/bases/laplacian_eigen_basis.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "ggk/core/error.h"
#include "graph_operators.h"

namespace ggk {

void LaplacianEigenBasis::Options::Validate() const {
  if (num_features < 1)
    throw InvalidArgument(
        fmt::format("LaplacianEigenBasis: num_features = {} must be >= 1", num_features));
  if (dense_threshold < 0) {
    throw InvalidArgument(
        fmt::format("LaplacianEigenBasis: dense_threshold = {} must be >= 0", dense_threshold));
  }
  if (!(shift < 0.0) || !std::isfinite(shift)) {
    throw InvalidArgument(
        fmt::format("LaplacianEigenBasis: shift = {} must be finite and < 0 (L is singular: a zero "
                    "shift breaks the factorisation)",
                    shift));
  }
  if (num_threads < 0) {
    throw InvalidArgument(
        fmt::format("LaplacianEigenBasis: num_threads = {} must be >= 0", num_threads));
  }
  if (!(tolerance > 0.0) || !(residual_tolerance > 0.0) || max_iterations < 1) {
    throw InvalidArgument(
        fmt::format("LaplacianEigenBasis: tolerance = {}, residual_tolerance = {} must be > 0 and "
                    "max_iterations = {} >= 1",
                    tolerance, residual_tolerance, max_iterations));
  }
}

LaplacianEigenBasis::LaplacianEigenBasis(const Graph& graph, const Options& options) {
  options.Validate();
  const auto n = static_cast<int>(graph.num_nodes());
  const int p = options.num_features;
  if (p > n)
    throw InvalidArgument(
        fmt::format("LaplacianEigenBasis: p = {} eigenvectors exceed the {} states", p, n));
  const Eigen::SparseMatrix<double> laplacian = internal::Laplacian(graph, options.normalized);

  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
  // Lanczos needs nev < ncv <= n; small or nearly full requests go to the dense solver.
  const bool dense = n < options.dense_threshold || p + 2 > n;
  if (dense) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver{Eigen::MatrixXd(laplacian)};
    if (solver.info() != Eigen::Success)
      throw NumericalError("LaplacianEigenBasis: the dense eigensolver failed");
    values = solver.eigenvalues().head(p);
    vectors = solver.eigenvectors().leftCols(p);
    solver_ = "dense";
  } else {
    std::string message;
    if (!internal::SmallestEigenpairs(laplacian, p, options.shift, options.tolerance,
                                      options.max_iterations, options.num_threads,
                                      options.spectra_first_pass, &values, &vectors, &message)) {
      throw NumericalError("LaplacianEigenBasis: " + message);
    }
    solver_ = options.spectra_first_pass ? "spectra" : "lanczos";
  }
  // Sort ascending, fix signs, check every pair.
  std::vector<int> order(p);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return values[a] < values[b]; });
  double norm_l1 = 0.0;
  for (int k = 0; k < laplacian.outerSize(); ++k) {
    double column = 0.0;
    for (Eigen::SparseMatrix<double>::InnerIterator it(laplacian, k); it; ++it)
      column += std::abs(it.value());
    norm_l1 = std::max(norm_l1, column);
  }
  const double accepted = options.residual_tolerance * std::max(1.0, norm_l1);
  values_.resize(n, p);
  for (int j = 0; j < p; ++j) {
    Eigen::VectorXd v = vectors.col(order[j]);
    v.normalize();
    Eigen::Index largest = 0;
    v.cwiseAbs().maxCoeff(&largest);
    if (v[largest] < 0) v = -v;
    const double lambda = values[order[j]];
    const double residual = (laplacian * v - lambda * v).norm();
    if (!(residual <= accepted)) {
      throw NumericalError(
          fmt::format("LaplacianEigenBasis: eigenpair {} (lambda = {:.6g}, {} solver) has residual "
                      "{:.3g} > {:.3g}",
                      j, lambda, solver_, residual, accepted));
    }
    values_.col(j) = v;
    eigenvalues_.push_back(lambda);
    residuals_.push_back(residual);
  }
}

}  // namespace ggk
