#include "width_objective.h"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>
#include <utility>

#include "ggk/bases/gaussian_kernel_basis.h"
#include "ggk/core/error.h"
#include "ggk/core/merged_transitions.h"
#include "ggk/solvers/greedy_policy.h"
#include "ggk/solvers/lstdq.h"

namespace ggk::width_tuning {

namespace {

Rows Compress(const SampleSet& samples, int folds, std::uint64_t seed) {
  const std::size_t t = samples.size();
  const std::vector<int> fold_of = folds > 1 ? AssignFolds(t, folds, seed) : std::vector<int>(t, 0);
  Rows rows;
  static_cast<MergedTransitions&>(rows) = MergedTransitions::Of(samples, fold_of);
  const std::vector<int>& row_fold = rows.group;
  const std::vector<double>& reward_squares = rows.reward_square_sum;
  rows.held_out.resize(static_cast<std::size_t>(folds));
  rows.train.resize(static_cast<std::size_t>(folds));
  rows.fold_samples.assign(static_cast<std::size_t>(folds), 0.0);
  for (std::size_t u = 0; u < rows.s.size(); ++u) {
    rows.reward_spread +=
        reward_squares[u] - rows.reward_sum[u] * rows.reward_sum[u] / rows.count[u];
    rows.reward_square_mean += reward_squares[u] / static_cast<double>(t);
    const auto v = static_cast<Eigen::Index>(u);
    const auto fold = static_cast<std::size_t>(row_fold[u]);
    rows.held_out[fold].push_back(v);
    rows.fold_samples[fold] += rows.count[u];
    for (std::size_t k = 0; k < rows.train.size(); ++k) {
      if (k != fold || folds == 1) rows.train[k].push_back(v);
    }
  }
  rows.num_samples = static_cast<double>(t);
  return rows;
}

}  // namespace

// Feature blocks of (s, a) and their derivatives d block_j / d log sigma_j at the current widths.
class Blocks {
 public:
  Blocks(const WidthTuner::Problem& problem, const Eigen::VectorXd& sigmas) : problem_(problem) {
    const Eigen::MatrixXd& d = *problem.distances;
    k_.resize(d.rows(), d.cols());
    dk_.resize(d.rows(), d.cols());
    for (Eigen::Index j = 0; j < d.cols(); ++j) {
      const double s2 = sigmas[j] * sigmas[j];
      for (Eigen::Index s = 0; s < d.rows(); ++s) {
        const double dist2 = d(s, j) * d(s, j);
        const double value = GaussianKernel(d(s, j), sigmas[j]);  // 0 for unreachable
        k_(s, j) = value;
        dk_(s, j) = value == 0.0 ? 0.0 : value * dist2 / s2;
      }
    }
  }
  int p() const { return static_cast<int>(k_.cols()); }
  // block and dblock (p each) of (s, a).
  void Of(StateId s, ActionId a, Eigen::VectorXd& block, Eigen::VectorXd& dblock) const {
    if (problem_.extension == ActionExtension::kShift && problem_.model->is_sampled(s, a)) {
      block.setZero(p());
      dblock.setZero(p());
      for (const auto& next : problem_.model->successors(s, a)) {
        block += next.probability * k_.row(next.next).transpose();
        dblock += next.probability * dk_.row(next.next).transpose();
      }
      return;
    }
    block = k_.row(s).transpose();
    dblock = dk_.row(s).transpose();
  }

 private:
  const WidthTuner::Problem& problem_;
  Eigen::MatrixXd k_;
  Eigen::MatrixXd dk_;
};

// Row features: x (block of a), y (block of a' or zero), their derivatives, and the products
// with a weight vector in the copy/shift layout (feature a + j m for kernel j).
struct RowFeatures {
  Eigen::MatrixXd x, gx, y, gy;  // rows x p
  std::vector<ActionId> a, a_next;
  int m = 0;
  double gamma = 0.0;

  int p() const { return static_cast<int>(x.cols()); }
  // phi_v^T u.
  double PhiDot(Eigen::Index v, Eigen::Ref<const Eigen::VectorXd> u) const {
    double out = 0.0;
    for (int j = 0; j < p(); ++j) out += x(v, j) * u[a[v] + j * m];
    return out;
  }
  // (d phi_v / d theta)^T u for the parameter moving kernels [j0, j1).
  double DPhiDot(Eigen::Index v, Eigen::Ref<const Eigen::VectorXd> u, int j0, int j1) const {
    double out = 0.0;
    for (int j = j0; j < j1; ++j) out += gx(v, j) * u[a[v] + j * m];
    return out;
  }
  // z_v^T w with z_v = phi(s, a) - gamma phi(s', a').
  double ZDot(Eigen::Index v, Eigen::Ref<const Eigen::VectorXd> w) const {
    double out = PhiDot(v, w);
    if (a_next[v] == kNoAction) return out;
    for (int j = 0; j < p(); ++j) out -= gamma * y(v, j) * w[a_next[v] + j * m];
    return out;
  }
  // (d z_v / d theta)^T w for kernels [j0, j1).
  double DZDot(Eigen::Index v, Eigen::Ref<const Eigen::VectorXd> w, int j0, int j1) const {
    double out = DPhiDot(v, w, j0, j1);
    if (a_next[v] == kNoAction) return out;
    for (int j = j0; j < j1; ++j) out -= gamma * gy(v, j) * w[a_next[v] + j * m];
    return out;
  }
};

namespace {

RowFeatures Features(const Rows& rows, const Blocks& blocks, const std::vector<ActionId>& policy,
                     int m, double gamma) {
  const auto t = static_cast<Eigen::Index>(rows.s.size());
  RowFeatures f;
  f.m = m;
  f.gamma = gamma;
  f.x.resize(t, blocks.p());
  f.gx.resize(t, blocks.p());
  f.y.setZero(t, blocks.p());
  f.gy.setZero(t, blocks.p());
  f.a = rows.a;
  f.a_next.assign(static_cast<std::size_t>(t), kNoAction);
  Eigen::VectorXd b, db;
  for (Eigen::Index v = 0; v < t; ++v) {
    blocks.Of(rows.s[v], rows.a[v], b, db);
    f.x.row(v) = b.transpose();
    f.gx.row(v) = db.transpose();
    const ActionId next = rows.absorbing[v] ? kNoAction : policy[rows.s_next[v]];
    f.a_next[v] = next;
    if (next == kNoAction) continue;
    blocks.Of(rows.s_next[v], next, b, db);
    f.y.row(v) = b.transpose();
    f.gy.row(v) = db.transpose();
  }
  return f;
}

// A = sum_v c_v phi_v z_v^T and b = sum_v phi_v (sum of rewards) over `use`, by the blocked
// assembly of LstdQ; with `gram`, A = sum_v c_v phi_v phi_v^T instead.
void Assemble(const RowFeatures& f, const Rows& rows, const std::vector<Eigen::Index>& use,
              bool gram, Eigen::MatrixXd* a, Eigen::VectorXd* b) {
  const auto n = static_cast<Eigen::Index>(use.size());
  BlockFeatures phi, next;
  phi.num_actions = next.num_actions = f.m;
  phi.blocks.resize(n, f.p());
  next.blocks.resize(n, f.p());
  Eigen::VectorXd sums(n), counts(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index v = use[static_cast<std::size_t>(i)];
    phi.blocks.row(i) = f.x.row(v);
    next.blocks.row(i) = f.y.row(v);
    phi.actions.push_back(f.a[v]);
    next.actions.push_back(gram ? kNoAction : f.a_next[v]);
    sums[i] = rows.reward_sum[v];
    counts[i] = rows.count[v];
  }
  AssembleLstdQ(phi, next, sums, f.gamma, LstdForm::kFixedPoint, a, b, &counts);
}

std::pair<int, int> KernelsOf(int q, bool per_kernel, int p) {
  return per_kernel ? std::make_pair(q, q + 1) : std::make_pair(0, p);
}

}  // namespace

// The LSTD-Q solution of (A + ridge I) w = b and, when asked, d w / d theta for every parameter
// (columns of dw) from the rows `train` that A and b were assembled from.
struct Solution {
  Eigen::VectorXd w;
  Eigen::MatrixXd dw;  // k x parameters
};

namespace {

Solution Solve(Eigen::MatrixXd a, const Eigen::VectorXd& b, const RowFeatures& f, const Rows& rows,
               const std::vector<Eigen::Index>& train, double ridge, bool per_kernel,
               bool derivative) {
  const int p = f.p();
  const int params = per_kernel ? p : 1;
  a.diagonal().array() += ridge;
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
  Solution out;
  out.w = lu.solve(b);
  if (!derivative) return out;
  // rhs = d b - d A w = sum_v c_v [d phi_v (rbar_v - z_v^T w) - phi_v (d z_v^T w)].
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(a.rows(), params);
  for (const Eigen::Index v : train) {
    const ActionId av = f.a[v];
    const double c = rows.count[v];
    const double td = rows.reward_sum[v] / c - f.ZDot(v, out.w);
    for (int q = 0; q < params; ++q) {
      const auto [j0, j1] = KernelsOf(q, per_kernel, p);
      const double dzw = f.DZDot(v, out.w, j0, j1);
      for (int j = j0; j < j1; ++j) rhs(av + j * f.m, q) += c * f.gx(v, j) * td;
      for (int j = 0; j < p; ++j) rhs(av + j * f.m, q) -= c * f.x(v, j) * dzw;
    }
  }
  out.dw = lu.solve(rhs);
  return out;
}

}  // namespace

Objective::Objective(const WidthTuner::Options& options, const WidthTuner::Problem& problem)
    : options_(options), problem_(problem) {
  if (problem.distances == nullptr || problem.samples == nullptr || problem.domain == nullptr) {
    throw InvalidArgument("WidthTuner: the problem needs distances, samples and a domain");
  }
  if (problem.extension == ActionExtension::kShift && problem.model == nullptr) {
    throw InvalidArgument("WidthTuner: the shift extension needs the estimated model");
  }
  if (problem.samples->empty()) throw InvalidArgument("WidthTuner: no samples");
  p_ = static_cast<int>(problem.distances->cols());
  m_ = problem.domain->num_actions();
  if (p_ < 1 || problem.distances->rows() != problem.domain->num_states()) {
    throw InvalidArgument(fmt::format(
        "WidthTuner: the distance table is {} x {}, expected {} states x at least one center",
        problem.distances->rows(), problem.distances->cols(), problem.domain->num_states()));
  }
  const bool oracle = options.objective == WidthObjective::kOracleMse;
  if (oracle) {
    if (problem.exact == nullptr)
      throw InvalidArgument("WidthTuner: oracle-mse needs the exact solution");
    const Domain& domain = *problem.domain;
    const bool every_state = domain.goal_convention() == GoalConvention::kContinuing;
    for (StateId s = 0; s < domain.num_states(); ++s) {
      if (every_state || !domain.IsGoal(s)) scored_.push_back(s);
    }
  }
  rows_ = Compress(*problem.samples, oracle ? 1 : options.folds, options.seed);
}

void Objective::Residuals(const std::vector<ActionId>& policy, const Eigen::VectorXd& log_sigmas,
                          Eigen::VectorXd* residuals, Eigen::MatrixXd* jacobian) const {
  if (log_sigmas.size() != num_params()) {
    throw InvalidArgument(fmt::format("WidthTuner: {} log-widths given, {} expected",
                                      log_sigmas.size(), num_params()));
  }
  if (static_cast<int>(policy.size()) != problem_.domain->num_states()) {
    throw InvalidArgument(fmt::format("WidthTuner: the policy has {} states, the domain {}",
                                      policy.size(), problem_.domain->num_states()));
  }
  Eigen::VectorXd sigmas(p_);
  for (int j = 0; j < p_; ++j) sigmas[j] = std::exp(log_sigmas[options_.per_kernel ? j : 0]);
  const Blocks blocks(problem_, sigmas);
  const RowFeatures f = Features(rows_, blocks, policy, m_, problem_.gamma);
  residuals->setZero(num_residuals());
  if (jacobian != nullptr) jacobian->setZero(num_residuals(), num_params());

  // Each fold's system once; a fold's training system is the total less its own.
  const std::size_t folds = rows_.held_out.size();
  std::vector<Eigen::MatrixXd> a(folds);
  std::vector<Eigen::VectorXd> b(folds);
  for (std::size_t k = 0; k < folds; ++k)
    Assemble(f, rows_, rows_.held_out[k], false, &a[k], &b[k]);
  Eigen::MatrixXd a_all = a[0];
  Eigen::VectorXd b_all = b[0];
  for (std::size_t k = 1; k < folds; ++k) {
    a_all += a[k];
    b_all += b[k];
  }
  const bool derivative = jacobian != nullptr;
  if (shrinks()) Shrinkage(log_sigmas, residuals, jacobian);
  if (options_.objective == WidthObjective::kOracleMse) {
    const Solution sol = Solve(a_all, b_all, f, rows_, rows_.train[0], options_.ridge,
                               options_.per_kernel, derivative);
    Oracle(blocks, sol, residuals, jacobian);
    return;
  }
  for (std::size_t k = 0; k < folds; ++k) {
    const Solution sol = Solve(a_all - a[k], b_all - b[k], f, rows_, rows_.train[k], options_.ridge,
                               options_.per_kernel, derivative);
    if (options_.objective == WidthObjective::kCvTd) {
      CvTd(f, rows_.held_out[k], sol, residuals, jacobian);
    } else {
      Mspbe(f, k, sol, residuals, jacobian);
    }
  }
}

// sqrt(shrinkage mean(r^2)) (theta_j - mean theta), after the data residuals.
void Objective::Shrinkage(const Eigen::VectorXd& theta, Eigen::VectorXd* residuals,
                          Eigen::MatrixXd* jacobian) const {
  const double scale = std::sqrt(options_.shrinkage * rows_.reward_square_mean);
  const double mean = theta.mean();
  const int base = num_data_residuals();
  for (int j = 0; j < p_; ++j) {
    (*residuals)[base + j] = scale * (theta[j] - mean);
    if (jacobian == nullptr) continue;
    for (int q = 0; q < p_; ++q)
      (*jacobian)(base + j, q) = scale * ((j == q ? 1.0 : 0.0) - 1.0 / p_);
  }
}

// sqrt(c_v / t) (rbar_v - z_v^T w): squared, the held-out TD errors of the row's samples less
// their spread around the row's mean.
void Objective::CvTd(const RowFeatures& f, const std::vector<Eigen::Index>& fold,
                     const Solution& sol, Eigen::VectorXd* residuals,
                     Eigen::MatrixXd* jacobian) const {
  for (const Eigen::Index v : fold) {
    const double root_c = std::sqrt(rows_.count[v] / rows_.num_samples);
    (*residuals)[v] = root_c * (rows_.reward_sum[v] / rows_.count[v] - f.ZDot(v, sol.w));
    if (jacobian == nullptr) continue;
    for (int q = 0; q < num_params(); ++q) {
      const auto [j0, j1] = KernelsOf(q, options_.per_kernel, p_);
      (*jacobian)(v, q) = -root_c * (f.DZDot(v, sol.w, j0, j1) + f.ZDot(v, sol.dw.col(q)));
    }
  }
}

// sqrt(c_v / t) phi_v^T u with u = G^-1 e, G = sum c phi phi^T + t_k lambda I and
// e = sum c phi delta over the fold: the fold's TD errors projected onto the features.
void Objective::Mspbe(const RowFeatures& f, std::size_t k, const Solution& sol,
                      Eigen::VectorXd* residuals, Eigen::MatrixXd* jacobian) const {
  const std::vector<Eigen::Index>& fold = rows_.held_out[k];
  if (fold.empty()) return;
  Eigen::MatrixXd gram;
  Eigen::VectorXd unused;
  Assemble(f, rows_, fold, true, &gram, &unused);
  gram.diagonal().array() += rows_.fold_samples[k] * options_.projection_ridge;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(gram);
  Eigen::VectorXd delta(static_cast<Eigen::Index>(fold.size()));
  Eigen::VectorXd e = Eigen::VectorXd::Zero(gram.rows());
  for (std::size_t i = 0; i < fold.size(); ++i) {
    const Eigen::Index v = fold[i];
    const double c = rows_.count[v];
    delta[static_cast<Eigen::Index>(i)] = rows_.reward_sum[v] / c - f.ZDot(v, sol.w);
    for (int j = 0; j < p_; ++j)
      e[f.a[v] + j * m_] += c * f.x(v, j) * delta[static_cast<Eigen::Index>(i)];
  }
  const Eigen::VectorXd u = ldlt.solve(e);
  for (const Eigen::Index v : fold) {
    (*residuals)[v] = std::sqrt(rows_.count[v] / rows_.num_samples) * f.PhiDot(v, u);
  }
  if (jacobian == nullptr) return;
  // d u = G^-1 (d e - d G u), d e - d G u = sum c [d phi (delta - phi^T u) + phi (d delta -
  // d phi^T u)], d delta = -(d z^T w + z^T d w).
  const int params = num_params();
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(gram.rows(), params);
  for (std::size_t i = 0; i < fold.size(); ++i) {
    const Eigen::Index v = fold[i];
    const double c = rows_.count[v];
    const double fitted = f.PhiDot(v, u);
    for (int q = 0; q < params; ++q) {
      const auto [j0, j1] = KernelsOf(q, options_.per_kernel, p_);
      const double d_delta = -(f.DZDot(v, sol.w, j0, j1) + f.ZDot(v, sol.dw.col(q)));
      const double inner = d_delta - f.DPhiDot(v, u, j0, j1);
      const double outer = delta[static_cast<Eigen::Index>(i)] - fitted;
      for (int j = j0; j < j1; ++j) g(f.a[v] + j * m_, q) += c * f.gx(v, j) * outer;
      for (int j = 0; j < p_; ++j) g(f.a[v] + j * m_, q) += c * f.x(v, j) * inner;
    }
  }
  const Eigen::MatrixXd du = ldlt.solve(g);
  for (const Eigen::Index v : fold) {
    const double root_c = std::sqrt(rows_.count[v] / rows_.num_samples);
    for (int q = 0; q < params; ++q) {
      const auto [j0, j1] = KernelsOf(q, options_.per_kernel, p_);
      (*jacobian)(v, q) = root_c * (f.DPhiDot(v, u, j0, j1) + f.PhiDot(v, du.col(q)));
    }
  }
}

// (V-hat(s) - V*(s)) / sqrt(|scored|), V-hat at the greedy action of the current weights.
void Objective::Oracle(const Blocks& blocks, const Solution& sol, Eigen::VectorXd* residuals,
                       Eigen::MatrixXd* jacobian) const {
  const Domain& domain = *problem_.domain;
  const double scale = 1.0 / std::sqrt(static_cast<double>(scored_.size()));
  Eigen::VectorXd block, dblock, best_block, best_dblock;
  std::vector<double> q_hat(static_cast<std::size_t>(m_));
  for (std::size_t i = 0; i < scored_.size(); ++i) {
    const StateId s = scored_[i];
    const auto allowed = [&](ActionId a) { return domain.IsAllowed(s, a); };
    for (ActionId a = 0; a < m_; ++a) {
      if (!allowed(a)) continue;
      blocks.Of(s, a, block, dblock);
      double q = 0.0;
      for (int j = 0; j < p_; ++j) q += block[j] * sol.w[a + j * m_];
      q_hat[static_cast<std::size_t>(a)] = q;
    }
    // LSPI's greedy rule, so the oracle scores the policy LSPI would act with.
    const ActionId best =
        GreedyAction(m_, allowed, [&](ActionId a) { return q_hat[static_cast<std::size_t>(a)]; });
    if (best != kNoAction) blocks.Of(s, best, best_block, best_dblock);
    const double v_hat = best == kNoAction ? 0.0 : q_hat[static_cast<std::size_t>(best)];
    const auto row = static_cast<Eigen::Index>(i);
    (*residuals)[row] = scale * (v_hat - problem_.exact->v[s]);
    if (jacobian == nullptr || best == kNoAction) continue;
    for (int q = 0; q < num_params(); ++q) {
      const auto [j0, j1] = KernelsOf(q, options_.per_kernel, p_);
      double d = 0.0;
      for (int j = j0; j < j1; ++j) d += best_dblock[j] * sol.w[best + j * m_];
      for (int j = 0; j < p_; ++j) d += best_block[j] * sol.dw(best + j * m_, q);
      (*jacobian)(row, q) = scale * d;
    }
  }
}

}  // namespace ggk::width_tuning
