#include "ggk/graph/node_pairs.h"

#include <fmt/format.h>

#include "ggk/core/error.h"
#include "text_lines.h"

namespace ggk {

std::vector<NodePair> ReadNodePairs(const std::string& path, NodeId num_nodes) {
  internal::TextLines in(path);
  std::vector<NodePair> pairs;
  while (in.Next()) {
    const auto& t = in.tokens();
    if (t.empty() || t[0].text[0] == '#') continue;
    if (t.size() != 2)
      in.Fail(1, fmt::format("line has {} fields, expected a pair 's t' of 0-based node ids",
                             t.size()));
    NodeId ids[2];
    for (std::size_t i = 0; i < 2; ++i) {
      const std::uint64_t id = in.Unsigned(i, i == 0 ? "source" : "target");
      if (id >= num_nodes) {
        in.Fail(t[i].column, fmt::format("{} {} is outside [0, {}) (ids in pair files are 0-based)",
                                         i == 0 ? "source" : "target", id, num_nodes));
      }
      ids[i] = static_cast<NodeId>(id);
    }
    pairs.emplace_back(ids[0], ids[1]);
  }
  if (pairs.empty()) {
    throw ParseError(path, in.line() + 1, 1,
                     "the file holds no pairs (one 's t' of 0-based node ids per line)");
  }
  return pairs;
}

std::vector<NodePair> RandomNodePairs(std::size_t count, NodeId num_nodes, Rng& rng) {
  if (num_nodes == 0) throw InvalidArgument("random pairs need a graph with at least one node");
  std::vector<NodePair> pairs(count);
  for (auto& [s, t] : pairs) {
    s = static_cast<NodeId>(rng.UniformInt(num_nodes));
    t = static_cast<NodeId>(rng.UniformInt(num_nodes));
  }
  return pairs;
}

}  // namespace ggk
