#pragma once
/// \file
/// Graph files chosen by extension.

#include <string>

#include "ggk/graph/graph.h"

namespace ggk {

/// Reads FILE.gr (DIMACS) or FILE.mtx (Matrix Market) by extension; other extensions throw
/// InvalidArgument naming the path.
Graph ReadGraphFile(const std::string& path);
/// Writes by extension, as ReadGraphFile reads.
void WriteGraphFile(const Graph& graph, const std::string& path);

}  // namespace ggk
