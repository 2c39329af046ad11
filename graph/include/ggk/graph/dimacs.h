#pragma once
/// \file
/// Graphs as DIMACS shortest-path (.gr) files.

#include <string>

#include "ggk/graph/graph.h"

namespace ggk {

/// Reads a DIMACS shortest-path file: `c` comment lines, one problem line `p sp n m`, then m arc
/// lines `a u v w` with 1-based ids. Weights are non-negative numbers (the 9th DIMACS challenge
/// uses integers; decimals are accepted too).
/// \throws ParseError naming file, line and column for: a missing file, a missing, repeated or bad
///   problem line, an arc line before the problem line, an unknown line type, a wrong field count,
///   an id out of range, a negative, non-finite or non-numeric weight, and an arc count that
///   differs from m (a truncated file).
Graph ReadDimacs(const std::string& path);

/// Writes `graph` in DIMACS format, weights in the shortest exact form. Atomic. \throws IoError.
void WriteDimacs(const Graph& graph, const std::string& path);

}  // namespace ggk
