// State bases: GGK, OGK, GLE and DW (and tabular) on a domain's sample graph.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <string>

#include "bindings.h"
#include "ggk/bases/state_basis_factory.h"
#include "ggk/core/error.h"
#include "ggk/core/random.h"

namespace ggk::python {

void BindBases(py::module_& m) {
  py::class_<StateBasis, std::shared_ptr<StateBasis>>(
      m, "StateBasis",
      "p functions on the n states of a domain, evaluated once (the values matrix). Built by "
      "ggk.GeodesicGaussian, ggk.OrdinaryGaussian, ggk.LaplacianEigen and ggk.DiffusionWavelets.")
      .def_property_readonly(
          "type", [](const StateBasis& b) { return ToString(b.type()); },
          "'ggk', 'ogk', 'gle', 'dw' or 'tabular'.")
      .def_property_readonly("num_states", &StateBasis::num_states, "n.")
      .def_property_readonly("num_features", &StateBasis::num_features, "p.")
      .def_property_readonly("values", &StateBasis::values,
                             py::return_value_policy::reference_internal,
                             "The n x p values f_j(s), a view that keeps the basis alive.")
      .def_property_readonly(
          "centers",
          [](const StateBasis& b) {
            return ToNumpy(std::vector<std::int32_t>(b.centers().begin(), b.centers().end()));
          },
          "Kernel centers in feature order (GGK, OGK); empty for GLE and DW.")
      .def(
          "features",
          [](const StateBasis& b,
             const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& states) {
            if (states.ndim() != 1) throw InvalidArgument("features: states must be a 1-d array");
            Eigen::MatrixXd out(states.shape(0), b.num_features());
            for (py::ssize_t i = 0; i < states.shape(0); ++i) {
              const std::int64_t s = states.data()[i];
              if (s < 0 || s >= b.num_states()) {
                throw InvalidArgument(fmt::format(
                    "features: state {} is outside the basis's states [0, {})", s, b.num_states()));
              }
              out.row(i) = b.Row(static_cast<StateId>(s)).transpose();
            }
            return out;
          },
          py::arg("states"), "The len(states) x p feature rows of the given states.");

  m.def(
      "_make_basis",
      [](const std::string& family, const Domain& domain, const Graph& graph, int count,
         double sigma, const std::string& centers, std::uint64_t seed,
         const std::vector<StateId>& center_states, int threads,
         const std::string& dw_construction) {
        BasisOptions options;
        options.type = BasisTypeFromString(family);
        options.num_features = count;
        options.sigma = sigma;
        options.centers.strategy = CenterStrategyFromString(centers);
        options.centers.centers = center_states;
        options.ggk.num_threads = threads;
        options.dw.construction = DiffusionWaveletConstructionFromString(dw_construction);
        options.Validate();
        if (static_cast<int>(graph.num_nodes()) != domain.num_states()) {
          throw InvalidArgument(fmt::format("the graph has {} nodes, the domain {} states",
                                            graph.num_nodes(), domain.num_states()));
        }
        py::gil_scoped_release release;
        // The stream `ggk basis --seed` and trial 0 of `ggk lspi` draw centers from.
        Rng rng = Rng::ForStream(seed, 0, StreamPurpose::kCenters);
        return std::shared_ptr<StateBasis>(CreateStateBasis(options, domain, graph, rng));
      },
      py::arg("family"), py::arg("domain"), py::arg("graph"), py::arg("count"), py::arg("sigma"),
      py::arg("centers"), py::arg("seed"), py::arg("center_states"), py::arg("threads"),
      py::arg("dw_construction") = "qr-tree");
}

}  // namespace ggk::python
