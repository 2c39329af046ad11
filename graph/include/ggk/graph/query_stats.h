#pragma once
/// \file
/// Work counters of shortest-path queries.

#include <cstdint>

namespace ggk {

/// What a query did. Summed over queries by operator+=.
struct QueryStats {
  /// Queries answered.
  std::uint64_t queries = 0;
  /// Nodes removed from the queue with their final distance.
  std::uint64_t settled = 0;
  /// Arcs scanned out of settled nodes.
  std::uint64_t relaxed = 0;
  /// Insertions into the priority queue (BFS: into the FIFO queue).
  std::uint64_t pushes = 0;
  /// Successful decrease-key operations (lazy heap: re-insertions).
  std::uint64_t decrease_keys = 0;

  QueryStats& operator+=(const QueryStats& o) {
    queries += o.queries;
    settled += o.settled;
    relaxed += o.relaxed;
    pushes += o.pushes;
    decrease_keys += o.decrease_keys;
    return *this;
  }
};

}  // namespace ggk
