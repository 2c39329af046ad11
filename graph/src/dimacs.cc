#include "ggk/graph/dimacs.h"

#include <fmt/format.h>

#include "arc_lines.h"
#include "ggk/core/atomic_file.h"
#include "text_lines.h"

namespace ggk {

Graph ReadDimacs(const std::string& path) {
  internal::TextLines in(path);
  bool have_problem = false;
  int problem_line = 0;
  std::uint64_t n = 0;
  std::uint64_t m = 0;
  std::vector<Arc> arcs;
  while (in.Next()) {
    const auto& t = in.tokens();
    if (t.empty()) continue;
    const std::string_view kind = t[0].text;
    if (kind == "c") continue;
    if (kind == "p") {
      if (have_problem)
        in.Fail(1, fmt::format("second problem line (the first is line {})", problem_line));
      if (t.size() != 4 || t[1].text != "sp")
        in.Fail(1, "problem line must read 'p sp <nodes> <arcs>'");
      n = in.Unsigned(2, "node count");
      m = in.Unsigned(3, "arc count");
      if (n >= kNoNode) in.Fail(t[2].column, fmt::format("{} nodes exceed the 32-bit id range", n));
      in.CheckNodeCount(2, n);
      in.CheckEntryCount(3, m, 8, "arcs");  // "a 1 2 0\n"
      have_problem = true;
      problem_line = in.line();
      arcs.reserve(m);
      continue;
    }
    if (kind == "a") {
      if (!have_problem) in.Fail(1, "arc line before the problem line 'p sp <nodes> <arcs>'");
      if (t.size() != 4)
        in.Fail(1, fmt::format("arc line has {} fields, expected 'a <tail> <head> <weight>'",
                               t.size()));
      if (arcs.size() == m)
        in.Fail(1, fmt::format("more arcs than the {} declared on line {}", m, problem_line));
      const NodeId u = in.NodeId(1, n, "tail");
      const NodeId v = in.NodeId(2, n, "head");
      arcs.push_back({u, v, in.Weight(3)});
      continue;
    }
    in.Fail(t[0].column,
            fmt::format("unknown line type '{}'; DIMACS lines start with c, p or a", kind));
  }
  if (!have_problem)
    throw ParseError(path, in.line(), 0, "no problem line 'p sp <nodes> <arcs>' in the file");
  if (arcs.size() != m) {
    throw ParseError(path, in.line(), 0,
                     fmt::format("truncated file: line {} declares {} arcs but {} were found",
                                 problem_line, m, arcs.size()));
  }
  return Graph::Directed(static_cast<NodeId>(n), std::move(arcs), path);
}

void WriteDimacs(const Graph& graph, const std::string& path) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << "c graph written by ggk\np sp " << graph.num_nodes() << ' ' << graph.num_arcs() << '\n';
    internal::WriteArcLines(graph, "a ", out);
  });
}

}  // namespace ggk
