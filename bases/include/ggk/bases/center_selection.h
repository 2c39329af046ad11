#pragma once
/// \file
/// Where kernel centers go (paper sections 4-5; docs/notation.md, "Bases").

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ggk/core/domain.h"
#include "ggk/core/enum_names.h"
#include "ggk/core/random.h"
#include "ggk/graph/graph.h"

namespace ggk {

/// - kGoalsPlusUniform (default, the paper's "GGK"): one center on every goal, the rest drawn
///   uniformly without replacement from the other states (RECON reading of "distributed
///   uniformly"); with fewer centers than goals, p goals drawn uniformly without replacement
///   (paper section 6.1: "all kernels are put at the goal states").
/// - kUniform (the paper's "GGK'"): all centers drawn uniformly without replacement.
/// - kEvenlySpaced: farthest-point sampling on the graph: start at the first goal (or a random
///   state when there is none), then repeatedly the state farthest by shortest path from the
///   chosen ones. Unreachable counts as farthest, so every component gets a center, but isolated
///   nodes (degree 0, states the samples never visited) are taken only when nothing else is left.
/// - kExplicit: the given list, in order.
/// - kGoalsFarthest (data-driven, issue 15): one center on every goal (p of them, drawn uniformly,
///   when p is smaller), then farthest-point sampling on the sample graph from all of them, so
///   the kernels spread over what the samples reached, away from the goals; isolated nodes last,
///   as for kEvenlySpaced.
enum class CenterStrategy { kGoalsPlusUniform, kUniform, kEvenlySpaced, kExplicit, kGoalsFarthest };
/// The names of CenterStrategy, in the order the command line and configs list them.
inline constexpr std::array<EnumName<CenterStrategy>, 5> kCenterStrategyNames = {{
    {CenterStrategy::kGoalsPlusUniform, "goals-uniform"},
    {CenterStrategy::kUniform, "uniform"},
    {CenterStrategy::kEvenlySpaced, "evenly-spaced"},
    {CenterStrategy::kExplicit, "explicit"},
    {CenterStrategy::kGoalsFarthest, "goals-farthest"},
}};

/// "goals-uniform", "uniform", "evenly-spaced", "explicit", "goals-farthest".
std::string ToString(CenterStrategy strategy);
CenterStrategy CenterStrategyFromString(std::string_view text);

struct CenterOptions {
  CenterStrategy strategy = CenterStrategy::kGoalsPlusUniform;
  /// Number of centers p, >= 1 and <= the number of states (kExplicit: the list's length is used
  /// when this is 0, else the two must agree).
  int num_centers = 10;
  /// kExplicit: the centers, distinct state ids.
  std::vector<StateId> centers;
};

/// Chooses centers on `domain`'s states. `graph` (one node per state) is used by kEvenlySpaced
/// only; `rng` by the random strategies.
/// \throws InvalidArgument naming the value and rule when p > number of states, p < number of
///   goals for kGoalsPlusUniform, an explicit id is out of range or repeated, or the explicit
///   list's length disagrees with num_centers.
std::vector<StateId> SelectCenters(const CenterOptions& options, const Domain& domain,
                                   const Graph& graph, Rng& rng);

}  // namespace ggk
