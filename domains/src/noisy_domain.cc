#include "ggk/domains/noisy_domain.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

#include "ggk/core/error.h"
#include "ggk/domains/deterministic_domain.h"

namespace ggk {
namespace {

// One "key=value" of a noise suffix: the value must be a number in [0, 1).
double ParseProbability(std::string_view key, std::string_view value, std::string_view spec) {
  double x = 0.0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), x);
  if (error != std::errc() || end != value.data() + value.size() || value.empty()) {
    throw InvalidArgument(
        fmt::format("domain '{}': {}={} is not a number", Printable(spec), key, Printable(value)));
  }
  if (!(x >= 0.0 && x < 1.0)) {
    throw InvalidArgument(fmt::format("domain '{}': {}={} must be at least 0 and less than 1",
                                      Printable(spec), key, Printable(value)));
  }
  return x;
}

}  // namespace

TransitionNoise TransitionNoise::Parse(std::string_view text, std::string_view spec) {
  TransitionNoise noise;
  bool seen_slip = false;
  bool seen_teleport = false;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string_view item = text.substr(begin, comma - begin);
    const std::size_t equals = item.find('=');
    if (equals == std::string_view::npos) {
      throw InvalidArgument(
          fmt::format("domain '{}': '{}' is not key=value; the noise suffix is @slip=E,teleport=T",
                      Printable(spec), Printable(item)));
    }
    const std::string_view key = item.substr(0, equals);
    const std::string_view value = item.substr(equals + 1);
    if (key == "slip" && !seen_slip) {
      noise.slip = ParseProbability(key, value, spec);
      seen_slip = true;
    } else if (key == "teleport" && !seen_teleport) {
      noise.teleport = ParseProbability(key, value, spec);
      seen_teleport = true;
    } else if (key == "slip" || key == "teleport") {
      throw InvalidArgument(
          fmt::format("domain '{}': {} is given twice", Printable(spec), Printable(key)));
    } else {
      throw InvalidArgument(
          fmt::format("domain '{}': unknown noise key '{}'; the noise suffix is @slip=E,teleport=T",
                      Printable(spec), Printable(key)));
    }
    begin = comma + 1;
  }
  return noise;
}

std::string TransitionNoise::ToString() const {
  std::string text;
  if (slip > 0.0) text = fmt::format("slip={}", slip);
  if (teleport > 0.0) text += fmt::format("{}teleport={}", text.empty() ? "" : ",", teleport);
  return text;
}

MemoryEstimate NoisyDomain::Memory(double num_states, int num_actions,
                                   const TransitionNoise& noise) {
  // 12 bytes per stored probability and 16 per triplet while the matrices are assembled.
  MemoryEstimate m = DeterministicDomain::Memory(num_states, num_actions);
  if (noise.slip > 0.0) {
    m.Add("the slip outcomes of the true model", num_states * num_actions * (num_actions - 1),
          28.0);
  }
  if (noise.teleport > 0.0) {
    m.Add("the teleport rows of the true model (n per state-action pair)",
          num_states * num_states * num_actions, 28.0);
  }
  return m;
}

NoisyDomain::NoisyDomain(std::unique_ptr<Domain> base, TransitionNoise noise)
    : base_(std::move(base)), noise_(noise) {
  GGK_CHECK(base_ != nullptr);
  if (!base_->deterministic()) {
    throw InvalidArgument(fmt::format(
        "domain {}: slip and teleport noise apply to deterministic domains (maze:, arm:); this "
        "one has random moves of its own",
        base_->name()));
  }
  for (const auto& [key, value] : {std::pair{"slip", noise_.slip}, {"teleport", noise_.teleport}}) {
    if (!(value >= 0.0 && value < 1.0)) {
      throw InvalidArgument(fmt::format("domain {}: {} = {} must be at least 0 and less than 1",
                                        base_->name(), key, value));
    }
  }
  Memory(base_->num_states(), base_->num_actions(), noise_)
      .Check(fmt::format("the noisy domain {}", name()));
}

std::string NoisyDomain::name() const {
  return noise_.any() ? fmt::format("{}@{}", base_->name(), noise_.ToString()) : base_->name();
}

Transition NoisyDomain::Into(StateId next) const {
  Transition t;
  t.next = next;
  t.reward = base_->IsGoal(next) ? 1.0 : 0.0;
  t.absorbing = base_->goal_convention() == GoalConvention::kAbsorbing && base_->IsGoal(next);
  return t;
}

Transition NoisyDomain::Step(StateId s, ActionId a, Rng& rng) const {
  if (s < 0 || s >= num_states() || a < 0 || a >= num_actions() || !IsAllowed(s, a)) {
    throw InvalidArgument(fmt::format("{}: action {} is not allowed in state {}", name(), a, s));
  }
  Rng unused(0);  // the base is deterministic
  if (noise_.teleport > 0.0 && rng.UniformDouble() < noise_.teleport)
    return Into(static_cast<StateId>(rng.UniformInt(static_cast<std::uint64_t>(num_states()))));
  if (noise_.slip > 0.0 && rng.UniformDouble() < noise_.slip) {
    std::vector<ActionId> others;
    for (ActionId b = 0; b < num_actions(); ++b) {
      if (b != a && IsAllowed(s, b)) others.push_back(b);
    }
    if (!others.empty()) return base_->Step(s, others[rng.UniformInt(others.size())], unused);
  }
  return base_->Step(s, a, unused);
}

bool NoisyDomain::CanProduce(StateId s, ActionId a, const Transition& t) const {
  if (!IsAllowed(s, a)) return false;
  const auto same = [&](const Transition& u) {
    return u.next == t.next && u.reward == t.reward && u.absorbing == t.absorbing;
  };
  if (base_->CanProduce(s, a, t)) return true;
  if (noise_.slip > 0.0) {
    for (ActionId b = 0; b < num_actions(); ++b) {
      if (b != a && IsAllowed(s, b) && base_->CanProduce(s, b, t)) return true;
    }
  }
  return noise_.teleport > 0.0 && t.next >= 0 && t.next < num_states() && same(Into(t.next));
}

Mdp NoisyDomain::TrueMdp(double gamma) const {
  const Mdp clean = base_->TrueMdp(gamma);
  const int n = num_states();
  const int m = num_actions();
  const double tau = noise_.teleport;
  // The teleport's expected reward: the share of goal states.
  const double goal_share = static_cast<double>(goals().size()) / n;
  std::vector<Mdp::TransitionMatrix> transitions;
  Eigen::MatrixXd reward = Eigen::MatrixXd::Zero(n, m);
  std::vector<std::uint8_t> allowed(static_cast<std::size_t>(n) * m, 0);
  std::vector<ActionId> actions;
  for (ActionId a = 0; a < m; ++a) {
    std::vector<Eigen::Triplet<double, std::int32_t>> entries;
    for (StateId s = 0; s < n; ++s) {
      if (!clean.is_allowed(s, a)) continue;
      allowed[static_cast<std::size_t>(s) * m + a] = 1;
      actions.clear();
      for (ActionId b = 0; b < m; ++b) {
        if (b != a && clean.is_allowed(s, b)) actions.push_back(b);
      }
      const double slip = actions.empty() ? 0.0 : noise_.slip;
      // The noise-free moves of a (1 - slip) and of each other action (slip / (k - 1)).
      const auto add_move = [&](ActionId b, double weight) {
        for (Mdp::TransitionMatrix::InnerIterator it(clean.transitions(b), s); it; ++it)
          entries.emplace_back(s, static_cast<std::int32_t>(it.col()), weight * it.value());
        reward(s, a) += weight * clean.reward(s, b);
      };
      add_move(a, (1.0 - tau) * (1.0 - slip));
      for (ActionId b : actions)
        add_move(b, (1.0 - tau) * slip / static_cast<double>(actions.size()));
      if (tau > 0.0) {
        for (StateId next = 0; next < n; ++next) entries.emplace_back(s, next, tau / n);
        reward(s, a) += tau * goal_share;
      }
    }
    Mdp::TransitionMatrix p(n, n);
    p.setFromTriplets(entries.begin(), entries.end());
    transitions.push_back(std::move(p));
  }
  return Mdp(std::move(transitions), std::move(reward), std::move(allowed), gamma);
}

}  // namespace ggk
