#include "ggk/domains/chain_walk.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstdlib>

#include "ggk/core/error.h"
#include "ggk/domains/deterministic_domain.h"
#include "ggk/domains/domain_parameters.h"

namespace ggk {

ChainWalkOptions ChainWalkOptions::FromFile(const std::string& path) {
  ChainWalkOptions o;
  double length = o.length;
  const std::array<DomainParameter, 2> parameters = {{
      {"length", &length, NumberRule{2, 1e7, false, false, true}},
      {"success", &o.success, NumberRule{0.0, 1.0}},
  }};
  const std::array<std::string_view, 1> others = {"reward_states"};
  // The listed states with their line and column, checked against the length once it is read.
  std::vector<std::pair<int, std::pair<int, int>>> positions;
  ReadDomainParameters(path, parameters, others, [&](const JsonField& f) {
    o.reward_states.clear();
    for (const JsonField& item : f.List(0)) {
      o.reward_states.push_back(static_cast<int>(item.Integer(1, 10'000'000)));
      positions.push_back({o.reward_states.back(), {item.value().line(), item.value().column()}});
    }
  });
  o.length = static_cast<int>(length);
  // Each reward state must lie on the chain and appear once, in ascending order.
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const auto& [state, where] = positions[i];
    if (state > o.length) {
      throw ParseError(path, where.first, where.second,
                       fmt::format("field 'reward_states[{}]': {} is beyond the chain's length {}",
                                   i, state, o.length));
    }
    if (i > 0 && state <= positions[i - 1].first) {
      throw ParseError(path, where.first, where.second,
                       fmt::format("field 'reward_states[{}]': {} must be greater than the state "
                                   "before it ({}): list the states once, ascending",
                                   i, state, positions[i - 1].first));
    }
  }
  o.Validate();
  return o;
}

void ChainWalkOptions::Validate() const {
  if (length < 2 || length > 10'000'000)
    throw InvalidArgument(fmt::format("chain: length = {} must be from 2 to 10^7", length));
  if (!(success >= 0.0 && success <= 1.0))
    throw InvalidArgument(fmt::format("chain: success = {} must be from 0 to 1", success));
  for (std::size_t i = 0; i < reward_states.size(); ++i) {
    const int r = reward_states[i];
    if (r < 1 || r > length || (i > 0 && r <= reward_states[i - 1])) {
      throw InvalidArgument(fmt::format(
          "chain: reward_states must be ascending, distinct and in [1, {}]; {} is not", length, r));
    }
  }
}

MemoryEstimate ChainWalk::Memory(double length) {
  // A deterministic domain's tables and solution, and each pair's second outcome (12 bytes per
  // non-zero of the true model).
  MemoryEstimate m = DeterministicDomain::Memory(length, 2);
  m.Add("second outcomes", 2.0 * length, 12.0);
  return m;
}

ChainWalk::ChainWalk(const Options& options) : options_(options) {
  options_.Validate();
  Memory(options_.length).Check("the chain walk");
  for (int r : options_.reward_states) goals_.push_back(r - 1);
  // Fewest moves to the nearest reward state: the distance along the line (0 on one).
  distance_.assign(static_cast<std::size_t>(options_.length), -1);
  for (StateId s = 0; s < options_.length; ++s) {
    int best = -1;
    for (StateId g : goals_) {
      const int d = std::abs(static_cast<int>(s) - static_cast<int>(g));
      if (best < 0 || d < best) best = d;
    }
    distance_[s] = best;
  }
}

std::string ChainWalk::ActionName(ActionId a) const {
  if (a == kLeft) return "left";
  if (a == kRight) return "right";
  throw InvalidArgument(fmt::format("chain: no action {}", a));
}

Eigen::VectorXd ChainWalk::Coordinates(StateId s) const {
  Eigen::VectorXd c(1);
  c[0] = static_cast<double>(s) + 1.0;
  return c;
}

bool ChainWalk::IsAllowed(StateId s, ActionId a) const {
  return s >= 0 && s < options_.length && (a == kLeft || a == kRight);
}

bool ChainWalk::IsGoal(StateId s) const {
  return std::binary_search(goals_.begin(), goals_.end(), s);
}

StateId ChainWalk::Neighbour(StateId s, ActionId direction) const {
  if (direction == kLeft) return s == 0 ? s : s - 1;
  return s + 1 == options_.length ? s : s + 1;
}

Transition ChainWalk::Step(StateId s, ActionId a, Rng& rng) const {
  if (!IsAllowed(s, a))
    throw InvalidArgument(fmt::format("chain: action {} in state {} is not allowed", a, s));
  const bool success = rng.UniformDouble() < options_.success;
  const ActionId direction = success ? a : (a == kLeft ? kRight : kLeft);
  Transition t;
  t.next = Neighbour(s, direction);
  t.reward = IsGoal(t.next) ? 1.0 : 0.0;
  return t;
}

bool ChainWalk::CanProduce(StateId s, ActionId a, const Transition& t) const {
  if (t.absorbing) return false;
  const double reward = IsGoal(t.next) ? 1.0 : 0.0;
  if (t.reward != reward) return false;
  const bool forward = t.next == Neighbour(s, a) && options_.success > 0.0;
  const bool backward =
      t.next == Neighbour(s, a == kLeft ? kRight : kLeft) && options_.success < 1.0;
  return forward || backward;
}

Mdp ChainWalk::TrueMdp(double gamma) const {
  const int n = options_.length;
  std::vector<Mdp::TransitionMatrix> transitions;
  Eigen::MatrixXd reward = Eigen::MatrixXd::Zero(n, 2);
  for (ActionId a : {kLeft, kRight}) {
    std::vector<Eigen::Triplet<double, std::int32_t>> entries;
    const ActionId other = a == kLeft ? kRight : kLeft;
    for (StateId s = 0; s < n; ++s) {
      const StateId forward = Neighbour(s, a);
      const StateId backward = Neighbour(s, other);
      entries.emplace_back(s, forward, options_.success);
      entries.emplace_back(s, backward, 1.0 - options_.success);
      reward(s, a) = options_.success * (IsGoal(forward) ? 1.0 : 0.0) +
                     (1.0 - options_.success) * (IsGoal(backward) ? 1.0 : 0.0);
    }
    Mdp::TransitionMatrix p(n, n);
    p.setFromTriplets(entries.begin(), entries.end());
    p.prune(0.0);
    transitions.push_back(std::move(p));
  }
  std::vector<std::uint8_t> allowed(static_cast<std::size_t>(n) * 2, 1);
  return Mdp(std::move(transitions), std::move(reward), std::move(allowed), gamma);
}

}  // namespace ggk
