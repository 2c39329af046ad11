#include "ggk/solvers/width_tuner.h"

#include <ceres/ceres.h>
#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>
#include <utility>

#include "ggk/core/error.h"
#include "ggk/core/random.h"
#include "ggk/solvers/lstdq.h"

namespace ggk {
namespace {

// Samples merged by (fold, s, a, s', absorbing): counts, reward sums, the rows of each fold, and
// the constant part of the squared TD error that the rows cannot see (the spread of rewards
// inside a row). With one fold (no cross-validation) the only fold both trains and scores.
struct Rows {
  std::vector<StateId> s, s_next;
  std::vector<ActionId> a;
  std::vector<bool> absorbing;
  std::vector<double> count, reward_sum;
  std::vector<std::vector<Eigen::Index>> held_out;  // rows of each fold
  std::vector<std::vector<Eigen::Index>> train;     // rows of the other folds
  std::vector<double> fold_samples;                 // samples of each fold
  double reward_spread = 0.0;
  double reward_square_mean = 0.0;  // mean r^2 over the samples
  double num_samples = 0.0;
};

Rows Compress(const SampleSet& samples, int folds, std::uint64_t seed) {
  const std::size_t t = samples.size();
  const std::vector<int> fold_of = folds > 1 ? AssignFolds(t, folds, seed) : std::vector<int>(t, 0);
  Rows rows;
  std::vector<int> row_fold;
  std::map<std::tuple<int, StateId, ActionId, StateId, bool>, std::size_t> index;
  std::vector<double> reward_squares;
  for (std::size_t i = 0; i < t; ++i) {
    const Sample& x = samples[i];
    const auto [it, inserted] =
        index.emplace(std::make_tuple(fold_of[i], x.s, x.a, x.s_next, x.absorbing), rows.s.size());
    if (inserted) {
      row_fold.push_back(fold_of[i]);
      rows.s.push_back(x.s);
      rows.a.push_back(x.a);
      rows.s_next.push_back(x.s_next);
      rows.absorbing.push_back(x.absorbing);
      rows.count.push_back(0.0);
      rows.reward_sum.push_back(0.0);
      reward_squares.push_back(0.0);
    }
    rows.count[it->second] += 1.0;
    rows.reward_sum[it->second] += x.r;
    reward_squares[it->second] += x.r * x.r;
  }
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
        const double value = std::exp(-dist2 / (2.0 * s2));  // exp(-inf) = 0 for unreachable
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
  LstdQ(LstdQ::Options()).Assemble(phi, next, sums, f.gamma, a, b, &counts);
}

std::pair<int, int> KernelsOf(int q, bool per_kernel, int p) {
  return per_kernel ? std::make_pair(q, q + 1) : std::make_pair(0, p);
}

// The LSTD-Q solution of (A + ridge I) w = b and, when asked, d w / d theta for every parameter
// (columns of dw) from the rows `train` that A and b were assembled from.
struct Solution {
  Eigen::VectorXd w;
  Eigen::MatrixXd dw;  // k x parameters
};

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

// The objective for one problem, with the samples merged and split into folds once.
class Objective {
 public:
  Objective(const WidthTuner::Options& options, const WidthTuner::Problem& problem)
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

  int num_params() const { return options_.per_kernel ? p_ : 1; }
  int num_residuals() const { return num_data_residuals() + (shrinks() ? p_ : 0); }
  // What the residuals cannot see: the reward spread within merged rows (kCvTd only).
  double constant() const {
    return options_.objective == WidthObjective::kCvTd ? rows_.reward_spread / rows_.num_samples
                                                       : 0.0;
  }

  void Residuals(const std::vector<ActionId>& policy, const Eigen::VectorXd& log_sigmas,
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
      const Solution sol = Solve(a_all - a[k], b_all - b[k], f, rows_, rows_.train[k],
                                 options_.ridge, options_.per_kernel, derivative);
      if (options_.objective == WidthObjective::kCvTd) {
        CvTd(f, rows_.held_out[k], sol, residuals, jacobian);
      } else {
        Mspbe(f, k, sol, residuals, jacobian);
      }
    }
  }

 private:
  int num_data_residuals() const {
    return options_.objective == WidthObjective::kOracleMse ? static_cast<int>(scored_.size())
                                                            : static_cast<int>(rows_.s.size());
  }
  bool shrinks() const { return options_.per_kernel && options_.shrinkage > 0.0; }

  // sqrt(shrinkage mean(r^2)) (theta_j - mean theta), after the data residuals.
  void Shrinkage(const Eigen::VectorXd& theta, Eigen::VectorXd* residuals,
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
  void CvTd(const RowFeatures& f, const std::vector<Eigen::Index>& fold, const Solution& sol,
            Eigen::VectorXd* residuals, Eigen::MatrixXd* jacobian) const {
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
  void Mspbe(const RowFeatures& f, std::size_t k, const Solution& sol, Eigen::VectorXd* residuals,
             Eigen::MatrixXd* jacobian) const {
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
  void Oracle(const Blocks& blocks, const Solution& sol, Eigen::VectorXd* residuals,
              Eigen::MatrixXd* jacobian) const {
    const Domain& domain = *problem_.domain;
    const double scale = 1.0 / std::sqrt(static_cast<double>(scored_.size()));
    Eigen::VectorXd block, dblock, best_block, best_dblock;
    for (std::size_t i = 0; i < scored_.size(); ++i) {
      const StateId s = scored_[i];
      ActionId best = kNoAction;
      double best_q = -std::numeric_limits<double>::infinity();
      for (ActionId a = 0; a < m_; ++a) {
        if (!domain.IsAllowed(s, a)) continue;
        blocks.Of(s, a, block, dblock);
        double q = 0.0;
        for (int j = 0; j < p_; ++j) q += block[j] * sol.w[a + j * m_];
        if (q > best_q + kDefaultTieTolerance || best == kNoAction) {
          best = a;
          best_q = q;
          best_block = block;
          best_dblock = dblock;
        }
      }
      const double v_hat = best == kNoAction ? 0.0 : best_q;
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

  const WidthTuner::Options& options_;
  const WidthTuner::Problem& problem_;
  int p_ = 0;
  int m_ = 0;
  Rows rows_;
  std::vector<StateId> scored_;
};

// Ceres asks for residuals alone at a trial step and then, once the step is accepted, for
// residuals and Jacobian at the same point: each point is computed once, with its Jacobian, and
// kept for the repeat.
class TunerCost final : public ceres::CostFunction {
 public:
  TunerCost(const Objective& objective, const std::vector<ActionId>& policy, int* evaluations)
      : objective_(objective), policy_(policy), evaluations_(evaluations) {
    set_num_residuals(objective.num_residuals());
    mutable_parameter_block_sizes()->push_back(objective.num_params());
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const int params = objective_.num_params();
    const Eigen::VectorXd theta = Eigen::Map<const Eigen::VectorXd>(parameters[0], params);
    if (theta_.size() != params || theta != theta_) {
      objective_.Residuals(policy_, theta, &r_, &jac_);
      theta_ = theta;
      ++*evaluations_;
    }
    if (!r_.allFinite() || !jac_.allFinite()) return false;
    Eigen::Map<Eigen::VectorXd>(residuals, r_.size()) = r_;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          jacobians[0], r_.size(), params) = jac_;
    }
    return true;
  }

 private:
  const Objective& objective_;
  const std::vector<ActionId>& policy_;
  int* evaluations_;
  mutable Eigen::VectorXd theta_, r_;
  mutable Eigen::MatrixXd jac_;
};

}  // namespace

std::string ToString(WidthObjective objective) {
  switch (objective) {
    case WidthObjective::kCvTd:
      return "cv-td";
    case WidthObjective::kMspbe:
      return "mspbe";
    case WidthObjective::kOracleMse:
      return "oracle-mse";
  }
  return "unknown";
}

WidthObjective WidthObjectiveFromString(std::string_view text) {
  if (text == "cv-td") return WidthObjective::kCvTd;
  if (text == "mspbe") return WidthObjective::kMspbe;
  if (text == "oracle-mse") return WidthObjective::kOracleMse;
  throw InvalidArgument(
      fmt::format("width objective '{}' is unknown: use cv-td, mspbe or oracle-mse", text));
}

std::vector<int> AssignFolds(std::size_t num_samples, int folds, std::uint64_t seed) {
  if (folds < 1) throw InvalidArgument(fmt::format("AssignFolds: folds = {} must be >= 1", folds));
  std::vector<std::size_t> order(num_samples);
  for (std::size_t i = 0; i < num_samples; ++i) order[i] = i;
  Rng rng = Rng::ForStream(seed, 0, StreamPurpose::kGeneral);
  rng.Shuffle(std::span<std::size_t>(order));
  std::vector<int> fold_of(num_samples, 0);
  for (std::size_t r = 0; r < num_samples; ++r)
    fold_of[order[r]] = static_cast<int>(r % static_cast<std::size_t>(folds));
  return fold_of;
}

void WidthTuner::Options::Validate() const {
  if (!(min_sigma > 0.0 && min_sigma < max_sigma && std::isfinite(max_sigma))) {
    throw InvalidArgument(
        fmt::format("WidthTuner: need 0 < min_sigma ({}) < max_sigma ({})", min_sigma, max_sigma));
  }
  if (starts.empty()) throw InvalidArgument("WidthTuner: starts must hold at least one width");
  for (double s : starts) {
    if (!(s >= min_sigma && s <= max_sigma)) {
      throw InvalidArgument(
          fmt::format("WidthTuner: start {} is outside [{}, {}]", s, min_sigma, max_sigma));
    }
  }
  if (folds < 2) throw InvalidArgument(fmt::format("WidthTuner: folds = {} must be >= 2", folds));
  if (!(ridge >= 0.0) || !std::isfinite(ridge))
    throw InvalidArgument(fmt::format("WidthTuner: ridge = {} must be finite and >= 0", ridge));
  if (!(projection_ridge > 0.0) || !std::isfinite(projection_ridge)) {
    throw InvalidArgument(
        fmt::format("WidthTuner: projection_ridge = {} must be finite and > 0", projection_ridge));
  }
  if (!(shrinkage >= 0.0) || !std::isfinite(shrinkage))
    throw InvalidArgument(
        fmt::format("WidthTuner: shrinkage = {} must be finite and >= 0", shrinkage));
  if (shrinkage > 0.0 && !per_kernel) {
    throw InvalidArgument(fmt::format(
        "WidthTuner: shrinkage = {} acts on per-kernel widths only: set per_kernel", shrinkage));
  }
  if (max_iterations < 1)
    throw InvalidArgument(
        fmt::format("WidthTuner: max_iterations = {} must be >= 1", max_iterations));
  for (const auto& [name, value] : {std::pair{"function_tolerance", function_tolerance},
                                    std::pair{"parameter_tolerance", parameter_tolerance}}) {
    if (!(value > 0.0 && value < 1.0))
      throw InvalidArgument(fmt::format("WidthTuner: {} = {} must be in (0, 1)", name, value));
  }
}

WidthTuner::WidthTuner(const Options& options) : options_(options) { options_.Validate(); }

void WidthTuner::Residuals(const Problem& problem, const std::vector<ActionId>& policy,
                           const Eigen::VectorXd& log_sigmas, Eigen::VectorXd* residuals,
                           Eigen::MatrixXd* jacobian) const {
  Objective(options_, problem).Residuals(policy, log_sigmas, residuals, jacobian);
}

double WidthTuner::Evaluate(const Problem& problem, const std::vector<ActionId>& policy,
                            const Eigen::VectorXd& log_sigmas, Eigen::VectorXd* gradient) const {
  const Objective objective(options_, problem);
  Eigen::VectorXd r;
  Eigen::MatrixXd jac;
  objective.Residuals(policy, log_sigmas, &r, gradient != nullptr ? &jac : nullptr);
  if (!r.allFinite() || (gradient != nullptr && !jac.allFinite())) {
    throw NumericalError(
        "WidthTuner: the objective is not finite at these widths (is LSTD-Q's A singular? "
        "set a ridge > 0)");
  }
  if (gradient != nullptr) *gradient = 2.0 * jac.transpose() * r;
  return r.squaredNorm() + objective.constant();
}

std::vector<double> WidthTuner::Tune(const Problem& problem, const std::vector<ActionId>& policy,
                                     Summary* summary, std::span<const double> warm_start) const {
  const auto started = std::chrono::steady_clock::now();
  const Objective objective(options_, problem);
  const int params = objective.num_params();
  std::vector<Eigen::VectorXd> starts;
  if (!warm_start.empty()) {
    if (warm_start.size() != 1 && static_cast<int>(warm_start.size()) != params) {
      throw InvalidArgument(fmt::format("WidthTuner: a warm start of {} widths, expected 1 or {}",
                                        warm_start.size(), params));
    }
    Eigen::VectorXd theta(params);
    for (int q = 0; q < params; ++q) {
      const double sigma = warm_start[warm_start.size() == 1 ? 0 : static_cast<std::size_t>(q)];
      if (!(sigma >= options_.min_sigma && sigma <= options_.max_sigma)) {
        throw InvalidArgument(fmt::format("WidthTuner: warm-start width {} is outside [{}, {}]",
                                          sigma, options_.min_sigma, options_.max_sigma));
      }
      theta[q] = std::log(sigma);
    }
    starts.push_back(theta);
  } else {
    for (double start : options_.starts)
      starts.push_back(Eigen::VectorXd::Constant(params, std::log(start)));
  }
  Summary local;
  Summary& s = summary != nullptr ? *summary : local;
  s = Summary();
  if (options_.screen_starts && starts.size() > 1) {
    Eigen::VectorXd r;
    double best = std::numeric_limits<double>::infinity();
    Eigen::VectorXd chosen = starts[0];
    for (const Eigen::VectorXd& theta : starts) {
      objective.Residuals(policy, theta, &r, nullptr);
      ++s.evaluations;
      if (r.allFinite() && r.squaredNorm() < best) {
        best = r.squaredNorm();
        chosen = theta;
      }
    }
    starts = {chosen};
  }
  double best_cost = std::numeric_limits<double>::infinity();
  std::string failure;
  for (Eigen::VectorXd theta : starts) {
    ceres::Problem ceres_problem;
    ceres_problem.AddResidualBlock(new TunerCost(objective, policy, &s.evaluations), nullptr,
                                   theta.data());
    for (int q = 0; q < params; ++q) {
      ceres_problem.SetParameterLowerBound(theta.data(), q, std::log(options_.min_sigma));
      ceres_problem.SetParameterUpperBound(theta.data(), q, std::log(options_.max_sigma));
    }
    ceres::Solver::Options solver;
    solver.linear_solver_type = ceres::DENSE_QR;
    solver.max_num_iterations = options_.max_iterations;
    solver.function_tolerance = options_.function_tolerance;
    solver.parameter_tolerance = options_.parameter_tolerance;
    solver.logging_type = ceres::SILENT;
    solver.num_threads = 1;
    ceres::Solver::Summary report;
    ceres::Solve(solver, &ceres_problem, &report);
    if (!report.IsSolutionUsable()) {  // a start where the objective is not finite
      failure = report.BriefReport();
      continue;
    }
    // Ceres' cost is half the squared residual norm.
    const double after = 2.0 * report.final_cost + objective.constant();
    if (after < best_cost) {
      best_cost = after;
      s.objective_before = 2.0 * report.initial_cost + objective.constant();
      s.objective_after = after;
      s.ceres_report = report.BriefReport();
      s.sigmas.assign(static_cast<std::size_t>(params), 0.0);
      // exp(log(max)) can round a hair above the bound: clamp to the declared interval.
      for (int q = 0; q < params; ++q) {
        s.sigmas[static_cast<std::size_t>(q)] =
            std::clamp(std::exp(theta[q]), options_.min_sigma, options_.max_sigma);
      }
    }
  }
  if (s.sigmas.empty()) {
    throw NumericalError(
        fmt::format("WidthTuner: the objective is not finite from any start: {}", failure));
  }
  s.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  return s.sigmas;
}

}  // namespace ggk
