#include "ggk/core/mdp.h"

#include <fmt/format.h>

#include <cmath>

#include "ggk/core/error.h"

namespace ggk {

Mdp::Mdp(std::vector<TransitionMatrix> transitions, Eigen::MatrixXd reward,
         std::vector<std::uint8_t> allowed, double gamma)
    : num_states_(static_cast<int>(reward.rows())),
      num_actions_(static_cast<int>(transitions.size())),
      gamma_(gamma),
      transitions_(std::move(transitions)),
      reward_(std::move(reward)),
      allowed_(std::move(allowed)) {
  if (!kDiscountRule.Holds(gamma_)) {
    throw InvalidArgument(
        fmt::format("Mdp: gamma = {} is outside [0, 1); pass a discount such as 0.9", gamma_));
  }
  if (num_actions_ < 1) throw InvalidArgument("Mdp: needs at least one action (got 0 matrices)");
  if (num_states_ < 1) throw InvalidArgument("Mdp: needs at least one state (reward has 0 rows)");
  if (reward_.cols() != num_actions_) {
    throw InvalidArgument(fmt::format("Mdp: reward has {} columns but there are {} actions",
                                      reward_.cols(), num_actions_));
  }
  const std::size_t pairs = static_cast<std::size_t>(num_states_) * num_actions_;
  if (allowed_.size() != pairs) {
    throw InvalidArgument(
        fmt::format("Mdp: allowed mask has {} entries, expected num_states * num_actions = {}",
                    allowed_.size(), pairs));
  }
  num_allowed_.assign(num_states_, 0);
  for (ActionId a = 0; a < num_actions_; ++a) {
    TransitionMatrix& p = transitions_[a];
    if (p.rows() != num_states_ || p.cols() != num_states_) {
      throw InvalidArgument(
          fmt::format("Mdp: transition matrix of action {} is {} x {}, expected {} x {}", a,
                      p.rows(), p.cols(), num_states_, num_states_));
    }
    p.makeCompressed();
    for (StateId s = 0; s < num_states_; ++s) {
      const bool ok = is_allowed(s, a);
      num_allowed_[s] += ok ? 1 : 0;
      if (!std::isfinite(reward_(s, a))) {
        throw InvalidArgument(
            fmt::format("Mdp: reward R({}, {}) = {} is not finite", s, a, reward_(s, a)));
      }
      double sum = 0.0;
      int count = 0;
      for (TransitionMatrix::InnerIterator it(p, s); it; ++it) {
        const double v = it.value();
        if (!(v >= 0.0 && v <= 1.0)) {
          throw InvalidArgument(
              fmt::format("Mdp: P({} | {}, {}) = {} is outside [0, 1]", it.col(), s, a, v));
        }
        sum += v;
        ++count;
      }
      if (ok && std::abs(sum - 1.0) > 1e-12) {
        throw InvalidArgument(fmt::format(
            "Mdp: transition probabilities of allowed pair (state {}, action {}) sum to {:.17g}; "
            "rows of allowed pairs must sum to 1 within 1e-12",
            s, a, sum));
      }
      if (!ok && count > 0 && sum != 0.0) {
        throw InvalidArgument(fmt::format(
            "Mdp: disallowed pair (state {}, action {}) has transitions (sum {}); disallowed rows "
            "must be empty",
            s, a, sum));
      }
    }
  }
}

std::size_t Mdp::num_transitions() const {
  std::size_t total = 0;
  for (const auto& p : transitions_) total += static_cast<std::size_t>(p.nonZeros());
  return total;
}

std::size_t Mdp::transition_memory_bytes() const {
  std::size_t bytes = 0;
  for (const auto& p : transitions_) {
    bytes += static_cast<std::size_t>(p.nonZeros()) * (sizeof(double) + sizeof(std::int32_t));
    bytes += static_cast<std::size_t>(p.outerSize() + 1) * sizeof(std::int32_t);
  }
  return bytes;
}

}  // namespace ggk
