#pragma once
/// \file
/// Graphs as Matrix Market coordinate files.

#include <string>

#include "ggk/graph/graph.h"

namespace ggk {

/// Reads a Matrix Market coordinate file as a directed graph: entry (i, j, w) is the arc
/// i - 1 -> j - 1 with weight w (ids in the file are 1-based). Fields real, integer and pattern
/// (weight 1); symmetry general or symmetric (each off-diagonal entry gives both arcs). Diagonal
/// entries (self-loops) are dropped and duplicates merged to the smallest weight, as in Graph.
/// \throws ParseError naming file, line and column for: a missing file, a bad or unsupported
///   banner (array format, complex, skew-symmetric, hermitian), a bad size line, a non-square
///   matrix, an id out of range, a negative, non-finite or non-numeric weight, a non-integer value
///   in an integer file, extra or missing fields, more entries than declared, and a truncated file.
Graph ReadMatrixMarket(const std::string& path);

/// Writes `graph` as "matrix coordinate real general", one arc per line, weights in the shortest
/// form that reads back exactly. Atomic (temporary file, then rename). \throws IoError.
void WriteMatrixMarket(const Graph& graph, const std::string& path);

}  // namespace ggk
