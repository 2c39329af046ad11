#pragma once
/// \file
/// LSTD-Q (Lagoudakis & Parr 2003): the weights of a linear Q^pi from samples.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ggk/bases/state_action_basis.h"
#include "ggk/core/enum_names.h"
#include "ggk/core/memory_estimate.h"
#include "ggk/core/number_rule.h"

namespace ggk {

/// Linear solver of A w = b.
/// - kAuto (default): kDenseQr for dense features; for sparse features (a sparse basis), kSparseLu
///   when every feature is sampled and k <= LstdQ::Options::iterative_features, kSparseQr when
///   some feature is never sampled (A has empty rows: the minimum-norm solution needs QR), and
///   kIterative above iterative_features. The choice is reported in Summary::solver.
/// - kDenseQr: complete orthogonal decomposition (rank-revealing QR), whose solution is the
///   minimum-norm one, i.e. the pseudo-inverse solution of the reference code.
/// - kDenseLu: partial-pivoting LU.
/// - kSparseLu: SuiteSparse UMFPACK.
/// - kSparseQr: SuiteSparse SPQR, the minimum 2-norm solution of the rows of A that are not
///   empty (SuiteSparseQR_min2norm), which is A's minimum-norm solution whenever those rows are
///   independent.
/// - kIterative: BiCGSTAB with an incomplete-LU (ILUT) preconditioner, for the largest systems;
///   features never sampled are pinned to 0 (reported), so it matches the others only when every
///   feature is sampled.
/// Every back-end falls back to the minimum-norm solution when A is rank deficient (rank below k
/// at `rank_tolerance`) or its own factorisation fails, and says so in the Summary, so all of
/// them return the same weights up to rounding (kIterative: up to its tolerance). Dense back-ends
/// on sparse features densify A (refused above kMaxDenseFeatures).
enum class LinearSolverType { kAuto, kDenseQr, kDenseLu, kSparseLu, kSparseQr, kIterative };
/// The names of LinearSolverType, in the order the command line and configs list them.
inline constexpr std::array<EnumName<LinearSolverType>, 6> kLinearSolverTypeNames = {{
    {LinearSolverType::kAuto, "auto"},
    {LinearSolverType::kDenseQr, "dense-qr"},
    {LinearSolverType::kDenseLu, "dense-lu"},
    {LinearSolverType::kSparseLu, "sparse-lu"},
    {LinearSolverType::kSparseQr, "sparse-qr"},
    {LinearSolverType::kIterative, "bicgstab"},
}};
/// "auto", "dense-qr", "dense-lu", "sparse-lu", "sparse-qr", "bicgstab".
std::string ToString(LinearSolverType type);
LinearSolverType LinearSolverTypeFromString(std::string_view text);

/// Largest k a dense back-end accepts (k^2 doubles = 2 GiB); beyond it only sparse ones run.
inline constexpr int kMaxDenseFeatures = 16384;
/// Largest k of the dense minimum-norm fallback of the sparse back-ends (a dense COD of A).
inline constexpr int kMaxDenseFallbackFeatures = 4000;
/// Largest nnz(A) for which kSparseLu estimates the condition number (it factors A^T as well).
inline constexpr std::int64_t kMaxConditionNonZeros = 1'000'000;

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

/// The terms of LSTD-Q that do not depend on the policy, in both forms: Phi^T Phi and Phi^T r.
/// LSPI computes them once per run instead of once per iteration. Dense features: Phi^T C Phi as
/// m x m blocks of p x p. Sparse features (`sparse`): Phi^T C Phi as one sparse k x k matrix
/// (`gram`) and Phi^T C as a sparse k x t matrix (`weighted`), so that each iteration's
/// Phi^T C Phi' is one sparse product.
struct LstdQFixedTerms {
  std::vector<Eigen::MatrixXd> blocks;
  bool sparse = false;
  Eigen::SparseMatrix<double> gram;
  Eigen::SparseMatrix<double> weighted;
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
/// Sparse features are assembled by AssembleSparseLstdQ and densified.
void AssembleLstdQ(const BlockFeatures& phi, const BlockFeatures& phi_next,
                   const Eigen::VectorXd& rewards, double gamma, LstdForm form, Eigen::MatrixXd* a,
                   Eigen::VectorXd* b, const Eigen::VectorXd* counts = nullptr,
                   const LstdQFixedTerms* fixed = nullptr);

/// AssembleLstdQ for sparse features (BlockFeatures::sparse, both phi and phi_next): A as a
/// sparse k x k matrix, A = Phi^T C (Phi - gamma Phi') (fixed point) or
/// (Phi - gamma Phi')^T C (Phi - gamma Phi') (Bellman residual), by sparse products of the
/// t x k feature matrices, C = diag(counts). Cost O(nnz products), memory O(nnz(A)).
void AssembleSparseLstdQ(const BlockFeatures& phi, const BlockFeatures& phi_next,
                         const Eigen::VectorXd& rewards, double gamma, LstdForm form,
                         Eigen::SparseMatrix<double>* a, Eigen::VectorXd* b,
                         const Eigen::VectorXd* counts = nullptr,
                         const LstdQFixedTerms* fixed = nullptr);

class LstdQ {
 public:
  /// The rules of ridge and rank_tolerance, read by Options::Validate, the config and the flags.
  static constexpr NumberRule kRidgeRule{0.0, 1e6};
  static constexpr NumberRule kRankToleranceRule{1e-300, 0.5, false, true};

  /// The memory of one solve with `num_features` features: dense, A and three k x k working
  /// copies (the factorization, the condition estimate's LU, the minimum-norm fallback), 32 k^2
  /// bytes, as measured (k = 5120: 899 MiB peak); sparse, about `nonzeros` entries of A and of
  /// its factors.
  static MemoryEstimate Memory(double num_features, bool sparse, double nonzeros = 0.0);

  struct Options {
    LinearSolverType solver = LinearSolverType::kAuto;
    /// Ridge lambda >= 0: solves (A + lambda I) w = b.
    double ridge = 0.0;
    LstdForm form = LstdForm::kFixedPoint;
    /// Relative threshold under which a pivot counts as zero for the rank, in (0, 1).
    double rank_tolerance = 1e-10;
    /// kAuto on sparse features: kIterative above this many features, >= 1.
    int iterative_features = 200000;
    /// kIterative: relative residual ||A w - b|| / ||b|| to reach, in (0, 1).
    double iterative_tolerance = 1e-12;
    /// kIterative: iteration cap, >= 1; when it is reached the minimum-norm fallback runs.
    int iterative_max_iterations = 2000;
    void Validate() const;
  };

  struct Summary {
    /// Numerical rank of the (ridged) A at rank_tolerance.
    int rank = 0;
    int num_features = 0;
    /// The back-end that produced the weights (kAuto resolved; the fallback, when used, is named
    /// in fallback_reason).
    LinearSolverType solver = LinearSolverType::kDenseQr;
    /// Stored non-zeros of A (k^2 for a dense A).
    std::int64_t nnz = 0;
    /// Features whose row of A is empty: never sampled (their Phi column is 0).
    int unsampled_features = 0;
    /// kIterative: iterations run and the relative residual reached.
    int solver_iterations = 0;
    double solver_residual = 0.0;
    /// Estimate of the condition number of A: the 1-norm estimate of a dense LU (k <= 4000);
    /// for kSparseLu the same estimate from UMFPACK's factors of A and A^T (nnz(A) up to
    /// kMaxConditionNonZeros);
    /// +infinity when A has empty rows; -1 when not estimated (larger dense systems, kSparseQr,
    /// kIterative).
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
  /// SolveSystem for a sparse A (kAuto picks among the sparse back-ends; a dense one densifies).
  /// \throws InvalidArgument for a dense back-end above kMaxDenseFeatures; NumericalError as
  ///   SolveSystem.
  Eigen::VectorXd SolveSparseSystem(const Eigen::SparseMatrix<double>& a, const Eigen::VectorXd& b,
                                    Summary* summary) const;
  /// AssembleLstdQ with options.form, then SolveSystem; for sparse features AssembleSparseLstdQ,
  /// then SolveSparseSystem.
  Eigen::VectorXd Solve(const BlockFeatures& phi, const BlockFeatures& phi_next,
                        const Eigen::VectorXd& rewards, double gamma, Summary* summary = nullptr,
                        const Eigen::VectorXd* counts = nullptr,
                        const LstdQFixedTerms* fixed = nullptr) const;

 private:
  Options options_;
};

}  // namespace ggk
