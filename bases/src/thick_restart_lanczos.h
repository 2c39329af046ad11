#pragma once
// Private: thick-restart Lanczos for the largest eigenpairs of a symmetric operator, with full
// reorthogonalisation done in fixed row blocks on several threads (docs/performance.md, "GLE").

#include <Eigen/Core>
#include <cstdint>
#include <functional>

namespace ggk::internal {

/// The `nev` largest eigenpairs of the symmetric n x n operator `op` (y = op(x), x and y of
/// length n) by thick-restart Lanczos (Wu and Simon 2000): a Krylov basis of `ncv` vectors,
/// orthogonalised in full against every earlier vector by classical Gram-Schmidt (a second pass
/// whenever the first leaves a coefficient above 1e-12 of the remaining norm), then
/// Rayleigh-Ritz; a restart keeps the best Ritz vectors and continues from the residual.
///
/// Speed: the reorthogonalisation dominates (two or three sweeps over the n x j basis at step j,
/// memory bound), so it runs on fixed blocks of rows in parallel; each block's partial dot
/// products are summed in block order, so the result is bit for bit independent of the thread
/// count.
class ThickRestartLanczos {
 public:
  struct Options {
    int nev = 10;
    /// Krylov basis size, nev < ncv <= n.
    int ncv = 21;
    /// A Ritz pair (theta, y) has converged when |beta y_last| <= tolerance * max(|theta|, eps^2/3)
    /// (the criterion of ARPACK and Spectra).
    double tolerance = 1e-12;
    int max_restarts = 1000;
    /// 0: all hardware threads.
    int num_threads = 0;
    /// Seed of the start vector.
    std::uint64_t seed = 1;
  };

  struct Result {
    /// The nev largest Ritz values, descending, and their unit Ritz vectors.
    Eigen::VectorXd values;
    Eigen::MatrixXd vectors;
    bool converged = false;
    int operations = 0;
    int restarts = 0;
  };

  explicit ThickRestartLanczos(const Options& options) : options_(options) {}
  Result Compute(const std::function<void(const double*, double*)>& op, Eigen::Index n) const;

 private:
  Options options_;
};

}  // namespace ggk::internal
