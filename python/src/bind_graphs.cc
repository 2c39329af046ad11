// Graphs (CSR) and the shortest-path engines.

#include <pybind11/stl.h>

#include <string>

#include "bindings.h"
#include "ggk/core/error.h"
#include "ggk/graph/graph.h"
#include "ggk/graph/graph_file.h"
#include "ggk/graph/sample_graph.h"
#include "ggk/graph/shortest_path_engine.h"

namespace ggk::python {
namespace {

using IndexArray = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;
using RealArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// A read-only numpy view of one CSR array; `owner` (the Graph's Python object) is kept alive by
// the array's base, so the view never dangles.
template <typename T>
py::array_t<T> View(const std::vector<T>& v, py::handle owner) {
  py::array_t<T> a({static_cast<py::ssize_t>(v.size())}, {static_cast<py::ssize_t>(sizeof(T))},
                   v.data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

Graph FromCsr(std::int64_t num_nodes, const IndexArray& indptr, const IndexArray& indices,
              const RealArray& data) {
  if (num_nodes < 0 || num_nodes >= static_cast<std::int64_t>(kNoNode)) {
    throw InvalidArgument(fmt::format("Graph: {} nodes is outside [0, 2^32 - 1)", num_nodes));
  }
  if (indptr.ndim() != 1 || indptr.shape(0) != num_nodes + 1) {
    throw InvalidArgument(
        fmt::format("Graph: indptr must have num_nodes + 1 = {} entries", num_nodes + 1));
  }
  if (indices.ndim() != 1 || data.ndim() != 1 || indices.shape(0) != data.shape(0)) {
    throw InvalidArgument("Graph: indices and data must be 1-d arrays of one length");
  }
  const std::int64_t* p = indptr.data();
  const std::int64_t nnz = indices.shape(0);
  if (p[0] != 0 || p[num_nodes] != nnz) {
    throw InvalidArgument(fmt::format(
        "Graph: indptr must start at 0 and end at the number of entries {} (it runs {} .. {})", nnz,
        p[0], p[num_nodes]));
  }
  std::vector<Arc> arcs;
  arcs.reserve(static_cast<std::size_t>(nnz));
  for (std::int64_t u = 0; u < num_nodes; ++u) {
    if (p[u + 1] < p[u]) {
      throw InvalidArgument(
          fmt::format("Graph: indptr decreases at row {} ({} then {})", u, p[u], p[u + 1]));
    }
    for (std::int64_t k = p[u]; k < p[u + 1]; ++k) {
      const std::int64_t v = indices.data()[k];
      if (v < 0 || v >= num_nodes) {
        throw InvalidArgument(
            fmt::format("Graph: entry ({}, {}) names a column outside [0, {})", u, v, num_nodes));
      }
      arcs.push_back({static_cast<NodeId>(u), static_cast<NodeId>(v), data.data()[k]});
    }
  }
  // Graph::Directed checks the weights (finite, >= 0) and names the offending arc.
  return Graph::Directed(static_cast<NodeId>(num_nodes), std::move(arcs), "scipy matrix");
}

}  // namespace

void BindGraphs(py::module_& m) {
  py::class_<Graph>(m, "Graph",
                    "A directed graph in CSR form with 32-bit node ids and double weights. "
                    "Build one with Graph.from_scipy, Graph.from_samples or Graph.read.")
      .def_static("_from_csr", &FromCsr, py::arg("num_nodes"), py::arg("indptr"),
                  py::arg("indices"), py::arg("data"),
                  "From CSR arrays (row u's arcs u -> indices[indptr[u]:indptr[u+1]]); self-loops "
                  "dropped, parallel arcs merged with the smallest weight.")
      .def_static(
          "from_samples",
          [](const SampleSet& samples, StateId num_states, bool directed) {
            return BuildSampleGraph(samples, num_states, directed);
          },
          py::arg("samples"), py::arg("num_states"), py::arg("directed") = false,
          "The sample graph of paper section 3.2: one node per state, an edge of weight 1 for "
          "every observed transition s -> s_next (s != s_next), both directions unless "
          "`directed`.")
      .def_static("read", &ReadGraphFile, py::arg("path"),
                  "Reads a Matrix Market (.mtx) or DIMACS (.gr) file, as `ggk sp --graph`.")
      .def("write", &WriteGraphFile, py::arg("path"),
           "Writes .mtx or .gr (by extension), atomically; Graph.read reads it back.")
      .def_property_readonly("num_nodes", &Graph::num_nodes, "Number of nodes.")
      .def_property_readonly("num_arcs", &Graph::num_arcs,
                             "Number of arcs (an undirected edge counts twice).")
      .def_property_readonly("has_unit_weights", &Graph::has_unit_weights,
                             "True when every weight is 1 (the bfs engine applies).")
      .def("is_symmetric", &Graph::is_symmetric)
      .def_property_readonly(
          "offsets",
          [](py::object self) { return View(self.cast<const Graph&>().offsets(), self); },
          "CSR row offsets (uint32, read-only view; it keeps the graph alive).")
      .def_property_readonly(
          "heads", [](py::object self) { return View(self.cast<const Graph&>().heads(), self); },
          "CSR column indices (uint32, read-only view).")
      .def_property_readonly(
          "weights",
          [](py::object self) { return View(self.cast<const Graph&>().weights(), self); },
          "CSR weights (float64, read-only view).")
      .def("__eq__", [](const Graph& a, const Graph& b) { return a == b; })
      .def("__repr__", [](const Graph& g) {
        return fmt::format("<ggk.Graph: {} nodes, {} arcs>", g.num_nodes(), g.num_arcs());
      });

  m.def(
      "shortest_paths",
      [](const Graph& graph, const IndexArray& sources, const std::string& engine, int threads,
         int landmarks) {
        if (sources.ndim() != 1) throw InvalidArgument("shortest_paths: sources must be 1-d");
        std::vector<NodeId> ids;
        for (py::ssize_t i = 0; i < sources.shape(0); ++i) {
          const std::int64_t s = sources.data()[i];
          if (s < 0 || s >= static_cast<std::int64_t>(graph.num_nodes())) {
            throw InvalidArgument(
                fmt::format("shortest_paths: source {} is outside the graph's nodes [0, {})", s,
                            graph.num_nodes()));
          }
          ids.push_back(static_cast<NodeId>(s));
        }
        ShortestPathEngine::Options options;
        options.algorithm = ShortestPathAlgorithmFromString(engine);
        options.num_threads = threads;
        options.landmarks.num_landmarks = landmarks;
        options.Validate();
        std::vector<double> data;
        {
          py::gil_scoped_release release;
          const auto prepared = ShortestPathEngine::Create(graph, options);
          data = prepared->ManyToAll(ids).ReleaseData();
        }
        return ToNumpy(std::move(data), {static_cast<py::ssize_t>(ids.size()),
                                         static_cast<py::ssize_t>(graph.num_nodes())});
      },
      py::arg("graph"), py::arg("sources"), py::arg("engine") = "binary", py::arg("threads") = 0,
      py::arg("landmarks") = 16,
      "Distances from each source to every node: a len(sources) x num_nodes float64 array, inf "
      "where unreachable. Engines: naive, binary, binary-lazy, fibonacci, alt (landmarks), bfs "
      "(unit weights), radix (integer weights), bidirectional, bidirectional-alt; all give "
      "identical distances. threads = 0 uses every core; the result "
      "does not depend on it. The GIL is released during the search.");
}

}  // namespace ggk::python
