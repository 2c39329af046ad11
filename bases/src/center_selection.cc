#include "ggk/bases/center_selection.h"

#include <fmt/format.h>

#include <algorithm>

#include "ggk/core/error.h"
#include "ggk/graph/shortest_path_engine.h"

namespace ggk {
namespace {

// k distinct states drawn uniformly without replacement from `pool` (partial Fisher-Yates).
std::vector<StateId> DrawWithoutReplacement(std::vector<StateId> pool, std::size_t k, Rng& rng) {
  for (std::size_t i = 0; i < k; ++i) std::swap(pool[i], pool[i + rng.UniformInt(pool.size() - i)]);
  pool.resize(k);
  return pool;
}

// Farthest-point sampling from `seeds` (all of them chosen first; none: the first goal, or a
// random state when there is no goal).
std::vector<StateId> FarthestPoint(const Domain& domain, const Graph& graph, std::size_t p,
                                   Rng& rng, std::vector<StateId> seeds = {}) {
  const NodeId n = graph.num_nodes();
  ShortestPathEngine::Options options;
  options.algorithm =
      graph.has_unit_weights() ? ShortestPathAlgorithm::kBfs : ShortestPathAlgorithm::kBinaryHeap;
  auto engine = ShortestPathEngine::Create(graph, options);
  const auto query = engine->CreateQuery();
  std::vector<double> nearest(n, kUnreachable);  // distance to the nearest chosen center
  std::vector<double> dist(n);
  std::vector<StateId> centers;
  std::vector<std::uint8_t> chosen(n, 0);
  if (seeds.empty()) {
    seeds.push_back(domain.goals().empty() ? static_cast<StateId>(rng.UniformInt(n))
                                           : domain.goals()[0]);
  }
  std::size_t seeded = 0;
  StateId next = seeds[0];
  while (true) {
    centers.push_back(next);
    chosen[next] = 1;
    if (centers.size() == p) break;
    query->OneToAll(static_cast<NodeId>(next), dist);
    for (NodeId v = 0; v < n; ++v) nearest[v] = std::min(nearest[v], dist[v]);
    if (++seeded < seeds.size()) {
      next = seeds[seeded];
      continue;
    }
    // Farthest non-isolated node first; isolated nodes only when nothing else is left.
    StateId best = -1;
    for (int pass = 0; pass < 2 && best < 0; ++pass) {
      double best_distance = -1.0;
      for (NodeId v = 0; v < n; ++v) {
        if (chosen[v] || (pass == 0 && graph.degree(v) == 0)) continue;
        if (nearest[v] > best_distance) {
          best_distance = nearest[v];
          best = static_cast<StateId>(v);
        }
      }
    }
    next = best;
  }
  return centers;
}

}  // namespace

std::string ToString(CenterStrategy strategy) {
  return EnumToString(kCenterStrategyNames, strategy);
}

CenterStrategy CenterStrategyFromString(std::string_view text) {
  return EnumFromString(kCenterStrategyNames, text, "center strategy");
}

std::vector<StateId> SelectCenters(const CenterOptions& options, const Domain& domain,
                                   const Graph& graph, Rng& rng) {
  const int n = domain.num_states();
  if (static_cast<int>(graph.num_nodes()) != n) {
    throw InvalidArgument(fmt::format(
        "SelectCenters: the graph has {} nodes but the domain {} states", graph.num_nodes(), n));
  }
  if (options.strategy == CenterStrategy::kExplicit) {
    if (options.num_centers != 0 &&
        options.num_centers != static_cast<int>(options.centers.size())) {
      throw InvalidArgument(
          fmt::format("{} explicit centers given but {} kernels requested; give as many "
                      "centers as kernels",
                      options.centers.size(), options.num_centers));
    }
    if (options.centers.empty()) throw InvalidArgument("the explicit center list is empty");
    std::vector<std::uint8_t> seen(n, 0);
    for (std::size_t i = 0; i < options.centers.size(); ++i) {
      const StateId c = options.centers[i];
      if (c < 0 || c >= n) {
        throw InvalidArgument(
            fmt::format("explicit center {} (position {}) is outside [0, {})", c, i, n));
      }
      if (seen[c])
        throw InvalidArgument(
            fmt::format("explicit center {} appears twice; centers must be distinct", c));
      seen[c] = 1;
    }
    return options.centers;
  }
  const int p = options.num_centers;
  if (p < 1) throw InvalidArgument(fmt::format("number of centers p = {} must be >= 1", p));
  if (p > n) {
    throw InvalidArgument(
        fmt::format("number of centers p = {} exceeds the {} states of {}", p, n, domain.name()));
  }
  switch (options.strategy) {
    case CenterStrategy::kGoalsPlusUniform: {
      const auto goals = domain.goals();
      if (p < static_cast<int>(goals.size())) {
        // Fewer centers than goals (the arm's Figure 12 uses 10 kernels and 16 goals): p of the
        // goals, drawn uniformly, as the paper's "all kernels are put at the goal states".
        return DrawWithoutReplacement(std::vector<StateId>(goals.begin(), goals.end()), p, rng);
      }
      std::vector<StateId> centers(goals.begin(), goals.end());
      std::vector<StateId> others;
      for (StateId s = 0; s < n; ++s) {
        if (!domain.IsGoal(s)) others.push_back(s);
      }
      const std::vector<StateId> drawn =
          DrawWithoutReplacement(std::move(others), p - centers.size(), rng);
      centers.insert(centers.end(), drawn.begin(), drawn.end());
      return centers;
    }
    case CenterStrategy::kUniform: {
      std::vector<StateId> all(n);
      for (StateId s = 0; s < n; ++s) all[s] = s;
      return DrawWithoutReplacement(std::move(all), p, rng);
    }
    case CenterStrategy::kEvenlySpaced:
      return FarthestPoint(domain, graph, p, rng);
    case CenterStrategy::kGoalsFarthest: {
      const auto goals = domain.goals();
      std::vector<StateId> seeds(goals.begin(), goals.end());
      if (p < static_cast<int>(seeds.size())) return DrawWithoutReplacement(seeds, p, rng);
      return FarthestPoint(domain, graph, p, rng, std::move(seeds));
    }
    case CenterStrategy::kExplicit:
      break;
  }
  GGK_CHECK(false);
  return {};
}

}  // namespace ggk
