#include "ggk/graph/matrix_market.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "arc_lines.h"
#include "ggk/core/atomic_file.h"
#include "text_lines.h"

namespace ggk {
namespace {
std::string Lower(std::string_view text) {
  std::string s(text);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}
}  // namespace

Graph ReadMatrixMarket(const std::string& path) {
  internal::TextLines in(path);
  if (!in.Next()) throw ParseError(path, 1, 1, "file is empty; expected a '%%MatrixMarket' banner");
  const auto& banner = in.tokens();
  if (banner.empty() || banner[0].text != "%%MatrixMarket") {
    in.Fail(1,
            "first line must be the banner '%%MatrixMarket matrix coordinate <field> <symmetry>'");
  }
  if (banner.size() != 5) {
    in.Fail(1, fmt::format("banner has {} words, expected 5: %%MatrixMarket matrix coordinate "
                           "real|integer|pattern general|symmetric",
                           banner.size()));
  }
  if (Lower(banner[1].text) != "matrix")
    in.Fail(banner[1].column, fmt::format("object '{}' is not 'matrix'", banner[1].text));
  if (Lower(banner[2].text) != "coordinate") {
    in.Fail(banner[2].column,
            fmt::format("format '{}' is not supported: a graph needs 'coordinate' (sparse)",
                        banner[2].text));
  }
  const std::string field = Lower(banner[3].text);
  if (field != "real" && field != "integer" && field != "pattern") {
    in.Fail(
        banner[3].column,
        fmt::format("field '{}' is not supported: use real, integer or pattern", banner[3].text));
  }
  const std::string symmetry = Lower(banner[4].text);
  if (symmetry != "general" && symmetry != "symmetric") {
    in.Fail(
        banner[4].column,
        fmt::format("symmetry '{}' is not supported: use general or symmetric", banner[4].text));
  }
  const bool pattern = field == "pattern";
  const bool integer = field == "integer";
  const bool symmetric = symmetry == "symmetric";

  // Size line: the first line that is neither blank nor a comment.
  bool have_size = false;
  while (in.Next()) {
    if (in.tokens().empty() || in.tokens()[0].text[0] == '%') continue;
    have_size = true;
    break;
  }
  if (!have_size)
    throw ParseError(path, in.line() + 1, 1,
                     "truncated file: the size line 'rows columns entries' is missing");
  if (in.tokens().size() != 3) {
    in.Fail(1, fmt::format("size line has {} fields, expected 3: rows columns entries",
                           in.tokens().size()));
  }
  const std::uint64_t rows = in.Unsigned(0, "row count");
  const std::uint64_t cols = in.Unsigned(1, "column count");
  const std::uint64_t entries = in.Unsigned(2, "entry count");
  if (rows != cols)
    in.Fail(1, fmt::format("matrix is {} x {}; a graph needs a square matrix", rows, cols));
  if (rows >= kNoNode) in.Fail(1, fmt::format("{} nodes exceed the 32-bit id range", rows));
  in.CheckNodeCount(0, rows);
  in.CheckEntryCount(2, entries, 4, "entries");  // "1 2\n"

  std::vector<Arc> arcs;
  arcs.reserve(entries * (symmetric ? 2 : 1));
  std::uint64_t seen = 0;
  const std::size_t expected_fields = pattern ? 2 : 3;
  while (in.Next()) {
    const auto& t = in.tokens();
    if (t.empty() || t[0].text[0] == '%') continue;
    if (seen == entries)
      in.Fail(1, fmt::format("more entries than the {} declared on the size line", entries));
    if (t.size() != expected_fields) {
      in.Fail(1, fmt::format("entry has {} fields, expected {} for a {} file", t.size(),
                             expected_fields, field));
    }
    const NodeId i = in.NodeId(0, rows, "row");
    const NodeId j = in.NodeId(1, rows, "column");
    double w = 1.0;
    if (!pattern) {
      w = in.Weight(2);
      if (integer && w != std::floor(w))
        in.Fail(t[2].column,
                fmt::format("value {} is not an integer in an integer file", t[2].text));
    }
    arcs.push_back({i, j, w});
    if (symmetric && i != j) arcs.push_back({j, i, w});
    ++seen;
  }
  if (seen != entries) {
    throw ParseError(
        path, in.line(), 0,
        fmt::format("truncated file: the size line declares {} entries but {} were found", entries,
                    seen));
  }
  return Graph::Directed(static_cast<NodeId>(rows), std::move(arcs), path);
}

void WriteMatrixMarket(const Graph& graph, const std::string& path) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << "%%MatrixMarket matrix coordinate real general\n% graph written by ggk: entry (i, j, w) "
           "is the arc i -> j\n";
    out << graph.num_nodes() << ' ' << graph.num_nodes() << ' ' << graph.num_arcs() << '\n';
    internal::WriteArcLines(graph, "", out);
  });
}

}  // namespace ggk
