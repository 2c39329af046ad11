#include "ggk/solvers/width_tuner.h"

#include <ceres/ceres.h>
#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "ggk/core/error.h"
#include "ggk/core/random.h"
#include "ggk/solvers/lstdq.h"

namespace ggk {
namespace {

// Samples merged by (fold, s, a, s', absorbing): counts, reward sums, and the constant part of the
// squared TD error that the rows cannot see (the spread of rewards inside a row).
struct Rows {
  std::vector<int> fold;
  std::vector<StateId> s, s_next;
  std::vector<ActionId> a;
  std::vector<bool> absorbing;
  std::vector<double> count, reward_sum;
  double reward_spread = 0.0;
  double num_samples = 0.0;
};

Rows Compress(const SampleSet& samples, int folds, std::uint64_t seed) {
  const std::size_t t = samples.size();
  std::vector<int> fold_of(t, 0);
  if (folds > 1) {
    std::vector<std::size_t> order(t);
    for (std::size_t i = 0; i < t; ++i) order[i] = i;
    Rng rng = Rng::ForStream(seed, 0, StreamPurpose::kGeneral);
    rng.Shuffle(std::span<std::size_t>(order));
    for (std::size_t r = 0; r < t; ++r)
      fold_of[order[r]] = static_cast<int>(r % static_cast<std::size_t>(folds));
  }
  Rows rows;
  std::map<std::tuple<int, StateId, ActionId, StateId, bool>, std::size_t> index;
  std::vector<double> reward_squares;
  for (std::size_t i = 0; i < t; ++i) {
    const Sample& x = samples[i];
    const auto [it, inserted] =
        index.emplace(std::make_tuple(fold_of[i], x.s, x.a, x.s_next, x.absorbing), rows.s.size());
    if (inserted) {
      rows.fold.push_back(fold_of[i]);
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
  for (std::size_t u = 0; u < rows.s.size(); ++u) {
    rows.reward_spread +=
        reward_squares[u] - rows.reward_sum[u] * rows.reward_sum[u] / rows.count[u];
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

// Row features: x (block of a), y (block of a' or zero), and their derivatives.
struct RowFeatures {
  Eigen::MatrixXd x, gx, y, gy;  // t x p
  std::vector<ActionId> a, a_next;
};

RowFeatures Features(const Rows& rows, const Blocks& blocks, const std::vector<ActionId>& policy) {
  const auto t = static_cast<Eigen::Index>(rows.s.size());
  RowFeatures f;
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

// The LSTD-Q solution on the rows selected by `use` and the directional derivatives of w for
// every parameter (columns of dw).
struct Solution {
  Eigen::VectorXd w;
  Eigen::MatrixXd dw;  // k x parameters
};

Solution Solve(const RowFeatures& f, const Rows& rows, const std::vector<char>& use, int m,
               double gamma, double ridge, bool per_kernel) {
  const int p = static_cast<int>(f.x.cols());
  const int k = m * p;
  const int params = per_kernel ? p : 1;
  // A and b by the blocked assembly of LstdQ (rows with counts).
  std::vector<Eigen::Index> selected;
  for (Eigen::Index v = 0; v < f.x.rows(); ++v) {
    if (use[v]) selected.push_back(v);
  }
  BlockFeatures phi, next;
  phi.num_actions = next.num_actions = m;
  phi.blocks.resize(static_cast<Eigen::Index>(selected.size()), p);
  next.blocks.resize(static_cast<Eigen::Index>(selected.size()), p);
  Eigen::VectorXd sums(static_cast<Eigen::Index>(selected.size()));
  Eigen::VectorXd counts(static_cast<Eigen::Index>(selected.size()));
  for (std::size_t i = 0; i < selected.size(); ++i) {
    const Eigen::Index v = selected[i];
    phi.blocks.row(static_cast<Eigen::Index>(i)) = f.x.row(v);
    next.blocks.row(static_cast<Eigen::Index>(i)) = f.y.row(v);
    phi.actions.push_back(f.a[v]);
    next.actions.push_back(f.a_next[v]);
    sums[static_cast<Eigen::Index>(i)] = rows.reward_sum[v];
    counts[static_cast<Eigen::Index>(i)] = rows.count[v];
  }
  Eigen::MatrixXd a;
  Eigen::VectorXd b;
  LstdQ(LstdQ::Options()).Assemble(phi, next, sums, gamma, &a, &b, &counts);
  a.diagonal().array() += ridge;
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
  Solution out;
  out.w = lu.solve(b);
  // d(A w) and d b per parameter, from the rows' derivative blocks: O(rows x p) each.
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(k, params);
  for (const Eigen::Index v : selected) {
    const ActionId av = f.a[v];
    const ActionId an = f.a_next[v];
    const double c = rows.count[v];
    double zw = 0.0;  // z_v^T w
    for (int j = 0; j < p; ++j) {
      zw += f.x(v, j) * out.w[av + j * m];
      if (an != kNoAction) zw -= gamma * f.y(v, j) * out.w[an + j * m];
    }
    const double r_mean = rows.reward_sum[v] / c;
    for (int q = 0; q < params; ++q) {
      const int j0 = per_kernel ? q : 0;
      const int j1 = per_kernel ? q + 1 : p;
      double dzw = 0.0;  // dz_v^T w
      for (int j = j0; j < j1; ++j) {
        dzw += f.gx(v, j) * out.w[av + j * m];
        if (an != kNoAction) dzw -= gamma * f.gy(v, j) * out.w[an + j * m];
      }
      // rhs = d b - d A w = sum c [ d phi (r - z^T w) - phi (dz^T w) ].
      for (int j = j0; j < j1; ++j) rhs(av + j * m, q) += c * f.gx(v, j) * (r_mean - zw);
      for (int j = 0; j < p; ++j) rhs(av + j * m, q) -= c * f.x(v, j) * dzw;
    }
  }
  out.dw = lu.solve(rhs);
  return out;
}

}  // namespace

std::string ToString(WidthObjective objective) {
  return objective == WidthObjective::kCvTd ? "cv-td" : "oracle-mse";
}

WidthObjective WidthObjectiveFromString(std::string_view text) {
  if (text == "cv-td") return WidthObjective::kCvTd;
  if (text == "oracle-mse") return WidthObjective::kOracleMse;
  throw InvalidArgument(
      fmt::format("width objective '{}' is unknown: use cv-td or oracle-mse", text));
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
  if (!(ridge >= 0.0))
    throw InvalidArgument(fmt::format("WidthTuner: ridge = {} must be >= 0", ridge));
  if (max_iterations < 1)
    throw InvalidArgument(
        fmt::format("WidthTuner: max_iterations = {} must be >= 1", max_iterations));
}

WidthTuner::WidthTuner(const Options& options) : options_(options) { options_.Validate(); }

void WidthTuner::Residuals(const Problem& problem, const std::vector<ActionId>& policy,
                           const Eigen::VectorXd& log_sigmas, Eigen::VectorXd* residuals,
                           Eigen::MatrixXd* jacobian) const {
  GGK_CHECK(problem.distances != nullptr && problem.samples != nullptr &&
            problem.domain != nullptr);
  const int p = static_cast<int>(problem.distances->cols());
  const int m = problem.domain->num_actions();
  const bool per_kernel = options_.per_kernel;
  const int params = per_kernel ? p : 1;
  if (log_sigmas.size() != params) {
    throw InvalidArgument(
        fmt::format("WidthTuner: {} log-widths given, {} expected", log_sigmas.size(), params));
  }
  if (problem.extension == ActionExtension::kShift && problem.model == nullptr) {
    throw InvalidArgument("WidthTuner: the shift extension needs the estimated model");
  }
  Eigen::VectorXd sigmas(p);
  for (int j = 0; j < p; ++j) sigmas[j] = std::exp(log_sigmas[per_kernel ? j : 0]);
  const Blocks blocks(problem, sigmas);
  const bool cv = options_.objective == WidthObjective::kCvTd;
  const Rows rows = Compress(*problem.samples, cv ? options_.folds : 1, options_.seed);
  const RowFeatures f = Features(rows, blocks, policy);
  const auto t = static_cast<Eigen::Index>(rows.s.size());

  if (cv) {
    residuals->setZero(t);
    if (jacobian != nullptr) jacobian->setZero(t, params);
    const double scale = 1.0 / std::sqrt(rows.num_samples);
    for (int fold = 0; fold < options_.folds; ++fold) {
      std::vector<char> train(static_cast<std::size_t>(t));
      for (Eigen::Index v = 0; v < t; ++v) train[v] = rows.fold[v] != fold;
      const Solution sol = Solve(f, rows, train, m, problem.gamma, options_.ridge, per_kernel);
      for (Eigen::Index v = 0; v < t; ++v) {
        if (train[v]) continue;
        const ActionId av = f.a[v];
        const ActionId an = f.a_next[v];
        const double root_c = std::sqrt(rows.count[v]);
        double zw = 0.0;
        for (int j = 0; j < p; ++j) {
          zw += f.x(v, j) * sol.w[av + j * m];
          if (an != kNoAction) zw -= problem.gamma * f.y(v, j) * sol.w[an + j * m];
        }
        (*residuals)[v] = scale * root_c * (rows.reward_sum[v] / rows.count[v] - zw);
        if (jacobian == nullptr) continue;
        for (int q = 0; q < params; ++q) {
          const int j0 = per_kernel ? q : 0;
          const int j1 = per_kernel ? q + 1 : p;
          double d = 0.0;  // dz^T w + z^T dw
          for (int j = j0; j < j1; ++j) {
            d += f.gx(v, j) * sol.w[av + j * m];
            if (an != kNoAction) d -= problem.gamma * f.gy(v, j) * sol.w[an + j * m];
          }
          for (int j = 0; j < p; ++j) {
            d += f.x(v, j) * sol.dw(av + j * m, q);
            if (an != kNoAction) d -= problem.gamma * f.y(v, j) * sol.dw(an + j * m, q);
          }
          (*jacobian)(v, q) = -scale * root_c * d;
        }
      }
    }
    return;
  }

  // Oracle MSE: weights from all samples, V-hat at the greedy action of the current weights.
  GGK_CHECK(problem.exact != nullptr);
  const Domain& domain = *problem.domain;
  const std::vector<char> all(static_cast<std::size_t>(t), 1);
  const Solution sol = Solve(f, rows, all, m, problem.gamma, options_.ridge, per_kernel);
  const bool every_state = domain.goal_convention() == GoalConvention::kContinuing;
  std::vector<StateId> scored;
  for (StateId s = 0; s < domain.num_states(); ++s) {
    if (every_state || !domain.IsGoal(s)) scored.push_back(s);
  }
  const double scale = 1.0 / std::sqrt(static_cast<double>(scored.size()));
  residuals->setZero(static_cast<Eigen::Index>(scored.size()));
  if (jacobian != nullptr) jacobian->setZero(static_cast<Eigen::Index>(scored.size()), params);
  Eigen::VectorXd block, dblock;
  for (std::size_t i = 0; i < scored.size(); ++i) {
    const StateId s = scored[i];
    ActionId best = kNoAction;
    double best_q = -std::numeric_limits<double>::infinity();
    Eigen::VectorXd best_block, best_dblock;
    for (ActionId a = 0; a < m; ++a) {
      if (!domain.IsAllowed(s, a)) continue;
      blocks.Of(s, a, block, dblock);
      double q = 0.0;
      for (int j = 0; j < p; ++j) q += block[j] * sol.w[a + j * m];
      if (q > best_q + kDefaultTieTolerance || best == kNoAction) {
        best = a;
        best_q = q;
        best_block = block;
        best_dblock = dblock;
      }
    }
    const double v_hat = best == kNoAction ? 0.0 : best_q;
    (*residuals)[static_cast<Eigen::Index>(i)] = scale * (v_hat - problem.exact->v[s]);
    if (jacobian == nullptr || best == kNoAction) continue;
    for (int q = 0; q < params; ++q) {
      const int j0 = per_kernel ? q : 0;
      const int j1 = per_kernel ? q + 1 : p;
      double d = 0.0;
      for (int j = j0; j < j1; ++j) d += best_dblock[j] * sol.w[best + j * m];
      for (int j = 0; j < p; ++j) d += best_block[j] * sol.dw(best + j * m, q);
      (*jacobian)(static_cast<Eigen::Index>(i), q) = scale * d;
    }
  }
}

double WidthTuner::Evaluate(const Problem& problem, const std::vector<ActionId>& policy,
                            const Eigen::VectorXd& log_sigmas, Eigen::VectorXd* gradient) const {
  Eigen::VectorXd r;
  Eigen::MatrixXd jac;
  Residuals(problem, policy, log_sigmas, &r, gradient != nullptr ? &jac : nullptr);
  if (gradient != nullptr) *gradient = 2.0 * jac.transpose() * r;
  double spread = 0.0;
  if (options_.objective == WidthObjective::kCvTd) {
    const Rows rows = Compress(*problem.samples, options_.folds, options_.seed);
    spread = rows.reward_spread / rows.num_samples;
  }
  return r.squaredNorm() + spread;
}

namespace {

class TunerCost final : public ceres::CostFunction {
 public:
  TunerCost(const WidthTuner& tuner, const WidthTuner::Problem& problem,
            const std::vector<ActionId>& policy, int params, int residuals, int* evaluations)
      : tuner_(tuner),
        problem_(problem),
        policy_(policy),
        params_(params),
        evaluations_(evaluations) {
    set_num_residuals(residuals);
    mutable_parameter_block_sizes()->push_back(params);
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::VectorXd theta = Eigen::Map<const Eigen::VectorXd>(parameters[0], params_);
    Eigen::VectorXd r;
    Eigen::MatrixXd jac;
    const bool want = jacobians != nullptr && jacobians[0] != nullptr;
    tuner_.Residuals(problem_, policy_, theta, &r, want ? &jac : nullptr);
    ++*evaluations_;
    if (r.size() != num_residuals() || !r.allFinite()) return false;
    Eigen::Map<Eigen::VectorXd>(residuals, r.size()) = r;
    if (want) {
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          jacobians[0], r.size(), params_) = jac;
    }
    return true;
  }

 private:
  const WidthTuner& tuner_;
  const WidthTuner::Problem& problem_;
  const std::vector<ActionId>& policy_;
  int params_;
  int* evaluations_;
};

}  // namespace

std::vector<double> WidthTuner::Tune(const Problem& problem, const std::vector<ActionId>& policy,
                                     Summary* summary) const {
  const auto started = std::chrono::steady_clock::now();
  const int p = static_cast<int>(problem.distances->cols());
  const int params = options_.per_kernel ? p : 1;
  Summary local;
  Summary& s = summary != nullptr ? *summary : local;
  s = Summary();
  double best_cost = std::numeric_limits<double>::infinity();
  for (double start : options_.starts) {
    Eigen::VectorXd theta = Eigen::VectorXd::Constant(params, std::log(start));
    Eigen::VectorXd r;
    Residuals(problem, policy, theta, &r, nullptr);
    ceres::Problem ceres_problem;
    auto* cost =
        new TunerCost(*this, problem, policy, params, static_cast<int>(r.size()), &s.evaluations);
    ceres_problem.AddResidualBlock(cost, nullptr, theta.data());
    for (int q = 0; q < params; ++q) {
      ceres_problem.SetParameterLowerBound(theta.data(), q, std::log(options_.min_sigma));
      ceres_problem.SetParameterUpperBound(theta.data(), q, std::log(options_.max_sigma));
    }
    ceres::Solver::Options solver;
    solver.linear_solver_type = ceres::DENSE_QR;
    solver.max_num_iterations = options_.max_iterations;
    solver.logging_type = ceres::SILENT;
    solver.num_threads = 1;
    ceres::Solver::Summary report;
    ceres::Solve(solver, &ceres_problem, &report);
    const double before =
        Evaluate(problem, policy, Eigen::VectorXd::Constant(params, std::log(start)));
    const double after = Evaluate(problem, policy, theta);
    if (after < best_cost) {
      best_cost = after;
      s.objective_before = before;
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
  s.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  return s.sigmas;
}

}  // namespace ggk
