#pragma once
/// \file
/// Files of (source, target) pairs for point-to-point queries.

#include <string>
#include <utility>
#include <vector>

#include "ggk/core/random.h"
#include "ggk/graph/graph.h"

namespace ggk {

using NodePair = std::pair<NodeId, NodeId>;

/// Reads one `s t` pair per line, 0-based node ids separated by whitespace; blank lines and lines
/// starting with `#` are skipped.
/// \throws ParseError naming file, line and column for a missing file, a wrong field count, a
///   non-integer id, an id outside [0, num_nodes), or a file without any pair.
std::vector<NodePair> ReadNodePairs(const std::string& path, NodeId num_nodes);

/// `count` pairs drawn uniformly (with replacement) from [0, num_nodes)^2 by `rng`.
std::vector<NodePair> RandomNodePairs(std::size_t count, NodeId num_nodes, Rng& rng);

}  // namespace ggk
