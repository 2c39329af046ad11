#include "graph_operators.h"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <vector>

namespace ggk::internal {

Eigen::SparseMatrix<double> SymmetrizedAdjacency(const Graph& graph) {
  const auto n = static_cast<Eigen::Index>(graph.num_nodes());
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(2 * graph.num_arcs());
  for (const Arc& a : graph.arcs()) {
    entries.emplace_back(a.tail, a.head, 1.0);
    entries.emplace_back(a.head, a.tail, 1.0);
  }
  Eigen::SparseMatrix<double> w(n, n);
  w.setFromTriplets(entries.begin(), entries.end(), [](double x, double) { return x; });
  return w;
}

namespace {
Eigen::VectorXd Degrees(const Eigen::SparseMatrix<double>& w) {
  Eigen::VectorXd d = Eigen::VectorXd::Zero(w.rows());
  for (int k = 0; k < w.outerSize(); ++k) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(w, k); it; ++it) d[it.row()] += it.value();
  }
  return d;
}
}  // namespace

Eigen::SparseMatrix<double> Laplacian(const Graph& graph, bool normalized) {
  const Eigen::SparseMatrix<double> w = SymmetrizedAdjacency(graph);
  const Eigen::VectorXd d = Degrees(w);
  const auto n = w.rows();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(w.nonZeros() + n));
  for (Eigen::Index i = 0; i < n; ++i) {
    if (d[i] > 0)
      entries.emplace_back(static_cast<int>(i), static_cast<int>(i), normalized ? 1.0 : d[i]);
  }
  for (int k = 0; k < w.outerSize(); ++k) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(w, k); it; ++it) {
      const double value =
          normalized ? it.value() / std::sqrt(d[it.row()] * d[it.col()]) : it.value();
      entries.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), -value);
    }
  }
  Eigen::SparseMatrix<double> l(n, n);
  l.setFromTriplets(entries.begin(), entries.end());
  return l;
}

Eigen::SparseMatrix<double> NormalizedAdjacency(const Graph& graph) {
  Eigen::SparseMatrix<double> w = SymmetrizedAdjacency(graph);
  const Eigen::VectorXd d = Degrees(w);
  for (int k = 0; k < w.outerSize(); ++k) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(w, k); it; ++it) {
      it.valueRef() = it.value() / std::sqrt(d[it.row()] * d[it.col()]);
    }
  }
  return w;
}

int EigenvaluesBelow(const Eigen::SparseMatrix<double>& matrix, double x) {
  Eigen::SparseMatrix<double> shifted = matrix;
  for (Eigen::Index i = 0; i < shifted.rows(); ++i) shifted.coeffRef(i, i) -= x;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> factor(shifted);
  if (factor.info() != Eigen::Success) return -1;
  const Eigen::VectorXd d = factor.vectorD();
  double scale = 0.0;
  for (Eigen::Index k = 0; k < matrix.outerSize(); ++k) {
    double column = 0.0;
    for (Eigen::SparseMatrix<double>::InnerIterator it(matrix, k); it; ++it)
      column += std::abs(it.value());
    scale = std::max(scale, column);
  }
  int negative = 0;
  for (Eigen::Index i = 0; i < d.size(); ++i) {
    if (!std::isfinite(d[i]) || std::abs(d[i]) < 1e-13 * std::max(1.0, scale)) return -1;
    negative += d[i] < 0.0 ? 1 : 0;
  }
  return negative;
}

}  // namespace ggk::internal
