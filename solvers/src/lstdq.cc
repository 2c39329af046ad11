#include "ggk/solvers/lstdq.h"

#include <fmt/format.h>

#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SPQRSupport>
#include <Eigen/SparseCore>
#include <Eigen/UmfPackSupport>
#include <chrono>
#include <cmath>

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
  if (!(ridge >= 0.0) || !std::isfinite(ridge)) {
    throw InvalidArgument(fmt::format("LstdQ: ridge = {} must be finite and >= 0", ridge));
  }
  if (!(rank_tolerance > 0.0 && rank_tolerance < 1.0)) {
    throw InvalidArgument(
        fmt::format("LstdQ: rank_tolerance = {} must be in (0, 1)", rank_tolerance));
  }
}

LstdQ::LstdQ(const Options& options) : options_(options) { options_.Validate(); }

LstdQFixedTerms PrepareLstdQ(const BlockFeatures& phi, const Eigen::VectorXd& rewards,
                             const Eigen::VectorXd* counts) {
  const int m = phi.num_actions;
  const auto p = phi.blocks.cols();
  GGK_CHECK(phi.blocks.rows() == rewards.size());
  LstdQFixedTerms fixed;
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
  const int m = phi.num_actions;
  const auto p = phi.blocks.cols();
  const int k = phi.num_features();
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

Eigen::VectorXd LstdQ::SolveSystem(const Eigen::MatrixXd& a_in, const Eigen::VectorXd& b,
                                   Summary* summary) const {
  const Stopwatch started;
  const auto k = static_cast<int>(a_in.rows());
  Eigen::MatrixXd a = a_in;
  if (options_.ridge > 0.0) a.diagonal().array() += options_.ridge;
  Summary local;
  Summary& s = summary != nullptr ? *summary : local;
  s.num_features = k;
  s.fallback_used = false;
  s.fallback_reason.clear();
  s.rank = k;
  Eigen::VectorXd w;
  const double tolerance = options_.rank_tolerance;
  const auto fallback = [&](const std::string& reason) {
    s.fallback_used = true;
    s.fallback_reason = reason;
    w = MinimumNorm(a, b, tolerance, &s.rank);
  };
  switch (options_.solver) {
    case LinearSolverType::kDenseQr: {
      w = MinimumNorm(a, b, tolerance, &s.rank);
      if (s.rank < k) {
        s.fallback_used = true;
        s.fallback_reason = fmt::format("rank {} < {}: minimum-norm solution", s.rank, k);
      }
      break;
    }
    case LinearSolverType::kDenseLu: {
      const Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
      if (lu.rcond() < tolerance) {
        fallback(fmt::format(
            "LU reciprocal condition {:.2g} below the rank tolerance: minimum-norm solution",
            lu.rcond()));
      } else {
        w = lu.solve(b);
      }
      break;
    }
    case LinearSolverType::kSparseLu: {
      const Eigen::SparseMatrix<double> sparse = a.sparseView(0.0, 0.0);
      Eigen::UmfPackLU<Eigen::SparseMatrix<double>> lu;
      lu.compute(sparse);
      if (lu.info() != Eigen::Success) {
        fallback("UMFPACK factorisation failed (singular): minimum-norm solution");
        break;
      }
      w = lu.solve(b);
      const Eigen::PartialPivLU<Eigen::MatrixXd> check(a);
      if (!w.allFinite() || check.rcond() < tolerance)
        fallback("A is numerically singular: minimum-norm solution");
      break;
    }
    case LinearSolverType::kSparseQr: {
      Eigen::SparseMatrix<double> sparse = a.sparseView(0.0, 0.0);
      sparse.makeCompressed();
      Eigen::SPQR<Eigen::SparseMatrix<double>> qr;
      qr.setPivotThreshold(tolerance * std::max(1.0, a.cwiseAbs().colwise().sum().maxCoeff()));
      qr.compute(sparse);
      if (qr.info() != Eigen::Success) {
        fallback("SPQR factorisation failed: minimum-norm solution");
        break;
      }
      s.rank = static_cast<int>(qr.rank());
      if (s.rank < k) {
        fallback(fmt::format("SPQR rank {} < {}: minimum-norm solution", s.rank, k));
      } else {
        w = qr.solve(b);
      }
      break;
    }
  }
  if (k <= 4000) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
    const double rcond = lu.rcond();
    s.condition_estimate = rcond > 0.0 ? 1.0 / rcond : std::numeric_limits<double>::infinity();
  } else {
    s.condition_estimate = -1.0;
  }
  s.solve_ms = started.ElapsedMs();
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    if (!std::isfinite(w[i])) {
      throw NumericalError(
          fmt::format("LstdQ: weight {} is {} after the {} solve (rank {}, condition {:.3g})", i,
                      w[i], ToString(options_.solver), s.rank, s.condition_estimate));
    }
  }
  return w;
}

Eigen::VectorXd LstdQ::Solve(const BlockFeatures& phi, const BlockFeatures& phi_next,
                             const Eigen::VectorXd& rewards, double gamma, Summary* summary,
                             const Eigen::VectorXd* counts, const LstdQFixedTerms* fixed) const {
  const Stopwatch started;
  Eigen::MatrixXd a;
  Eigen::VectorXd b;
  AssembleLstdQ(phi, phi_next, rewards, gamma, options_.form, &a, &b, counts, fixed);
  const double assemble_ms = started.ElapsedMs();
  Summary local;
  Summary& s = summary != nullptr ? *summary : local;
  Eigen::VectorXd w = SolveSystem(a, b, &s);
  s.assemble_ms = assemble_ms;
  return w;
}

}  // namespace ggk
