#pragma once
/// \file
/// LSTD-Q (Lagoudakis & Parr 2003): the weights of a linear Q^pi from samples.

#include <Eigen/Core>
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "ggk/bases/state_action_basis.h"
#include "ggk/core/enum_names.h"

namespace ggk {

/// Linear solver of A w = b.
/// - kDenseQr (default): complete orthogonal decomposition (rank-revealing QR), whose solution
///   is the minimum-norm one, i.e. the pseudo-inverse solution of the reference code.
/// - kDenseLu: partial-pivoting LU.
/// - kSparseLu: SuiteSparse UMFPACK.
/// - kSparseQr: SuiteSparse SPQR (rank-revealing).
/// Every back-end falls back to the minimum-norm solution when A is rank deficient (rank below k
/// at `rank_tolerance`) or its own factorisation fails, and says so in the Summary, so all four
/// return the same weights up to rounding.
enum class LinearSolverType { kDenseQr, kDenseLu, kSparseLu, kSparseQr };
/// The names of LinearSolverType, in the order the command line and configs list them.
inline constexpr std::array<EnumName<LinearSolverType>, 4> kLinearSolverTypeNames = {{
    {LinearSolverType::kDenseQr, "dense-qr"},
    {LinearSolverType::kDenseLu, "dense-lu"},
    {LinearSolverType::kSparseLu, "sparse-lu"},
    {LinearSolverType::kSparseQr, "sparse-qr"},
}};
/// "dense-qr", "dense-lu", "sparse-lu", "sparse-qr".
std::string ToString(LinearSolverType type);
LinearSolverType LinearSolverTypeFromString(std::string_view text);

/// kFixedPoint (default, the paper's choice): A = Phi^T (Phi - gamma Phi'), b = Phi^T r.
/// kBellmanResidual: A = (Phi - gamma Phi')^T (Phi - gamma Phi'), b = (Phi - gamma Phi')^T r.
enum class LstdForm { kFixedPoint, kBellmanResidual };
/// The names of LstdForm, in the order the command line and configs list them.
inline constexpr std::array<EnumName<LstdForm>, 2> kLstdFormNames = {{
    {LstdForm::kFixedPoint, "fixed-point"},
    {LstdForm::kBellmanResidual, "bellman-residual"},
}};
/// "fixed-point" or "bellman-residual".
std::string ToString(LstdForm form);
LstdForm LstdFormFromString(std::string_view text);

/// The terms of LSTD-Q that do not depend on the policy, in both forms: Phi^T Phi (as m x m
/// blocks of p x p) and Phi^T r. LSPI computes them once per run instead of once per iteration.
struct LstdQFixedTerms {
  std::vector<Eigen::MatrixXd> blocks;
  Eigen::VectorXd b;
};
LstdQFixedTerms PrepareLstdQ(const BlockFeatures& phi, const Eigen::VectorXd& rewards,
                             const Eigen::VectorXd* counts = nullptr);

/// Assembles and solves LSTD-Q. A and b are built from the block structure of the features:
/// samples are grouped by (a_i, a'_i) and each group contributes p x p GEMM products to one block
/// pair, never a per-sample outer product of length-k vectors. Cost O(t p^2 + k^3).
/// LSTD-Q's A (k x k) and b (k) in `form` from features of the samples (phi), of their next
/// states under the policy (phi_next; zero rows for absorbing samples) and the rewards: block by
/// block (each sample touches only its action's block). With `counts`, row i stands for
/// counts[i] identical samples and rewards[i] is the sum of their rewards (MergedTransitions:
/// the sums are the same, the work is not). The one assembly of LSPI and the width tuner.
/// With `fixed` (PrepareLstdQ of the same phi, rewards and counts), the policy-independent terms
/// are taken from it instead of being recomputed: the same sums, bit for bit.
void AssembleLstdQ(const BlockFeatures& phi, const BlockFeatures& phi_next,
                   const Eigen::VectorXd& rewards, double gamma, LstdForm form, Eigen::MatrixXd* a,
                   Eigen::VectorXd* b, const Eigen::VectorXd* counts = nullptr,
                   const LstdQFixedTerms* fixed = nullptr);

class LstdQ {
 public:
  struct Options {
    LinearSolverType solver = LinearSolverType::kDenseQr;
    /// Ridge lambda >= 0: solves (A + lambda I) w = b.
    double ridge = 0.0;
    LstdForm form = LstdForm::kFixedPoint;
    /// Relative threshold under which a pivot counts as zero for the rank, in (0, 1).
    double rank_tolerance = 1e-10;
    void Validate() const;
  };

  struct Summary {
    /// Numerical rank of the (ridged) A at rank_tolerance.
    int rank = 0;
    int num_features = 0;
    /// Estimate of the 1-norm condition number of A (from a dense LU; -1 when k > 4000).
    double condition_estimate = 0.0;
    /// Whether the minimum-norm fallback replaced the back-end's own solution.
    bool fallback_used = false;
    /// Why, when fallback_used.
    std::string fallback_reason;
    double assemble_ms = 0.0;
    double solve_ms = 0.0;
  };

  explicit LstdQ(const Options& options);

  /// Solves A w = b with the chosen back-end.
  /// \throws NumericalError when the result is not finite.
  Eigen::VectorXd SolveSystem(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                              Summary* summary) const;
  /// AssembleLstdQ with options.form, then SolveSystem.
  Eigen::VectorXd Solve(const BlockFeatures& phi, const BlockFeatures& phi_next,
                        const Eigen::VectorXd& rewards, double gamma, Summary* summary = nullptr,
                        const Eigen::VectorXd* counts = nullptr,
                        const LstdQFixedTerms* fixed = nullptr) const;

 private:
  Options options_;
};

}  // namespace ggk
