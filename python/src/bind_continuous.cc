// Continuous states (paper section 6.2): sample sets of state vectors, the SOM / k-means
// discretisation, and LSPI with the continuous GGK (Eq. 21) or OGK to a model.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cmath>
#include <string>

#include "bindings.h"
#include "ggk/bases/peer_basis_spec.h"
#include "ggk/core/error.h"
#include "ggk/graph/discretization.h"
#include "ggk/graph/graph_method.h"
#include "ggk/solvers/continuous_lspi.h"
#include "ggk/validation/continuous_trial.h"

namespace ggk::python {
namespace {

using PointMatrix = ContinuousKernelBasis::PointMatrix;
using RealArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using IndexArray = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;
using FlagArray = py::array_t<bool, py::array::c_style | py::array::forcecast>;

// A t x d matrix from a 2-d array (or a single state as a 1-d array of d values).
PointMatrix Points(const RealArray& a, int dimension, const char* what) {
  if (a.ndim() == 1 && a.shape(0) == dimension) {
    return Eigen::Map<const PointMatrix>(a.data(), 1, dimension);
  }
  if (a.ndim() != 2 || a.shape(1) != dimension) {
    throw InvalidArgument(
        fmt::format("{} must be a t x {} array (one state per row)", what, dimension));
  }
  PointMatrix m = Eigen::Map<const PointMatrix>(a.data(), a.shape(0), a.shape(1));
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    if (!std::isfinite(m.data()[i]))
      throw InvalidArgument(fmt::format("{}: entry {} is not finite", what, i));
  }
  return m;
}

ContinuousSampleSet FromArrays(const RealArray& s, const IndexArray& a, const RealArray& r,
                               const RealArray& s_next, const FlagArray& terminal,
                               int num_actions) {
  if (s.ndim() != 2 || s_next.ndim() != 2 || s.shape(0) != s_next.shape(0) ||
      s.shape(1) != s_next.shape(1)) {
    throw InvalidArgument(
        "ContinuousSampleSet: s and s_next must be t x d arrays of one shape (one state per row)");
  }
  const py::ssize_t t = s.shape(0);
  for (const auto& [n, name] :
       {std::pair{a.ndim() == 1 ? a.shape(0) : -1, "a"},
        std::pair{r.ndim() == 1 ? r.shape(0) : -1, "r"},
        std::pair{terminal.ndim() == 1 ? terminal.shape(0) : -1, "terminal"}}) {
    if (n != t) {
      throw InvalidArgument(fmt::format(
          "ContinuousSampleSet: {} must be a 1-d array of {} values (one per sample)", name, t));
    }
  }
  const int d = static_cast<int>(s.shape(1));
  std::int64_t largest = -1;
  for (py::ssize_t i = 0; i < t; ++i) largest = std::max(largest, a.data()[i]);
  const std::int64_t m = std::max<std::int64_t>(num_actions, largest + 1);
  if (m < 1 || m > ContinuousSampleSet::kMaxActions) {
    throw InvalidArgument(fmt::format("ContinuousSampleSet: {} actions is outside [1, {}]", m,
                                      ContinuousSampleSet::kMaxActions));
  }
  ContinuousSampleSet out(d, static_cast<int>(m));
  for (py::ssize_t i = 0; i < t; ++i) {
    const std::int64_t action = a.data()[i];
    if (action < 0)
      throw InvalidArgument(
          fmt::format("ContinuousSampleSet: sample {}: action {} < 0", i, action));
    out.Add(Eigen::Map<const Eigen::VectorXd>(s.data() + i * d, d), static_cast<ActionId>(action),
            r.data()[i], Eigen::Map<const Eigen::VectorXd>(s_next.data() + i * d, d),
            terminal.data()[i]);
  }
  return out;
}

// What ggk.lspi_continuous returns: the model and what a report must show about learning.
struct ContinuousRun {
  std::shared_ptr<ContinuousModel> model;  // const in C++; Python only reads it
  int iterations = 0;
  std::string termination;
  std::int64_t rewarded_samples = 0;
  double unreachable_fraction = 0.0;
  int rank = 0;
  double condition_estimate = 0.0;
  bool fallback_used = false;
  std::vector<std::string> flags;
  std::vector<std::string> warnings;
  std::vector<int> centers;
  int components = 0;
  double discretize_ms = 0.0, graph_ms = 0.0, basis_ms = 0.0, lspi_ms = 0.0;
};

ContinuousRun RunOf(const ContinuousLearning& learning) {
  ContinuousRun out;
  out.model = std::const_pointer_cast<ContinuousModel>(learning.model);
  out.iterations = learning.lspi.iterations;
  out.termination = ToString(learning.lspi.termination);
  out.rewarded_samples = learning.rewarded_samples;
  out.unreachable_fraction = learning.unreachable_fraction;
  out.rank = learning.rank;
  out.condition_estimate = learning.condition_estimate;
  out.fallback_used = learning.fallback_used;
  out.flags = learning.flags;
  out.warnings = learning.warnings;
  out.basis_ms = learning.basis_ms;
  out.lspi_ms = learning.lspi_ms;
  return out;
}

Lspi::Options LspiOptionsOf(int max_iterations, const std::string& solver, double ridge,
                            const std::string& form, double rank_tolerance) {
  Lspi::Options lspi;
  lspi.max_iterations = max_iterations;
  lspi.lstd.solver = LinearSolverTypeFromString(solver);
  lspi.lstd.ridge = ridge;
  lspi.lstd.form = LstdFormFromString(form);
  lspi.lstd.rank_tolerance = rank_tolerance;
  lspi.Validate();
  return lspi;
}

}  // namespace

void BindContinuous(py::module_& m) {
  py::class_<ContinuousSampleSet>(
      m, "ContinuousSampleSet",
      "Transitions of a continuous-state environment: s and s_next (t x d), the action, the "
      "reward and whether the step ended the episode (terminal).")
      .def(py::init(&FromArrays), py::kw_only(), py::arg("s"), py::arg("a"), py::arg("r"),
           py::arg("s_next"), py::arg("terminal"), py::arg("num_actions") = 0,
           "From arrays; the number of actions is the largest action + 1, or num_actions when "
           "that is larger (actions the samples never took).")
      .def("__len__", &ContinuousSampleSet::size)
      .def_property_readonly("dimension", &ContinuousSampleSet::dimension, "d.")
      .def_property_readonly("num_actions", &ContinuousSampleSet::num_actions,
                             "m (at least the largest action + 1).")
      .def_property_readonly("s", &ContinuousSampleSet::states, "t x d states (a copy).")
      .def_property_readonly("s_next", &ContinuousSampleSet::next_states,
                             "t x d next states (a copy).")
      .def_property_readonly(
          "a",
          [](const ContinuousSampleSet& x) {
            return ToNumpy(std::vector<std::int32_t>(x.actions().begin(), x.actions().end()));
          },
          "Actions (int32).")
      .def_property_readonly(
          "r",
          [](const ContinuousSampleSet& x) { return ToNumpy(std::vector<double>(x.rewards())); },
          "Rewards.")
      .def_property_readonly(
          "terminal",
          [](const ContinuousSampleSet& x) {
            std::vector<std::uint8_t> v;
            for (std::size_t i = 0; i < x.size(); ++i) v.push_back(x.terminal(i) ? 1 : 0);
            return ToNumpy(std::move(v)).attr("astype")("bool");
          },
          "Whether each step ended its episode (bool).")
      .def("write_csv", &ContinuousSampleSet::WriteCsv, py::arg("path"),
           "Writes s0..,a,r,t0..,terminal (atomically); read_csv reads it back exactly.")
      .def_static("read_csv", &ContinuousSampleSet::ReadCsv, py::arg("path"),
                  py::arg("num_actions") = 0)
      .def("__eq__",
           [](const ContinuousSampleSet& a, const ContinuousSampleSet& b) { return a == b; })
      .def("__repr__", [](const ContinuousSampleSet& x) {
        return fmt::format("<ggk.ContinuousSampleSet of {} samples, {}-d states, {} actions>",
                           x.size(), x.dimension(), x.num_actions());
      });

  py::class_<Discretization>(m, "Discretization", "Units of a SOM or k-means map.")
      .def_readonly("units", &Discretization::units, "k x d unit vectors.")
      .def_readonly("rows", &Discretization::rows, "SOM rows (0 for k-means).")
      .def_readonly("columns", &Discretization::columns, "SOM columns (0 for k-means).")
      .def_readonly("quantization_error", &Discretization::quantization_error,
                    "Mean distance of the points to their nearest unit.")
      .def_readonly("topographic_error", &Discretization::topographic_error,
                    "Share of points whose two nearest units are not neighbours on the map (SOM).")
      .def_readonly("iterations", &Discretization::iterations,
                    "Epochs (SOM) or iterations (k-means).");

  m.def(
      "discretize",
      [](const RealArray& points, const std::string& method, std::uint64_t seed, int threads) {
        if (points.ndim() != 2) throw InvalidArgument("discretize: points must be a t x d array");
        const PointMatrix data = Points(points, static_cast<int>(points.shape(1)), "points");
        DiscretizationOptions options = DiscretizationFromString(method);
        options.seed = seed;
        options.num_threads = threads;
        py::gil_scoped_release release;
        return Discretize(data, options);
      },
      py::arg("points"), py::arg("method") = "som", py::arg("seed") = 1, py::arg("threads") = 1,
      "A self-organising map ('som', 'som:ROWSxCOLUMNS') or k-means ('kmeans:K') of the points; "
      "the default SOM size is 5 sqrt(t) units. Deterministic for any thread count.");

  py::class_<ContinuousKernelBasis, ContinuousBasis, std::shared_ptr<ContinuousKernelBasis>>(
      m, "ContinuousKernels",
      "Kernels on the units of a map, evaluated at any state vector: Eq. 21's geodesic Gaussian "
      "(the Euclidean distance to the nearest unit plus that unit's shortest path to the center "
      "on the unit graph) or the ordinary Gaussian of the Euclidean distance.")
      .def_static(
          "geodesic",
          [](const Graph& graph, const RealArray& units, std::vector<int> centers, double sigma) {
            if (units.ndim() != 2) throw InvalidArgument("units must be a k x d array");
            PointMatrix u = Points(units, static_cast<int>(units.shape(1)), "units");
            py::gil_scoped_release release;
            return std::make_shared<ContinuousKernelBasis>(
                ContinuousKernelBasis::Geodesic(graph, std::move(u), std::move(centers), sigma));
          },
          py::arg("graph"), py::arg("units"), py::arg("centers"), py::arg("sigma"),
          "GGK (Eq. 21) on `units` (k x d) with the unit graph `graph` (k nodes).")
      .def_static(
          "ordinary",
          [](const RealArray& units, std::vector<int> centers, double sigma) {
            if (units.ndim() != 2) throw InvalidArgument("units must be a k x d array");
            PointMatrix u = Points(units, static_cast<int>(units.shape(1)), "units");
            return std::make_shared<ContinuousKernelBasis>(
                ContinuousKernelBasis::Ordinary(std::move(u), std::move(centers), sigma));
          },
          py::arg("units"), py::arg("centers"), py::arg("sigma"),
          "OGK on the center units: exp(-||s - u_c||^2 / (2 sigma^2)).")
      .def_property_readonly("num_features", &ContinuousKernelBasis::num_features, "p.")
      .def_property_readonly("dimension", &ContinuousKernelBasis::dimension, "d.")
      .def_property_readonly("sigma", &ContinuousKernelBasis::sigma, "The width.")
      .def(
          "distances",
          [](const ContinuousKernelBasis& b, const RealArray& states, int threads) {
            const PointMatrix p = Points(states, b.dimension(), "states");
            py::gil_scoped_release release;
            return b.Distances(p, threads);
          },
          py::arg("states"), py::arg("threads") = 1,
          "t x p distances from each state to each center (inf where unreachable).")
      .def(
          "features",
          [](const ContinuousKernelBasis& b, const RealArray& states, int threads) {
            const PointMatrix p = Points(states, b.dimension(), "states");
            py::gil_scoped_release release;
            return b.Features(p, threads);
          },
          py::arg("states"), py::arg("threads") = 1, "t x p kernel values at the states.");

  py::class_<ContinuousModel, std::shared_ptr<ContinuousModel>>(
      m, "ContinuousModel",
      "A learned continuous-state policy: units, unit graph, kernels and weights (the JSON file "
      "of `ggk lspi --model-out`).")
      .def_static(
          "load",
          [](const std::string& path) {
            return std::make_shared<ContinuousModel>(ContinuousModel::FromFile(path));
          },
          py::arg("path"), "Reads a model file (ggk lspi --model-out, ContinuousModel.save).")
      .def("save", &ContinuousModel::WriteFile, py::arg("path"),
           "Writes the model file atomically; load reads it back to the same Q-hat.")
      .def_property_readonly(
          "dimension", [](const ContinuousModel& x) { return x.basis().dimension(); },
          "d, the length of a state vector.")
      .def_property_readonly("num_actions", &ContinuousModel::num_actions, "m.")
      .def_property_readonly("action_names", &ContinuousModel::action_names, "One name per action.")
      .def_property_readonly("state_names", &ContinuousModel::state_names,
                             "One name per state component.")
      .def_property_readonly(
          "basis", [](const ContinuousModel& x) { return x.basis().name(); },
          "'ggk' (Eq. 21), 'ogk', or a peer family: 'fourier', 'tiles', 'poly', 'rbf-grid'.")
      .def_property_readonly(
          "spec", [](const ContinuousModel& x) { return x.basis().Describe(); },
          "The basis with its parameters ('fourier:order=3,coupling=full', 'ggk:sigma=...').")
      .def_property_readonly(
          "sigma",
          [](const ContinuousModel& x) -> py::object {
            if (const ContinuousKernelBasis* k = x.kernel_basis()) return py::float_(k->sigma());
            return py::none();
          },
          "The kernel width (None for a peer basis).")
      .def_property_readonly(
          "units",
          [](const ContinuousModel& x) -> py::object {
            if (const ContinuousKernelBasis* k = x.kernel_basis()) return py::cast(k->units());
            return py::none();
          },
          "k x d unit vectors of the SOM or k-means map (None for a peer basis).")
      .def_property_readonly(
          "centers",
          [](const ContinuousModel& x) -> py::object {
            const ContinuousKernelBasis* k = x.kernel_basis();
            if (k == nullptr) return py::none();
            return ToNumpy(std::vector<std::int32_t>(k->centers().begin(), k->centers().end()));
          },
          "The kernels' units (int32; None for a peer basis).")
      .def_property_readonly("weights", &ContinuousModel::weights,
                             "k = m p weights, index a + j m.")
      .def(
          "features",
          [](const ContinuousModel& x, const RealArray& states, int threads) {
            const PointMatrix p = Points(states, x.basis().dimension(), "states");
            py::gil_scoped_release release;
            return x.basis().Features(p, threads);
          },
          py::arg("states"), py::arg("threads") = 1,
          "The kernels at each state (t x p): Eq. 21's GGK or the OGK on the units.")
      .def(
          "q",
          [](const ContinuousModel& x, const RealArray& states, int threads) {
            const PointMatrix p = Points(states, x.basis().dimension(), "states");
            py::gil_scoped_release release;
            return x.QValues(p, threads);
          },
          py::arg("states"), py::arg("threads") = 1, "Q-hat at each state: t x num_actions.")
      .def(
          "act",
          [](const ContinuousModel& x, const RealArray& states, int threads) {
            const PointMatrix p = Points(states, x.basis().dimension(), "states");
            std::vector<ActionId> greedy;
            {
              py::gil_scoped_release release;
              greedy = ContinuousLspi::Greedy(x.QValues(p, threads));
            }
            return ToNumpy(std::vector<std::int32_t>(greedy.begin(), greedy.end()));
          },
          py::arg("states"), py::arg("threads") = 1,
          "The greedy action at each state (ties: the lowest index), as `ggk policy`.");

  py::class_<ContinuousRun>(m, "ContinuousResult",
                            "What ggk.lspi_continuous returns: the model and the run's numerics.")
      .def_readonly("model", &ContinuousRun::model, "The learned ContinuousModel.")
      .def_readonly("iterations", &ContinuousRun::iterations, "LSPI iterations.")
      .def_readonly("termination", &ContinuousRun::termination,
                    "'converged', 'policy-cycle' or 'max-iterations'.")
      .def_readonly("rewarded_samples", &ContinuousRun::rewarded_samples,
                    "Samples with a non-zero reward (0: Q-hat can only be 0; flagged).")
      .def_readonly("unreachable_fraction", &ContinuousRun::unreachable_fraction,
                    "Share of (unit, center) pairs without a path on the unit graph (GGK).")
      .def_readonly("rank", &ContinuousRun::rank, "LSTD-Q's rank in the last iteration.")
      .def_readonly("condition_estimate", &ContinuousRun::condition_estimate,
                    "LSTD-Q's condition estimate in the last iteration.")
      .def_readonly("fallback_used", &ContinuousRun::fallback_used,
                    "Whether a solve fell back to the minimum-norm solution.")
      .def_readonly(
          "flags", &ContinuousRun::flags,
          "Diagnostic flags (ill-conditioned, rank-deficient, no-reward, graph-disconnected).")
      .def_readonly("warnings", &ContinuousRun::warnings, "One sentence per flag.")
      .def_readonly("centers", &ContinuousRun::centers, "The kernels' units.")
      .def_readonly("components", &ContinuousRun::components,
                    "Connected components of the unit graph.")
      .def_readonly("discretize_ms", &ContinuousRun::discretize_ms, "Time of the SOM or k-means.")
      .def_readonly("graph_ms", &ContinuousRun::graph_ms, "Time of the unit graph.")
      .def_readonly("basis_ms", &ContinuousRun::basis_ms, "Time of the features.")
      .def_readonly("lspi_ms", &ContinuousRun::lspi_ms, "Time of LSPI.");

  m.def(
      "_lspi_continuous",
      [](const ContinuousSampleSet& samples, const std::string& basis, int kernels, double sigma,
         const std::string& discretize, std::uint64_t seed, double gamma, int max_iterations,
         const std::string& solver, double ridge, const std::string& form, double rank_tolerance,
         int threads, const std::vector<std::string>& action_names,
         const std::vector<std::string>& state_names, const std::vector<double>& state_scale,
         const std::string& graph_method) {
        const GraphMethod graph = GraphMethod::Parse(graph_method);
        if (graph.kind != GraphMethod::Kind::kNaive && graph.kind != GraphMethod::Kind::kSplit) {
          throw InvalidArgument(
              fmt::format("graph_method '{}': continuous states' unit graphs take naive or split",
                          graph_method));
        }
        const bool peer = PeerBasisSpec::IsPeerSpec(basis);
        if (basis != "ggk" && basis != "ogk" && !peer) {
          throw InvalidArgument(fmt::format(
              "basis '{}': continuous states take ggk (Eq. 21) or ogk, the kernels on units, a "
              "peer basis spec (fourier, tiles, poly, rbf-grid) or a basis object",
              basis));
        }
        CheckGamma(gamma);
        ContinuousMethodSpec method;
        if (peer) {
          method.peer = PeerBasisSpec::Parse(basis);
          method.basis = method.peer.type;
          method.name = method.peer.ToString();
        } else {
          method.name = basis == "ggk" ? "GGK" : "OGK";
          method.basis = BasisTypeFromString(basis);
        }
        method.kernels = kernels;
        method.sigma = sigma;
        method.lspi = LspiOptionsOf(max_iterations, solver, ridge, form, rank_tolerance);
        method.num_threads = threads;
        ContinuousPipelineOptions options;
        options.discretize = discretize;
        options.split_units = graph.kind == GraphMethod::Kind::kSplit;
        options.seed = seed;
        options.gamma = gamma;
        options.action_names = action_names;
        options.state_names = state_names;
        options.state_scale = Eigen::Map<const Eigen::VectorXd>(
            state_scale.data(), static_cast<Eigen::Index>(state_scale.size()));
        ContinuousPipelineResult r;
        {
          py::gil_scoped_release release;
          r = LearnContinuousFromSamples(samples, method, options);
        }
        ContinuousRun out = RunOf(r.learning);
        out.centers = r.centers;
        out.components = r.units.components;
        out.discretize_ms = r.units.discretize_ms;
        out.graph_ms = r.units.graph_ms;
        return out;
      },
      py::arg("samples"), py::arg("basis"), py::arg("kernels"), py::arg("sigma"),
      py::arg("discretize"), py::arg("seed"), py::arg("gamma"), py::arg("max_iterations"),
      py::arg("solver"), py::arg("ridge"), py::arg("form"), py::arg("rank_tolerance"),
      py::arg("threads"), py::arg("action_names"), py::arg("state_names"), py::arg("state_scale"),
      py::arg("graph_method"));

  m.def(
      "_lspi_with_basis",
      [](const ContinuousSampleSet& samples, std::shared_ptr<ContinuousBasis> basis, double gamma,
         int max_iterations, const std::string& solver, double ridge, const std::string& form,
         double rank_tolerance, int threads, std::vector<std::string> action_names,
         std::vector<std::string> state_names) {
        CheckGamma(gamma);
        const Lspi::Options lspi =
            LspiOptionsOf(max_iterations, solver, ridge, form, rank_tolerance);
        if (basis->dimension() != samples.dimension()) {
          throw InvalidArgument(
              fmt::format("the basis takes {}-dimensional states, the samples "
                          "have {}",
                          basis->dimension(), samples.dimension()));
        }
        if (action_names.empty()) {
          for (ActionId a = 0; a < samples.num_actions(); ++a)
            action_names.push_back(fmt::format("a{}", a));
        }
        if (state_names.empty()) {
          for (int k = 0; k < samples.dimension(); ++k)
            state_names.push_back(fmt::format("s{}", k));
        }
        ContinuousLearning learning;
        {
          py::gil_scoped_release release;
          learning = LearnWithBasis(samples, std::move(basis), lspi, threads, gamma,
                                    std::move(action_names), std::move(state_names));
        }
        return RunOf(learning);
      },
      py::arg("samples"), py::arg("basis"), py::arg("gamma"), py::arg("max_iterations"),
      py::arg("solver"), py::arg("ridge"), py::arg("form"), py::arg("rank_tolerance"),
      py::arg("threads"), py::arg("action_names"), py::arg("state_names"));
}

}  // namespace ggk::python
