#include "ggk/solvers/lstdq.h"

#include <fmt/format.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SPQRSupport>
#include <Eigen/SparseCore>
#include <Eigen/UmfPackSupport>
#include <SuiteSparseQR.hpp>
#include <chrono>
#include <cmath>
#include <limits>

#include "ggk/core/error.h"
#include "ggk/core/stopwatch.h"

namespace ggk {
namespace {

// G[a * m + b] += sum over rows i with left.actions[i] = a and right.actions[i] = b of
// left.blocks.row(i)^T * right.blocks.row(i): one GEMM per (a, b) group.
void AddCrossBlocks(const BlockFeatures& left, const BlockFeatures& right, double scale,
                    std::vector<Eigen::MatrixXd>& blocks, const Eigen::VectorXd* counts) {
  const int m = left.num_actions;
  const auto p = left.blocks.cols();
  std::vector<std::vector<Eigen::Index>> groups(static_cast<std::size_t>(m) * m);
  for (Eigen::Index i = 0; i < left.blocks.rows(); ++i) {
    if (left.actions[i] == kNoAction || right.actions[i] == kNoAction) continue;
    groups[static_cast<std::size_t>(left.actions[i]) * m + right.actions[i]].push_back(i);
  }
  Eigen::MatrixXd l;
  Eigen::MatrixXd r;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto& rows = groups[g];
    if (rows.empty()) continue;
    l.resize(static_cast<Eigen::Index>(rows.size()), p);
    r.resize(static_cast<Eigen::Index>(rows.size()), p);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      l.row(static_cast<Eigen::Index>(k)) = left.blocks.row(rows[k]);
      if (counts != nullptr) l.row(static_cast<Eigen::Index>(k)) *= (*counts)[rows[k]];
      r.row(static_cast<Eigen::Index>(k)) = right.blocks.row(rows[k]);
    }
    blocks[g].noalias() += scale * (l.transpose() * r);
  }
}

// b[(a, j)] += scale * sum_i [actions_i = a] blocks(i, j) r_i.
void AddRewardBlocks(const BlockFeatures& features, const Eigen::VectorXd& rewards, double scale,
                     Eigen::VectorXd& b) {
  const int m = features.num_actions;
  for (Eigen::Index i = 0; i < features.blocks.rows(); ++i) {
    const ActionId a = features.actions[i];
    if (a == kNoAction || rewards[i] == 0.0) continue;
    for (Eigen::Index j = 0; j < features.blocks.cols(); ++j)
      b[a + j * m] += scale * rewards[i] * features.blocks(i, j);
  }
}

Eigen::VectorXd MinimumNorm(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, double tolerance,
                            int* rank) {
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod;
  cod.setThreshold(tolerance);
  cod.compute(a);
  *rank = static_cast<int>(cod.rank());
  return cod.solve(b);
}

using SparseMatrix = Eigen::SparseMatrix<double>;

// The t x k feature matrix of sparse block features, column-major for the products below.
SparseMatrix FeatureMatrix(const BlockFeatures& features) {
  return SparseMatrix(features.ToSparse());
}

// The rows of A with at least one stored non-zero.
std::vector<Eigen::Index> NonEmptyRows(const SparseMatrix& a) {
  std::vector<std::uint8_t> used(static_cast<std::size_t>(a.rows()), 0);
  for (Eigen::Index c = 0; c < a.outerSize(); ++c) {
    for (SparseMatrix::InnerIterator it(a, c); it; ++it) {
      if (it.value() != 0.0) used[static_cast<std::size_t>(it.row())] = 1;
    }
  }
  std::vector<Eigen::Index> rows;
  for (Eigen::Index r = 0; r < a.rows(); ++r) {
    if (used[static_cast<std::size_t>(r)] != 0) rows.push_back(r);
  }
  return rows;
}

// The rows `rows` of A, in order.
SparseMatrix SelectRows(const SparseMatrix& a, const std::vector<Eigen::Index>& rows) {
  std::vector<Eigen::Index> position(static_cast<std::size_t>(a.rows()), -1);
  for (std::size_t i = 0; i < rows.size(); ++i)
    position[static_cast<std::size_t>(rows[i])] = static_cast<Eigen::Index>(i);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(a.nonZeros()));
  for (Eigen::Index c = 0; c < a.outerSize(); ++c) {
    for (SparseMatrix::InnerIterator it(a, c); it; ++it) {
      const Eigen::Index r = position[static_cast<std::size_t>(it.row())];
      if (r >= 0) entries.emplace_back(static_cast<int>(r), static_cast<int>(c), it.value());
    }
  }
  SparseMatrix out(static_cast<Eigen::Index>(rows.size()), a.cols());
  out.setFromTriplets(entries.begin(), entries.end());
  return out;
}

// The principal submatrix A(rows, rows).
SparseMatrix Principal(const SparseMatrix& a, const std::vector<Eigen::Index>& rows) {
  return SparseMatrix(SelectRows(SparseMatrix(SelectRows(a, rows).transpose()), rows).transpose());
}

// The minimum 2-norm solution of the under- or exactly-determined a x = b
// (SuiteSparseQR_min2norm: a QR of a^T), with SPQR's rank estimate. `tolerance` is SPQR's
// absolute column-norm threshold.
Eigen::VectorXd SpqrMinimumNorm(const SparseMatrix& a, const Eigen::VectorXd& b, double tolerance,
                                int* rank) {
  Eigen::SparseMatrix<double, Eigen::ColMajor, SuiteSparse_long> m = a;
  m.makeCompressed();
  cholmod_common cc;
  cholmod_l_start(&cc);
  cholmod_sparse a_view = Eigen::viewAsCholmod(m);
  Eigen::VectorXd rhs = b;
  cholmod_dense b_view = Eigen::viewAsCholmod(rhs);
  cholmod_dense* x =
      SuiteSparseQR_min2norm<double>(SPQR_ORDERING_DEFAULT, tolerance, &a_view, &b_view, &cc);
  Eigen::VectorXd w;
  if (x != nullptr) {
    w = Eigen::Map<const Eigen::VectorXd>(static_cast<const double*>(x->x),
                                          static_cast<Eigen::Index>(x->nrow));
    cholmod_l_free_dense(&x, &cc);
  }
  *rank = static_cast<int>(cc.SPQR_istat[4]);
  const bool failed = x == nullptr && w.size() == 0;
  cholmod_l_finish(&cc);
  if (failed || w.size() != a.cols()) return Eigen::VectorXd();
  return w;
}

// A and A^T factored by UMFPACK, in the shape Eigen's condition estimator takes (solve and
// adjoint().solve()), so that the sparse LU reports the same Hager-Higham 1-norm estimate as the
// dense LU.
class UmfPackPair {
 public:
  using MatrixType = Eigen::MatrixXd;
  using Scalar = double;
  using RealScalar = double;
  UmfPackPair(const Eigen::UmfPackLU<SparseMatrix>& a, const Eigen::UmfPackLU<SparseMatrix>& at,
              bool transposed = false)
      : a_(&a), at_(&at), transposed_(transposed) {}
  Eigen::Index rows() const { return a_->rows(); }
  Eigen::Index cols() const { return a_->cols(); }
  Eigen::VectorXd solve(const Eigen::VectorXd& v) const {
    return transposed_ ? at_->solve(v) : a_->solve(v);
  }
  UmfPackPair adjoint() const { return UmfPackPair(*a_, *at_, !transposed_); }

 private:
  const Eigen::UmfPackLU<SparseMatrix>* a_;
  const Eigen::UmfPackLU<SparseMatrix>* at_;
  bool transposed_;
};

// ||A||_1: the largest column sum of |a_ij|.
double OneNorm(const SparseMatrix& a) {
  double largest = 0.0;
  for (Eigen::Index c = 0; c < a.outerSize(); ++c) {
    double sum = 0.0;
    for (SparseMatrix::InnerIterator it(a, c); it; ++it) sum += std::abs(it.value());
    largest = std::max(largest, sum);
  }
  return largest;
}

// SPQR's column-norm threshold for a relative `tolerance`: tolerance times A's largest column
// 1-norm (at least 1).
double SpqrThreshold(const SparseMatrix& a, double tolerance) {
  return tolerance * std::max(1.0, OneNorm(a));
}

}  // namespace

std::string ToString(LinearSolverType type) { return EnumToString(kLinearSolverTypeNames, type); }

LinearSolverType LinearSolverTypeFromString(std::string_view text) {
  return EnumFromString(kLinearSolverTypeNames, text, "linear solver");
}

std::string ToString(LstdForm form) { return EnumToString(kLstdFormNames, form); }

LstdForm LstdFormFromString(std::string_view text) {
  return EnumFromString(kLstdFormNames, text, "LSTD form");
}

void LstdQ::Options::Validate() const {
  kRidgeRule.Check(ridge, "LstdQ: ridge");
  kRankToleranceRule.Check(rank_tolerance, "LstdQ: rank_tolerance");
  if (iterative_features < 1) {
    throw InvalidArgument(
        fmt::format("LstdQ: iterative_features = {} must be >= 1", iterative_features));
  }
  if (!(iterative_tolerance > 0.0 && iterative_tolerance < 1.0)) {
    throw InvalidArgument(
        fmt::format("LstdQ: iterative_tolerance = {} must be in (0, 1)", iterative_tolerance));
  }
  if (iterative_max_iterations < 1) {
    throw InvalidArgument(
        fmt::format("LstdQ: iterative_max_iterations = {} must be >= 1", iterative_max_iterations));
  }
}

MemoryEstimate LstdQ::Memory(double num_features, bool sparse, double nonzeros) {
  if (sparse) return MemoryEstimate().Add("LSTD-Q's sparse system", nonzeros, 48);
  return MemoryEstimate().Add("LSTD-Q's A and its working copies", num_features * num_features,
                              4 * sizeof(double));
}

LstdQ::LstdQ(const Options& options) : options_(options) { options_.Validate(); }

LstdQFixedTerms PrepareLstdQ(const BlockFeatures& phi, const Eigen::VectorXd& rewards,
                             const Eigen::VectorXd* counts) {
  const int m = phi.num_actions;
  const auto p = phi.num_state_features();
  GGK_CHECK(phi.num_rows() == rewards.size());
  LstdQFixedTerms fixed;
  if (phi.sparse) {
    const SparseMatrix x = FeatureMatrix(phi);
    fixed.sparse = true;
    fixed.weighted = x.transpose();
    if (counts != nullptr) fixed.weighted = fixed.weighted * counts->asDiagonal();
    fixed.gram = fixed.weighted * x;
    fixed.b = x.transpose() * rewards;
    return fixed;
  }
  fixed.blocks.assign(static_cast<std::size_t>(m) * m, Eigen::MatrixXd::Zero(p, p));
  fixed.b.setZero(phi.num_features());
  AddCrossBlocks(phi, phi, 1.0, fixed.blocks, counts);
  AddRewardBlocks(phi, rewards, 1.0, fixed.b);
  return fixed;
}

void AssembleLstdQ(const BlockFeatures& phi, const BlockFeatures& phi_next,
                   const Eigen::VectorXd& rewards, double gamma, LstdForm form, Eigen::MatrixXd* a,
                   Eigen::VectorXd* b, const Eigen::VectorXd* counts,
                   const LstdQFixedTerms* fixed) {
  if (phi.sparse) {
    SparseMatrix sparse;
    AssembleSparseLstdQ(phi, phi_next, rewards, gamma, form, &sparse, b, counts, fixed);
    *a = Eigen::MatrixXd(sparse);
    return;
  }
  const int m = phi.num_actions;
  const auto p = phi.blocks.cols();
  const int k = phi.num_features();
  GGK_CHECK(!phi_next.sparse);
  GGK_CHECK(phi.blocks.rows() == phi_next.blocks.rows() && phi.blocks.rows() == rewards.size());
  GGK_CHECK(phi_next.num_actions == m && phi_next.blocks.cols() == p);
  // Both forms start from Phi^T Phi and Phi^T r, which do not depend on the policy.
  const LstdQFixedTerms local =
      fixed == nullptr ? PrepareLstdQ(phi, rewards, counts) : LstdQFixedTerms();
  const LstdQFixedTerms& start = fixed == nullptr ? local : *fixed;
  GGK_CHECK(start.blocks.size() == static_cast<std::size_t>(m) * m && start.b.size() == k);
  std::vector<Eigen::MatrixXd> blocks = start.blocks;
  *b = start.b;
  if (form == LstdForm::kFixedPoint) {
    AddCrossBlocks(phi, phi_next, -gamma, blocks, counts);
  } else {
    // (Phi - g Phi')^T (Phi - g Phi') = Phi^T Phi - g Phi^T Phi' - g Phi'^T Phi + g^2 Phi'^T Phi'.
    AddCrossBlocks(phi, phi_next, -gamma, blocks, counts);
    AddCrossBlocks(phi_next, phi, -gamma, blocks, counts);
    AddCrossBlocks(phi_next, phi_next, gamma * gamma, blocks, counts);
    AddRewardBlocks(phi_next, rewards, -gamma, *b);
  }
  a->setZero(k, k);
  for (int x = 0; x < m; ++x) {
    for (int y = 0; y < m; ++y) {
      const Eigen::MatrixXd& g = blocks[static_cast<std::size_t>(x) * m + y];
      for (Eigen::Index j = 0; j < p; ++j) {
        for (Eigen::Index l = 0; l < p; ++l) (*a)(x + j * m, y + l * m) = g(j, l);
      }
    }
  }
}

void AssembleSparseLstdQ(const BlockFeatures& phi, const BlockFeatures& phi_next,
                         const Eigen::VectorXd& rewards, double gamma, LstdForm form,
                         Eigen::SparseMatrix<double>* a, Eigen::VectorXd* b,
                         const Eigen::VectorXd* counts, const LstdQFixedTerms* fixed) {
  GGK_CHECK(phi.sparse && phi_next.sparse);
  GGK_CHECK(phi.num_rows() == phi_next.num_rows() && phi.num_rows() == rewards.size());
  GGK_CHECK(phi_next.num_actions == phi.num_actions &&
            phi_next.num_state_features() == phi.num_state_features());
  const SparseMatrix y = FeatureMatrix(phi_next);
  if (form == LstdForm::kFixedPoint) {
    const LstdQFixedTerms local =
        fixed == nullptr ? PrepareLstdQ(phi, rewards, counts) : LstdQFixedTerms();
    const LstdQFixedTerms& start = fixed == nullptr ? local : *fixed;
    GGK_CHECK(start.sparse && start.gram.rows() == phi.num_features());
    const SparseMatrix cross = start.weighted * y;
    *a = start.gram - gamma * cross;
    *b = start.b;
  } else {
    // (Phi - g Phi')^T C (Phi - g Phi'), b = (Phi - g Phi')^T r.
    const SparseMatrix d = FeatureMatrix(phi) - gamma * y;
    SparseMatrix dt = d.transpose();
    *b = dt * rewards;
    if (counts != nullptr) dt = dt * counts->asDiagonal();
    *a = dt * d;
  }
  a->makeCompressed();
}

namespace {

// Throws NumericalError naming the first non-finite weight.
void CheckFinite(const Eigen::VectorXd& w, const LstdQ::Summary& s) {
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    if (!std::isfinite(w[i])) {
      throw NumericalError(
          fmt::format("LstdQ: weight {} is {} after the {} solve (rank {}, condition {:.3g})", i,
                      w[i], ToString(s.solver), s.rank, s.condition_estimate));
    }
  }
}

}  // namespace

Eigen::VectorXd LstdQ::SolveSystem(const Eigen::MatrixXd& a_in, const Eigen::VectorXd& b,
                                   Summary* summary) const {
  const Stopwatch started;
  const auto k = static_cast<int>(a_in.rows());
  Summary local;
  Summary& s = summary != nullptr ? *summary : local;
  const LinearSolverType type =
      options_.solver == LinearSolverType::kAuto ? LinearSolverType::kDenseQr : options_.solver;
  Eigen::MatrixXd a = a_in;
  if (options_.ridge > 0.0) a.diagonal().array() += options_.ridge;
  Eigen::VectorXd w;
  if (type == LinearSolverType::kSparseLu || type == LinearSolverType::kSparseQr ||
      type == LinearSolverType::kIterative) {
    // The sparse back-ends on a dense A: one implementation, SolveSparseSystem's (the ridge is
    // already added, so it runs without one).
    LstdQ::Options sparse_options = options_;
    sparse_options.solver = type;
    sparse_options.ridge = 0.0;
    w = LstdQ(sparse_options).SolveSparseSystem(a.sparseView(0.0, 0.0), b, &s);
  } else {
    s = Summary();
    s.num_features = k;
    s.rank = k;
    s.solver = type;
    s.nnz = static_cast<std::int64_t>(k) * k;
    for (Eigen::Index r = 0; r < a.rows(); ++r)
      s.unsampled_features += a.row(r).isZero(0.0) ? 1 : 0;
    const double tolerance = options_.rank_tolerance;
    if (type == LinearSolverType::kDenseQr) {
      w = MinimumNorm(a, b, tolerance, &s.rank);
      if (s.rank < k) {
        s.fallback_used = true;
        s.fallback_reason = fmt::format("rank {} < {}: minimum-norm solution", s.rank, k);
      }
    } else {
      const Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
      if (lu.rcond() < tolerance) {
        s.fallback_used = true;
        s.fallback_reason = fmt::format(
            "LU reciprocal condition {:.2g} below the rank tolerance: minimum-norm solution",
            lu.rcond());
        w = MinimumNorm(a, b, tolerance, &s.rank);
      } else {
        w = lu.solve(b);
      }
    }
  }
  if (k <= kMaxDenseFallbackFeatures) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
    const double rcond = lu.rcond();
    s.condition_estimate = rcond > 0.0 ? 1.0 / rcond : std::numeric_limits<double>::infinity();
  } else {
    s.condition_estimate = -1.0;
  }
  s.solve_ms = started.ElapsedMs();
  CheckFinite(w, s);
  return w;
}

Eigen::VectorXd LstdQ::SolveSparseSystem(const Eigen::SparseMatrix<double>& a_in,
                                         const Eigen::VectorXd& b, Summary* summary) const {
  const Stopwatch started;
  const auto k = static_cast<int>(a_in.rows());
  GGK_CHECK(a_in.cols() == k && b.size() == k);
  Summary local;
  Summary& s = summary != nullptr ? *summary : local;
  LinearSolverType type = options_.solver;
  if (type == LinearSolverType::kDenseQr || type == LinearSolverType::kDenseLu) {
    if (k > kMaxDenseFeatures) {
      throw InvalidArgument(fmt::format(
          "LstdQ: the {} solver densifies A, {} x {} ({:.1f} GiB), above its limit of {} "
          "features: use auto, sparse-lu, sparse-qr or bicgstab",
          ToString(type), k, k, 8.0 * k * static_cast<double>(k) / (1 << 30), kMaxDenseFeatures));
    }
    return SolveSystem(Eigen::MatrixXd(a_in), b, &s);
  }
  SparseMatrix a = a_in;
  if (options_.ridge > 0.0) {
    SparseMatrix identity(k, k);
    identity.setIdentity();
    a += options_.ridge * identity;
  }
  a.makeCompressed();
  s = Summary();
  s.num_features = k;
  s.rank = k;
  s.nnz = static_cast<std::int64_t>(a.nonZeros());
  const std::vector<Eigen::Index> rows = NonEmptyRows(a);
  s.unsampled_features = k - static_cast<int>(rows.size());
  // Features never sampled whose column is empty too do not touch A w: their minimum-norm weight
  // is 0, and when every unsampled feature is such, the other rows and columns form a square
  // system whose solution is the minimum-norm one.
  const bool separable =
      s.unsampled_features > 0 && NonEmptyRows(SparseMatrix(a.transpose())) == rows;
  if (type == LinearSolverType::kAuto) {
    type = k > options_.iterative_features          ? LinearSolverType::kIterative
           : s.unsampled_features > 0 && !separable ? LinearSolverType::kSparseQr
                                                    : LinearSolverType::kSparseLu;
  }
  s.solver = type;
  const double tolerance = options_.rank_tolerance;
  Eigen::VectorXd w;
  // The minimum-norm solution: SPQR's of the non-empty rows, which is A's when they are
  // independent; otherwise a dense COD of A when k allows, else SPQR's basic solution (said so).
  const auto minimum_norm = [&](const std::string& why) {
    Eigen::VectorXd b_rows(static_cast<Eigen::Index>(rows.size()));
    for (std::size_t i = 0; i < rows.size(); ++i) b_rows[static_cast<Eigen::Index>(i)] = b[rows[i]];
    const SparseMatrix a_rows = SelectRows(a, rows);
    w = rows.empty() ? Eigen::VectorXd::Zero(k)
                     : SpqrMinimumNorm(a_rows, b_rows, SpqrThreshold(a_rows, tolerance), &s.rank);
    if (rows.empty()) s.rank = 0;
    std::string how = "SPQR minimum-norm solution";
    if (w.size() != k || s.rank < static_cast<int>(rows.size())) {
      if (k <= kMaxDenseFallbackFeatures) {
        w = MinimumNorm(Eigen::MatrixXd(a), b, tolerance, &s.rank);
        how = "minimum-norm solution (dense COD)";
      } else if (w.size() != k) {
        throw NumericalError(fmt::format(
            "LstdQ: SPQR failed on the {} x {} system and k = {} is too large for the dense "
            "minimum-norm solution",
            rows.size(), k, k));
      } else {
        how = fmt::format(
            "SPQR basic solution, not the minimum-norm one (rank {} < {} non-empty rows; k = {} "
            "is too large for a dense COD)",
            s.rank, rows.size(), k);
      }
    }
    if (!why.empty() || s.rank < k) {
      std::string cause = why;
      if (s.rank < k)
        cause = fmt::format("{}{}rank {} < {}", cause, cause.empty() ? "" : "; ", s.rank, k);
      s.fallback_used = true;
      s.fallback_reason = fmt::format("{}: {}", cause, how);
    }
  };
  const std::string unsampled =
      s.unsampled_features > 0
          ? fmt::format("{} features never sampled (empty rows of A)", s.unsampled_features)
          : std::string();
  switch (type) {
    case LinearSolverType::kSparseLu: {
      if (s.unsampled_features > 0 && !separable) {
        minimum_norm(unsampled);
        break;
      }
      // The square system: A itself, or its rows and columns of the sampled features.
      const SparseMatrix square = separable ? Principal(a, rows) : a;
      Eigen::VectorXd rhs(static_cast<Eigen::Index>(rows.size()));
      for (std::size_t i = 0; i < rows.size(); ++i) rhs[static_cast<Eigen::Index>(i)] = b[rows[i]];
      Eigen::UmfPackLU<SparseMatrix> lu;
      lu.compute(square);
      if (lu.info() != Eigen::Success) {
        minimum_norm("UMFPACK factorisation failed (singular)");
        break;
      }
      const Eigen::VectorXd x = lu.solve(rhs);
      // The 1-norm condition estimate needs A^T's factors too (UMFPACK solves with A only), which
      // doubles the cost: only up to kMaxConditionNonZeros, as the dense path stops at 4,000.
      double rcond = -1.0;
      s.condition_estimate = -1.0;
      if (square.nonZeros() <= kMaxConditionNonZeros) {
        const SparseMatrix at = square.transpose();
        Eigen::UmfPackLU<SparseMatrix> lu_t;
        lu_t.compute(at);
        rcond = 0.0;
        if (lu_t.info() == Eigen::Success) {
          rcond = Eigen::internal::rcond_estimate_helper(OneNorm(square), UmfPackPair(lu, lu_t));
        }
        s.condition_estimate = rcond > 0.0 ? 1.0 / rcond : std::numeric_limits<double>::infinity();
      }
      if (!x.allFinite() || (rcond >= 0.0 && !(rcond >= tolerance))) {
        minimum_norm(
            fmt::format("UMFPACK reciprocal condition {:.2g} below the rank tolerance", rcond));
        break;
      }
      w = Eigen::VectorXd::Zero(k);
      for (std::size_t i = 0; i < rows.size(); ++i) w[rows[i]] = x[static_cast<Eigen::Index>(i)];
      if (separable) {
        s.rank = static_cast<int>(rows.size());
        s.fallback_used = true;
        s.fallback_reason = fmt::format(
            "{} (their columns too): rank {} < {}: their minimum-norm weights are 0, UMFPACK "
            "solves the other {}",
            unsampled, s.rank, k, rows.size());
      }
      break;
    }
    case LinearSolverType::kSparseQr:
      s.condition_estimate = -1.0;
      minimum_norm(unsampled);
      break;
    case LinearSolverType::kIterative: {
      s.condition_estimate = -1.0;
      // Features never sampled are pinned to 0 (an identity row), which keeps the system square.
      SparseMatrix pinned = a;
      Eigen::VectorXd rhs = b;
      if (s.unsampled_features > 0) {
        std::vector<std::uint8_t> used(static_cast<std::size_t>(k), 0);
        for (Eigen::Index r : rows) used[static_cast<std::size_t>(r)] = 1;
        SparseMatrix ones(k, k);
        std::vector<Eigen::Triplet<double>> diagonal;
        for (int r = 0; r < k; ++r) {
          if (used[static_cast<std::size_t>(r)] == 0) {
            diagonal.emplace_back(r, r, 1.0);
            rhs[r] = 0.0;
          }
        }
        ones.setFromTriplets(diagonal.begin(), diagonal.end());
        pinned += ones;
      }
      Eigen::BiCGSTAB<SparseMatrix, Eigen::IncompleteLUT<double>> bicgstab;
      bicgstab.setTolerance(options_.iterative_tolerance);
      bicgstab.setMaxIterations(options_.iterative_max_iterations);
      bicgstab.compute(pinned);
      if (bicgstab.info() != Eigen::Success) {
        minimum_norm("the incomplete-LU preconditioner failed");
        break;
      }
      w = bicgstab.solve(rhs);
      s.solver_iterations = static_cast<int>(bicgstab.iterations());
      s.solver_residual = bicgstab.error();
      if (bicgstab.info() != Eigen::Success || !w.allFinite()) {
        minimum_norm(fmt::format("BiCGSTAB stopped at relative residual {:.2g} after {} iterations",
                                 s.solver_residual, s.solver_iterations));
        break;
      }
      s.rank = static_cast<int>(rows.size());
      if (s.unsampled_features > 0) {
        s.fallback_used = true;
        s.fallback_reason = unsampled +
                            ": their weights pinned to 0 (bicgstab; not the "
                            "minimum-norm solution)";
      }
      break;
    }
    case LinearSolverType::kAuto:
    case LinearSolverType::kDenseQr:
    case LinearSolverType::kDenseLu:
      GGK_CHECK(false);
  }
  if (s.unsampled_features > 0) s.condition_estimate = std::numeric_limits<double>::infinity();
  s.solve_ms = started.ElapsedMs();
  CheckFinite(w, s);
  return w;
}

Eigen::VectorXd LstdQ::Solve(const BlockFeatures& phi, const BlockFeatures& phi_next,
                             const Eigen::VectorXd& rewards, double gamma, Summary* summary,
                             const Eigen::VectorXd* counts, const LstdQFixedTerms* fixed) const {
  const Stopwatch started;
  Summary local;
  Summary& s = summary != nullptr ? *summary : local;
  Eigen::VectorXd b;
  Eigen::VectorXd w;
  if (phi.sparse) {
    SparseMatrix a;
    AssembleSparseLstdQ(phi, phi_next, rewards, gamma, options_.form, &a, &b, counts, fixed);
    const double assemble_ms = started.ElapsedMs();
    w = SolveSparseSystem(a, b, &s);
    s.assemble_ms = assemble_ms;
    return w;
  }
  Eigen::MatrixXd a;
  AssembleLstdQ(phi, phi_next, rewards, gamma, options_.form, &a, &b, counts, fixed);
  const double assemble_ms = started.ElapsedMs();
  w = SolveSystem(a, b, &s);
  s.assemble_ms = assemble_ms;
  return w;
}

}  // namespace ggk
