#include "ggk/solvers/continuous_lspi.h"

#include <fmt/format.h>

#include <type_traits>

#include "ggk/core/error.h"
#include "ggk/solvers/greedy_policy.h"
#include "lspi_iterations.h"

namespace ggk {

ContinuousLspi::ContinuousLspi(const Lspi::Options& options) : options_(options) {
  options_.Validate();
}

namespace {

// Q-hat = F W^T for dense or sparse features F.
template <typename Features>
Eigen::MatrixXd QValuesOf(const Features& features, const Eigen::VectorXd& weights,
                          int num_actions) {
  const auto p = features.cols();
  if (weights.size() != p * num_actions) {
    throw InvalidArgument(fmt::format("QValues: {} weights for {} features x {} actions",
                                      weights.size(), p, num_actions));
  }
  // W(j, a) = w[a + j m]: the weights as an m x p column-major map, transposed.
  const Eigen::Map<const Eigen::MatrixXd> w(weights.data(), num_actions, p);
  return features * w.transpose();
}

}  // namespace

Eigen::MatrixXd ContinuousLspi::QValues(const Eigen::MatrixXd& features,
                                        const Eigen::VectorXd& weights, int num_actions) {
  return QValuesOf(features, weights, num_actions);
}

Eigen::MatrixXd ContinuousLspi::QValues(const SparseBasisValues& features,
                                        const Eigen::VectorXd& weights, int num_actions) {
  return QValuesOf(features, weights, num_actions);
}

std::vector<ActionId> ContinuousLspi::Greedy(const Eigen::MatrixXd& q, double tie_tolerance) {
  std::vector<ActionId> policy(static_cast<std::size_t>(q.rows()));
  const auto m = static_cast<int>(q.cols());
  for (Eigen::Index i = 0; i < q.rows(); ++i) {
    policy[static_cast<std::size_t>(i)] = GreedyAction(
        m, [](ActionId) { return true; }, [&](ActionId a) { return q(i, a); }, tie_tolerance);
  }
  return policy;
}

ContinuousLspi::Result ContinuousLspi::Run(const Eigen::MatrixXd& features,
                                           const Eigen::MatrixXd& next_features,
                                           const ContinuousSampleSet& samples, double gamma,
                                           Lspi::Summary* summary) const {
  return RunWith(features, next_features, samples, gamma, summary);
}

ContinuousLspi::Result ContinuousLspi::Run(const SparseBasisValues& features,
                                           const SparseBasisValues& next_features,
                                           const ContinuousSampleSet& samples, double gamma,
                                           Lspi::Summary* summary) const {
  if (features.cols() != next_features.cols())
    return RunWith(features, next_features, samples, gamma, summary);  // refused there
  // The columns some s_i uses, renumbered in order.
  const auto p = static_cast<int>(features.cols());
  std::vector<int> column(static_cast<std::size_t>(p), -1);
  for (Eigen::Index k = 0; k < features.outerSize(); ++k) {
    for (SparseBasisValues::InnerIterator it(features, k); it; ++it) {
      if (it.value() != 0.0) column[static_cast<std::size_t>(it.col())] = 0;
    }
  }
  std::vector<int> kept;
  for (int j = 0; j < p; ++j) {
    if (column[static_cast<std::size_t>(j)] == 0) {
      column[static_cast<std::size_t>(j)] = static_cast<int>(kept.size());
      kept.push_back(j);
    }
  }
  if (static_cast<int>(kept.size()) == p || kept.empty())
    return RunWith(features, next_features, samples, gamma, summary);
  const auto reduce = [&](const SparseBasisValues& f) {
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(static_cast<std::size_t>(f.nonZeros()));
    for (Eigen::Index k = 0; k < f.outerSize(); ++k) {
      for (SparseBasisValues::InnerIterator it(f, k); it; ++it) {
        const int c = column[static_cast<std::size_t>(it.col())];
        if (c >= 0) entries.emplace_back(static_cast<int>(it.row()), c, it.value());
      }
    }
    SparseBasisValues out(f.rows(), static_cast<Eigen::Index>(kept.size()));
    out.setFromTriplets(entries.begin(), entries.end());
    return out;
  };
  Result reduced = RunWith(reduce(features), reduce(next_features), samples, gamma, summary);
  const int m = samples.num_actions();
  Result result;
  result.weights = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(p) * m);
  for (std::size_t j = 0; j < kept.size(); ++j) {
    for (int a = 0; a < m; ++a)
      result.weights[a + kept[j] * m] = reduced.weights[a + static_cast<Eigen::Index>(j) * m];
  }
  result.next_policy = std::move(reduced.next_policy);
  result.unvisited_features = p - static_cast<int>(kept.size());
  return result;
}

template <typename Features>
ContinuousLspi::Result ContinuousLspi::RunWith(const Features& features,
                                               const Features& next_features,
                                               const ContinuousSampleSet& samples, double gamma,
                                               Lspi::Summary* summary) const {
  constexpr bool kSparse = std::is_same_v<Features, SparseBasisValues>;
  const auto t = static_cast<Eigen::Index>(samples.size());
  if (t == 0) throw InvalidArgument("ContinuousLspi: the sample set is empty");
  if (features.rows() != t || next_features.rows() != t ||
      features.cols() != next_features.cols() || features.cols() < 1) {
    throw InvalidArgument(fmt::format(
        "ContinuousLspi: features are {} x {} and {} x {} for {} samples", features.rows(),
        features.cols(), next_features.rows(), next_features.cols(), t));
  }
  const int m = samples.num_actions();
  const double tie = options_.tie_tolerance;
  BlockFeatures phi;
  if constexpr (kSparse) {
    phi.sparse = true;
    phi.sparse_blocks = features;
  } else {
    phi.blocks = features;
  }
  phi.actions = samples.actions();
  phi.num_actions = m;
  const Eigen::VectorXd rewards = Eigen::Map<const Eigen::VectorXd>(samples.rewards().data(), t);
  // The next-state blocks never change; only the actions they sit in do.
  BlockFeatures phi_next;
  if constexpr (kSparse) {
    phi_next.sparse = true;
    phi_next.sparse_blocks = next_features;
  } else {
    phi_next.blocks = next_features;
  }
  phi_next.actions.assign(static_cast<std::size_t>(t), 0);
  phi_next.num_actions = m;
  const auto mask_terminal = [&](std::vector<ActionId> policy) {
    for (Eigen::Index i = 0; i < t; ++i) {
      if (samples.terminal(static_cast<std::size_t>(i)))
        policy[static_cast<std::size_t>(i)] = kNoAction;
    }
    return policy;
  };
  Result result;
  result.next_policy = mask_terminal(
      Greedy(QValues(next_features, Eigen::VectorXd::Zero(features.cols() * m), m), tie));
  Lspi::Summary local;
  result.weights = internal::RunLspiIterations(
      options_, phi, rewards, nullptr, gamma,
      [&](const Eigen::VectorXd& w) {
        return mask_terminal(Greedy(QValues(next_features, w, m), tie));
      },
      [&](const std::vector<ActionId>& policy) -> const BlockFeatures& {
        phi_next.actions = policy;
        return phi_next;
      },
      &result.next_policy, summary != nullptr ? *summary : local);
  return result;
}

}  // namespace ggk
