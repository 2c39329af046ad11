#pragma once
/// \file
/// Distances from a set of sources to every node.

#include <span>
#include <vector>

#include "ggk/graph/graph.h"

namespace ggk {

/// A p x n row-major table: row i holds the shortest-path distances from sources()[i] to every
/// node, +infinity (kUnreachable) where a node cannot be reached.
class DistanceTable {
 public:
  DistanceTable() = default;
  DistanceTable(std::vector<NodeId> sources, NodeId num_nodes)
      : sources_(std::move(sources)),
        num_nodes_(num_nodes),
        data_(sources_.size() * static_cast<std::size_t>(num_nodes)) {}

  std::size_t num_sources() const { return sources_.size(); }
  NodeId num_nodes() const { return num_nodes_; }
  const std::vector<NodeId>& sources() const { return sources_; }
  std::span<const double> Row(std::size_t i) const {
    return {data_.data() + i * num_nodes_, num_nodes_};
  }
  std::span<double> MutableRow(std::size_t i) {
    return {data_.data() + i * num_nodes_, num_nodes_};
  }
  double at(std::size_t i, NodeId v) const { return data_[i * num_nodes_ + v]; }

  /// The num_sources() x num_nodes() distances, row-major, moved out (the table is left empty):
  /// for callers that hand the buffer on without a copy (Python's ggk.shortest_paths).
  std::vector<double> ReleaseData() && {
    sources_.clear();
    num_nodes_ = 0;
    return std::move(data_);
  }
  friend bool operator==(const DistanceTable&, const DistanceTable&) = default;

 private:
  std::vector<NodeId> sources_;
  NodeId num_nodes_ = 0;
  std::vector<double> data_;
};

}  // namespace ggk
