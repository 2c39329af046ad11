// Finite domains (mazes, the robot arm), their exact solution and transition samples.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <string>

#include "bindings.h"
#include "ggk/core/domain.h"
#include "ggk/core/error.h"
#include "ggk/core/mdp.h"
#include "ggk/core/random.h"
#include "ggk/core/random_walk_sampler.h"
#include "ggk/core/sample_set.h"
#include "ggk/domains/domain_spec.h"
#include "ggk/solvers/exact_solver.h"

namespace ggk::python {
namespace {

// A policy as int32 ids, -1 where no action is allowed (kNoAction).
py::array_t<std::int32_t> PolicyArray(const std::vector<ActionId>& policy) {
  std::vector<std::int32_t> out(policy.begin(), policy.end());
  return ToNumpy(std::move(out));
}

template <typename T>
std::vector<T> Column(const py::array_t<T, py::array::c_style | py::array::forcecast>& a,
                      const char* name, py::ssize_t n) {
  if (a.ndim() != 1 || a.shape(0) != n) {
    throw InvalidArgument(
        fmt::format("SampleSet: {} must be a 1-d array of {} values, not shape {}", name, n,
                    a.ndim() == 1 ? std::to_string(a.shape(0)) : "nd"));
  }
  return std::vector<T>(a.data(), a.data() + n);
}

SampleSet SamplesFromArrays(
    const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& s,
    const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& a,
    const py::array_t<double, py::array::c_style | py::array::forcecast>& r,
    const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& s_next,
    const py::array_t<bool, py::array::c_style | py::array::forcecast>& absorbing) {
  if (s.ndim() != 1) throw InvalidArgument("SampleSet: s must be a 1-d array");
  const py::ssize_t n = s.shape(0);
  const auto ss = Column(s, "s", n);
  const auto aa = Column(a, "a", n);
  const auto rr = Column(r, "r", n);
  const auto nn = Column(s_next, "s_next", n);
  const auto tt = Column(absorbing, "absorbing", n);
  std::vector<Sample> samples(static_cast<std::size_t>(n));
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto fits = [&](std::int64_t v) { return v >= 0 && v <= 2147483647; };
    if (!fits(ss[i]) || !fits(aa[i]) || !fits(nn[i])) {
      throw InvalidArgument(
          fmt::format("SampleSet: sample {}: s = {}, a = {}, s_next = {} must be ids in [0, 2^31)",
                      i, ss[i], aa[i], nn[i]));
    }
    if (!std::isfinite(rr[i]))
      throw InvalidArgument(fmt::format("SampleSet: sample {}: r = {} is not finite", i, rr[i]));
    samples[i] = {static_cast<StateId>(ss[i]), static_cast<ActionId>(aa[i]), rr[i],
                  static_cast<StateId>(nn[i]), tt[i]};
  }
  return SampleSet(std::move(samples));
}

}  // namespace

void BindDomains(py::module_& m) {
  py::class_<Domain, std::shared_ptr<Domain>>(
      m, "Domain",
      "A finite MDP with a true model: a maze or the robot arm (ggk.load_maze, ggk.load_domain).")
      .def_property_readonly("name", &Domain::name, "The file the domain was read from.")
      .def_property_readonly("num_states", &Domain::num_states, "n.")
      .def_property_readonly("num_actions", &Domain::num_actions, "m.")
      .def_property_readonly(
          "goals",
          [](const Domain& d) {
            return ToNumpy(std::vector<std::int32_t>(d.goals().begin(), d.goals().end()));
          },
          "Goal states, ascending (int32 array).")
      .def_property_readonly(
          "goal_convention", [](const Domain& d) { return ToString(d.goal_convention()); },
          "'absorbing' or 'continuing' (docs/notation.md).")
      .def_property_readonly(
          "action_names",
          [](const Domain& d) {
            std::vector<std::string> names;
            for (ActionId a = 0; a < d.num_actions(); ++a) names.push_back(d.ActionName(a));
            return names;
          },
          "One name per action (mazes: up, down, left, right).")
      .def_property_readonly("coordinate_names", &Domain::CoordinateNames,
                             "Names of the coordinate columns (x, y for mazes).")
      .def(
          "coordinates",
          [](const Domain& d) {
            Eigen::MatrixXd c(d.num_states(), d.coordinate_dimension());
            for (StateId s = 0; s < d.num_states(); ++s) c.row(s) = d.Coordinates(s).transpose();
            return c;
          },
          "The n x dimension array of state coordinates (x, y cells for mazes, 1-based; joint "
          "angles in degrees for the arm).")
      .def("is_goal", &Domain::IsGoal, py::arg("state"))
      .def("allowed_actions", &Domain::AllowedActions, py::arg("state"),
           "The actions allowed in `state`, ascending.")
      .def(
          "distance_to_goal",
          [](const Domain& d) {
            const auto dist = d.DistanceToGoal();
            return ToNumpy(std::vector<std::int32_t>(dist.begin(), dist.end()));
          },
          "Shortest number of moves from each state to a goal on the true dynamics (-1: none).")
      .def(
          "true_model",
          [](const Domain& d) {
            // gamma only enters Mdp's validation; the model itself does not depend on it.
            const Mdp mdp = d.TrueMdp(0.9);
            py::list transitions;
            for (ActionId a = 0; a < mdp.num_actions(); ++a) transitions.append(mdp.transitions(a));
            Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> allowed(mdp.num_states(),
                                                                        mdp.num_actions());
            for (StateId s = 0; s < mdp.num_states(); ++s) {
              for (ActionId a = 0; a < mdp.num_actions(); ++a) allowed(s, a) = mdp.is_allowed(s, a);
            }
            return py::make_tuple(transitions, mdp.rewards(), allowed);
          },
          "The true model for exact methods: (P, R, allowed) with P a list of m scipy.sparse "
          "CSR matrices P_a(s, s'), R the n x m expected rewards and allowed the n x m mask. "
          "States without an allowed action are terminal.")
      .def("__repr__", [](const Domain& d) {
        return fmt::format("<ggk.Domain {}: {} states, {} actions, {} goals ({})>", d.name(),
                           d.num_states(), d.num_actions(), d.goals().size(),
                           ToString(d.goal_convention()));
      });

  m.def(
      "load_domain",
      [](const std::string& spec, const std::string& goal) -> std::shared_ptr<Domain> {
        return LoadDomain(spec, GoalConventionFromString(goal));
      },
      py::arg("spec"), py::arg("goal") = "absorbing",
      "Loads 'maze:PATH' (a maze file) or 'arm:PATH' (an arm geometry) under the goal "
      "convention 'absorbing' or 'continuing'. Raises OSError for a missing file and ValueError "
      "for a bad one.");

  py::class_<ExactSolution>(m, "Solution", "V*, Q* and the optimal policy of a domain.")
      .def_readonly("v", &ExactSolution::v, "V*(s), length n (0 in terminal states).")
      .def_readonly("q", &ExactSolution::q, "Q*(s, a), n x m; -inf where a is not allowed.")
      .def_property_readonly(
          "policy", [](const ExactSolution& e) { return PolicyArray(e.policy); },
          "The lowest-index optimal action of each state (int32), -1 in terminal states.");

  m.def(
      "solve",
      [](const Domain& domain, double gamma, const std::string& method, double tolerance) {
        CheckGamma(gamma);
        ExactSolverOptions options;
        options.method = ExactMethodFromString(method);
        options.tolerance = tolerance;
        py::gil_scoped_release release;
        return SolveExactly(domain.TrueMdp(gamma), options);
      },
      py::arg("domain"), py::arg("gamma") = 0.9, py::arg("method") = "vi",
      py::arg("tolerance") = 1e-12,
      "The exact solution on the domain's true model: value iteration ('vi', default) or policy "
      "iteration ('pi'), as `ggk solve`.");

  py::class_<SampleSet>(m, "SampleSet",
                        "Transition samples {s, a, r, s_next, absorbing} of a finite domain.")
      .def(py::init(&SamplesFromArrays), py::kw_only(), py::arg("s"), py::arg("a"), py::arg("r"),
           py::arg("s_next"), py::arg("absorbing"),
           "Samples from equal-length 1-d arrays (ids >= 0, finite rewards). Checked against a "
           "domain where one is used (ggk.lspi, Graph.from_samples).")
      .def("__len__", &SampleSet::size)
      .def_property_readonly(
          "s",
          [](const SampleSet& x) {
            std::vector<std::int32_t> v;
            for (const Sample& e : x) v.push_back(e.s);
            return ToNumpy(std::move(v));
          },
          "States (int32, a copy).")
      .def_property_readonly(
          "a",
          [](const SampleSet& x) {
            std::vector<std::int32_t> v;
            for (const Sample& e : x) v.push_back(e.a);
            return ToNumpy(std::move(v));
          },
          "Actions (int32).")
      .def_property_readonly(
          "r",
          [](const SampleSet& x) {
            std::vector<double> v;
            for (const Sample& e : x) v.push_back(e.r);
            return ToNumpy(std::move(v));
          },
          "Rewards.")
      .def_property_readonly(
          "s_next",
          [](const SampleSet& x) {
            std::vector<std::int32_t> v;
            for (const Sample& e : x) v.push_back(e.s_next);
            return ToNumpy(std::move(v));
          },
          "Next states (int32).")
      .def_property_readonly(
          "absorbing",
          [](const SampleSet& x) {
            std::vector<std::uint8_t> v;
            for (const Sample& e : x) v.push_back(e.absorbing ? 1 : 0);
            return ToNumpy(std::move(v)).attr("astype")("bool");
          },
          "Whether each step entered an absorbing goal (bool).")
      .def("write_csv", &SampleSet::WriteCsv, py::arg("path"),
           "Writes the CSV file ggk sample writes (atomically); read_csv reads it back exactly.")
      .def_static(
          "read_csv",
          [](const std::string& path, const Domain* domain) {
            return SampleSet::ReadCsv(path, domain);
          },
          py::arg("path"), py::arg("domain") = nullptr,
          "Reads a sample CSV (s,a,r,s_next,absorbing); with a domain every sample is checked "
          "against it.")
      .def("__eq__", [](const SampleSet& a, const SampleSet& b) { return a == b; })
      .def("__repr__", [](const SampleSet& x) {
        return fmt::format("<ggk.SampleSet of {} samples>", x.size());
      });

  m.def(
      "sample",
      [](const Domain& domain, int walks, int length, std::uint64_t seed) {
        RandomWalkSampler::Options options;
        options.num_walks = walks;
        options.walk_length = length;
        options.Validate();
        py::gil_scoped_release release;
        Rng rng = Rng::ForStream(seed, 0, StreamPurpose::kSampling);
        return RandomWalkSampler(options).Sample(domain, rng);
      },
      py::arg("domain"), py::arg("walks") = 20, py::arg("length") = 300, py::arg("seed") = 1,
      "The paper's protocol: `walks` random walks of `length` transitions, uniform starts and "
      "actions; the same samples as `ggk sample --walks W --length L --seed S`.");
}

}  // namespace ggk::python
