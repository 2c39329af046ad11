#include "ggk/graph/graph_file.h"

#include <fmt/format.h>

#include "ggk/core/error.h"
#include "ggk/graph/dimacs.h"
#include "ggk/graph/matrix_market.h"

namespace ggk {

namespace {
bool EndsWith(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

Graph ReadGraphFile(const std::string& path) {
  if (EndsWith(path, ".gr")) return ReadDimacs(path);
  if (EndsWith(path, ".mtx")) return ReadMatrixMarket(path);
  throw InvalidArgument(fmt::format(
      "{}: unknown graph file type; name it FILE.gr (DIMACS) or FILE.mtx (Matrix Market)", path));
}

void WriteGraphFile(const Graph& graph, const std::string& path) {
  if (EndsWith(path, ".gr")) return WriteDimacs(graph, path);
  if (EndsWith(path, ".mtx")) return WriteMatrixMarket(graph, path);
  throw InvalidArgument(fmt::format(
      "{}: unknown graph file type; name it FILE.gr (DIMACS) or FILE.mtx (Matrix Market)", path));
}

}  // namespace ggk
