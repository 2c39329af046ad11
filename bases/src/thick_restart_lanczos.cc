#include "thick_restart_lanczos.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ggk/core/parallel_for.h"

namespace ggk::internal {
namespace {

// Rows per block: a block of a 100-column basis (1.6 MB) stays in a core's L2 cache between the
// two uses of the fused pass below.
constexpr Eigen::Index kBlockRows = 2048;
// Blocks per thread at least: below 16,384 rows a sweep is too short to pay for starting threads.
constexpr std::size_t kBlocksPerThread = 8;
// A vector w counts as orthogonal to the basis when every |v_i^T w| <= kOrthogonality ||w||:
// about 50 n eps at n = 1e5, below what a second Gram-Schmidt pass would change in the Ritz
// values at the convergence tolerance (1e-12 relative).
constexpr double kOrthogonality = 1e-12;

// A portable uniform in [-0.5, 0.5) from (seed, i) (splitmix64), so the start vector is the same
// on every platform.
double StartEntry(std::uint64_t seed, std::uint64_t i) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ULL + i + 1;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53 - 0.5;
}

// The row blocks of an n-vector and the sums over them, in block order.
class Blocks {
 public:
  Blocks(Eigen::Index n, int threads)
      : n_(n), count_((n + kBlockRows - 1) / kBlockRows), threads_(threads) {}

  // body(b, first_row, rows) for every block b, blocks split over the threads.
  template <typename Body>
  void ForEach(const Body& body) const {
    ParallelFor(
        static_cast<std::size_t>(count_), threads_,
        [&](std::size_t begin, std::size_t end) {
          for (std::size_t b = begin; b < end; ++b) {
            const Eigen::Index first = static_cast<Eigen::Index>(b) * kBlockRows;
            body(static_cast<Eigen::Index>(b), first, std::min(kBlockRows, n_ - first));
          }
        },
        kBlocksPerThread);
  }
  Eigen::Index count() const { return count_; }

 private:
  Eigen::Index n_;
  Eigen::Index count_;
  int threads_;
};

// Orthogonalises w against the first `k` columns of v by classical Gram-Schmidt, with a second
// pass when the first leaves w measurably non-orthogonal ("twice is enough"); returns the
// coefficients (summed over the passes) and sets *norm to the norm of the result. The second
// sweep subtracts the first pass and, block by block while the block is in cache, forms the
// dot products v^T w and the norm of what is left. When every |v_i^T w| is at most
// kOrthogonality times that norm, w is orthogonal to working precision and the third sweep (the
// second subtraction) is skipped.
Eigen::VectorXd Orthogonalise(const Eigen::MatrixXd& v, Eigen::Index k, Eigen::VectorXd& w,
                              const Blocks& blocks, double* norm) {
  Eigen::MatrixXd partial(k, blocks.count());
  blocks.ForEach([&](Eigen::Index b, Eigen::Index first, Eigen::Index rows) {
    partial.col(b).noalias() = v.block(first, 0, rows, k).transpose() * w.segment(first, rows);
  });
  const Eigen::VectorXd h1 = partial.rowwise().sum();
  Eigen::VectorXd squares(blocks.count());
  blocks.ForEach([&](Eigen::Index b, Eigen::Index first, Eigen::Index rows) {
    w.segment(first, rows).noalias() -= v.block(first, 0, rows, k) * h1;
    partial.col(b).noalias() = v.block(first, 0, rows, k).transpose() * w.segment(first, rows);
    squares[b] = w.segment(first, rows).squaredNorm();
  });
  const Eigen::VectorXd h2 = partial.rowwise().sum();
  const double first_norm = std::sqrt(squares.sum());
  if (h2.cwiseAbs().maxCoeff() <= kOrthogonality * first_norm) {
    *norm = first_norm;
    return h1;
  }
  blocks.ForEach([&](Eigen::Index b, Eigen::Index first, Eigen::Index rows) {
    w.segment(first, rows).noalias() -= v.block(first, 0, rows, k) * h2;
    squares[b] = w.segment(first, rows).squaredNorm();
  });
  *norm = std::sqrt(squares.sum());
  return h1 + h2;
}

// v.leftCols(k) <- v.leftCols(m) * y (m x k), block by block.
void RotateBasis(Eigen::MatrixXd& v, Eigen::Index m, const Eigen::MatrixXd& y,
                 const Blocks& blocks) {
  blocks.ForEach([&](Eigen::Index, Eigen::Index first, Eigen::Index rows) {
    const Eigen::MatrixXd rotated = v.block(first, 0, rows, m) * y;
    v.block(first, 0, rows, y.cols()) = rotated;
  });
}

}  // namespace

ThickRestartLanczos::Result ThickRestartLanczos::Compute(
    const std::function<void(const double*, double*)>& op, Eigen::Index n) const {
  const Eigen::Index nev = options_.nev;
  const Eigen::Index m = std::min<Eigen::Index>(options_.ncv, n);
  const Blocks blocks(n, ResolveThreads(options_.num_threads));
  const double eps = std::numeric_limits<double>::epsilon();
  const double eps23 = std::pow(eps, 2.0 / 3.0);

  Result result;
  Eigen::MatrixXd v(n, m);
  // Column j of t: op(v_j) = sum_i t(i, j) v_i + t(j + 1, j) v_{j+1}; after a restart, row k
  // holds the couplings of the kept Ritz vectors to the residual direction.
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(m + 1, m);
  Eigen::VectorXd w(n);
  for (Eigen::Index i = 0; i < n; ++i)
    w[i] = StartEntry(options_.seed, static_cast<std::uint64_t>(i));
  v.col(0) = w / w.norm();
  Eigen::Index k = 0;  // vectors kept from the last cycle
  double beta = 0.0;
  for (;;) {
    for (Eigen::Index j = k; j < m; ++j) {
      op(v.col(j).data(), w.data());
      ++result.operations;
      double norm = 0.0;
      const Eigen::VectorXd h = Orthogonalise(v, j + 1, w, blocks, &norm);
      t.col(j).head(j + 1) = h;
      beta = norm;
      if (j + 1 == m) break;
      if (!(beta > eps * std::max(1.0, std::abs(h[j])) * std::sqrt(static_cast<double>(n)))) {
        // An invariant subspace: continue from a fresh direction orthogonal to the basis.
        for (Eigen::Index i = 0; i < n; ++i)
          w[i] = StartEntry(options_.seed + 1 + static_cast<std::uint64_t>(j),
                            static_cast<std::uint64_t>(i));
        double fresh = 0.0;
        Orthogonalise(v, j + 1, w, blocks, &fresh);
        v.col(j + 1) = w / fresh;
        t(j + 1, j) = 0.0;
        continue;
      }
      v.col(j + 1) = w / beta;
      t(j + 1, j) = beta;
    }
    // Rayleigh-Ritz on the symmetric part of the m x m projection.
    const Eigen::MatrixXd square = t.topRows(m);
    const Eigen::MatrixXd symmetric = 0.5 * (square + square.transpose());
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ritz(symmetric);
    // Descending order: the largest Ritz values are the last columns.
    const Eigen::VectorXd theta = ritz.eigenvalues().reverse();
    const Eigen::MatrixXd y = ritz.eigenvectors().rowwise().reverse();
    Eigen::Index converged = 0;
    while (converged < nev &&
           std::abs(beta * y(m - 1, converged)) <=
               options_.tolerance * std::max(std::abs(theta[converged]), eps23)) {
      ++converged;
    }
    if (converged == nev || result.restarts >= options_.max_restarts) {
      result.converged = converged == nev;
      RotateBasis(v, m, y.leftCols(nev), blocks);
      result.values = theta.head(nev);
      result.vectors = v.leftCols(nev);
      return result;
    }
    // Thick restart: keep the best Ritz vectors (more when many have converged), then the
    // residual direction; the kept block of t is diagonal with the couplings in row k.
    ++result.restarts;
    k = std::min(m - 2, nev + std::max<Eigen::Index>((m - nev) / 3, converged / 2));
    RotateBasis(v, m, y.leftCols(k), blocks);
    v.col(k) = w / beta;
    t.setZero();
    for (Eigen::Index i = 0; i < k; ++i) {
      t(i, i) = theta[i];
      t(k, i) = beta * y(m - 1, i);
      t(i, k) = t(k, i);
    }
  }
}

}  // namespace ggk::internal
