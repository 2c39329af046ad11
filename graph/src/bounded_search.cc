#include "ggk/graph/bounded_search.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "dijkstra_queries.h"
#include "ggk/core/error.h"

namespace ggk {

using internal::kInf;
using internal::RelaxArcs;

BoundedSearch::BoundedSearch(const Graph& graph)
    : graph_(graph),
      dist_(graph.num_nodes(), kInf),
      heap_(static_cast<std::uint32_t>(graph.num_nodes())) {}

std::span<const BoundedSearch::Reached> BoundedSearch::Run(NodeId source, double radius) {
  const NodeId n = graph_.num_nodes();
  if (source >= n)
    throw InvalidArgument(fmt::format("BoundedSearch: source {} is outside [0, {})", source, n));
  if (!(radius >= 0.0))
    throw InvalidArgument(fmt::format("BoundedSearch: radius = {} must be >= 0", radius));
  for (NodeId v : touched_) dist_[v] = kInf;
  touched_.clear();
  heap_.Clear();
  reached_.clear();
  dist_[source] = 0.0;
  touched_.push_back(source);
  heap_.Push(static_cast<std::uint32_t>(source), 0.0);
  while (!heap_.empty() && heap_.TopKey() <= radius) {
    const auto u = static_cast<NodeId>(heap_.Pop());
    const double du = dist_[u];
    reached_.push_back({u, du});
    ++stats_.settled;
    RelaxArcs(graph_, u, du, dist_.data(), stats_, [&](NodeId w, double nd) {
      if (dist_[w] == kInf) {
        touched_.push_back(w);
        dist_[w] = nd;
        heap_.Push(static_cast<std::uint32_t>(w), nd);
      } else if (heap_.Contains(static_cast<std::uint32_t>(w))) {
        dist_[w] = nd;
        heap_.DecreaseKey(static_cast<std::uint32_t>(w), nd);
      }
    });
  }
  return reached_;
}

}  // namespace ggk
