#pragma once
// Private: the arc loop that the DIMACS and Matrix Market writers share.

#include <fmt/format.h>

#include <iterator>
#include <ostream>
#include <string_view>

#include "ggk/graph/graph.h"

namespace ggk::internal {

/// One line "<prefix><tail> <head> <weight>" per arc, 1-based ids, weights in the shortest form
/// that reads back exactly; written in 64 KB chunks.
inline void WriteArcLines(const Graph& graph, std::string_view prefix, std::ostream& out) {
  fmt::memory_buffer buffer;
  for (NodeId u = 0; u < graph.num_nodes(); ++u) {
    const auto heads = graph.Neighbors(u);
    const auto weights = graph.Weights(u);
    for (std::size_t k = 0; k < heads.size(); ++k) {
      fmt::format_to(std::back_inserter(buffer), "{}{} {} {}\n", prefix, u + 1, heads[k] + 1,
                     weights[k]);
    }
    if (buffer.size() > (1 << 16)) {
      out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      buffer.clear();
    }
  }
  out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
}

}  // namespace ggk::internal
