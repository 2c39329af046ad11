// LSPI on a finite domain (the same run as `ggk lspi`), the Ceres width tuner (`ggk tune`) and
// experiment configs (`ggk experiment`).

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cmath>
#include <string>

#include "bindings.h"
#include "ggk/core/error.h"
#include "ggk/core/stopwatch.h"
#include "ggk/solvers/exact_solver.h"
#include "ggk/validation/experiment.h"
#include "ggk/validation/tuned_trial.h"

namespace ggk::python {
namespace {

// What ggk.lspi returns: the fields of `ggk lspi --json`, with the weights, Q-hat and the policy.
struct LspiRun {
  std::string method;
  Eigen::VectorXd weights;
  Eigen::MatrixXd q;
  std::vector<std::int32_t> policy;
  int iterations = 0;
  std::string termination;
  double mse = 0.0;
  double fraction_optimal = 0.0;
  double fraction_locally_optimal = 0.0;
  double fraction_optimal_ceiling = 1.0;
  double success_rate = NAN;
  int test_starts = 0;
  int rank = 0;
  bool fallback_used = false;
  double condition_estimate = NAN;
  // The back-end of the last iteration (auto resolved), A's non-zeros, the features never sampled
  // and the basis' stored entries, as in `ggk lspi --json`.
  std::string solver;
  std::int64_t nnz = 0;
  int unsampled_features = 0;
  std::int64_t basis_nonzeros = 0;
  double max_abs_weight = 0.0;
  std::vector<std::string> flags;
  std::vector<std::string> warnings;
  double graph_ms = 0.0, basis_ms = 0.0, lspi_ms = 0.0, total_ms = 0.0;
  py::list history;
  // Tuned runs only.
  std::vector<double> sigmas;
  double objective_before = NAN, objective_after = NAN;
  int rounds = 0, evaluations = 0;
  double tune_ms = 0.0;
  // policy-value with per_kernel only.
  bool refined = false;
  double refined_score = NAN;
  std::vector<double> refined_sigmas;
};

LspiRun Describe(const TrialResult& r, const std::string& name) {
  LspiRun out;
  out.method = name;
  out.weights = r.lspi.weights;
  out.q = r.lspi.q;
  out.policy.assign(r.lspi.policy.begin(), r.lspi.policy.end());
  out.iterations = r.lspi_iterations;
  out.termination = ToString(r.termination);
  out.mse = r.metrics.mse;
  out.fraction_optimal = r.metrics.fraction_optimal;
  out.fraction_locally_optimal = r.metrics.fraction_locally_optimal;
  out.fraction_optimal_ceiling = r.metrics.fraction_optimal_ceiling;
  out.success_rate = r.metrics.success_rate;
  out.test_starts = r.metrics.test_starts;
  out.rank = r.rank;
  out.fallback_used = r.fallback_used;
  out.condition_estimate = r.condition;
  if (!r.history.empty()) {
    out.solver = ToString(r.history.back().lstd.solver);
    out.nnz = r.history.back().lstd.nnz;
    out.unsampled_features = r.history.back().lstd.unsampled_features;
  }
  out.basis_nonzeros = r.basis_nonzeros;
  out.max_abs_weight = r.max_abs_weight;
  out.flags = r.flags;
  out.warnings = r.warnings;
  out.graph_ms = r.graph_ms;
  out.basis_ms = r.basis_ms;
  out.lspi_ms = r.lspi_ms;
  out.total_ms = r.total_ms;
  return out;
}

void FillHistory(const TrialResult& r, LspiRun* out) {
  for (std::size_t i = 0; i < r.history.size(); ++i) {
    const Lspi::Iteration& it = r.history[i];
    py::dict d;
    d["iteration"] = i + 1;
    d["weight_change"] = it.weight_change;
    d["policy_changes"] = it.policy_changes;
    d["condition_estimate"] = it.lstd.condition_estimate;
    d["rank"] = it.lstd.rank;
    d["fallback_used"] = it.lstd.fallback_used;
    if (i < r.iteration_metrics.size()) {
      d["mse"] = r.iteration_metrics[i].mse;
      d["fraction_optimal"] = r.iteration_metrics[i].fraction_optimal;
    }
    out->history.append(std::move(d));
  }
}

void SetLspiOptions(MethodSpec* method, int max_iterations, const std::string& solver, double ridge,
                    const std::string& form, double rank_tolerance) {
  method->lspi.max_iterations = max_iterations;
  method->lspi.lstd.solver = LinearSolverTypeFromString(solver);
  method->lspi.lstd.ridge = ridge;
  method->lspi.lstd.form = LstdFormFromString(form);
  method->lspi.lstd.rank_tolerance = rank_tolerance;
  method->lspi.Validate();
  method->basis.Validate();
}

py::dict SummaryRowDict(const SummaryRow& r) {
  py::dict d;
  d["goal"] = r.goal;
  d["method"] = r.method;
  d["sigma"] = r.sigma;
  d["kernels"] = r.kernels;
  d["trials"] = r.trials;
  for (const SummaryMetric& metric : SummaryMetrics()) {
    const MetricSummary& s = r.*metric.summary;
    const std::string name = metric.name;
    for (const auto& [suffix, value] :
         {std::pair{"_mean", s.mean}, std::pair{"_std", s.std}, std::pair{"_se", s.se},
          std::pair{"_median", s.median}, std::pair{"_p10", s.p10}, std::pair{"_p90", s.p90}}) {
      d[py::str(name + suffix)] = value;
    }
  }
  d["flagged"] = r.flagged;
  d["total_ms_mean"] = r.total_ms_mean;
  d["basis_ms_mean"] = r.basis_ms_mean;
  d["lspi_ms_mean"] = r.lspi_ms_mean;
  d["tuned_sigma_mean"] = r.tuned_sigma_mean;
  d["tune_ms_mean"] = r.tune_ms_mean;
  return d;
}

}  // namespace

void BindLearning(py::module_& m) {
  py::class_<LspiRun>(m, "LspiResult",
                      "What ggk.lspi and ggk.tune return: the fields of `ggk lspi --json` "
                      "(metrics against the exact solution, diagnostics, times) with the weights, "
                      "Q-hat and the greedy policy.")
      .def_readonly("method", &LspiRun::method, "The method's name ('ggk', \"GGK'\", ...).")
      .def_readonly("weights", &LspiRun::weights, "k = m p weights, index a + j m (Eq. 14).")
      .def_readonly("q", &LspiRun::q, "Q-hat(s, a), n x m; -inf where a is not allowed.")
      .def_property_readonly(
          "policy", [](const LspiRun& r) { return ToNumpy(std::vector<std::int32_t>(r.policy)); },
          "The greedy action of each state (int32), -1 where none is allowed.")
      .def_readonly("iterations", &LspiRun::iterations, "LSPI iterations.")
      .def_readonly("termination", &LspiRun::termination,
                    "'converged', 'policy-cycle' or 'max-iterations'.")
      .def_readonly("mse", &LspiRun::mse, "Mean of (V-hat - V*)^2 over the scored states.")
      .def_readonly("fraction_optimal", &LspiRun::fraction_optimal,
                    "Share of non-goal states whose greedy policy reaches a goal in d(s) steps.")
      .def_readonly("fraction_locally_optimal", &LspiRun::fraction_locally_optimal,
                    "Share of non-goal states whose action is optimal.")
      .def_readonly("fraction_optimal_ceiling", &LspiRun::fraction_optimal_ceiling,
                    "The best fraction_optimal any policy can score (below 1 when some states "
                    "cannot reach a goal).")
      .def_readonly("success_rate", &LspiRun::success_rate,
                    "The domain's policy test (the arm: the share of its starts from which the "
                    "policy reaches the goal); nan for mazes.")
      .def_readonly("test_starts", &LspiRun::test_starts, "Starts of that test (0 for mazes).")
      .def_readonly("rank", &LspiRun::rank, "LSTD-Q's rank in the last iteration.")
      .def_readonly("fallback_used", &LspiRun::fallback_used,
                    "Whether a solve fell back to the minimum-norm solution.")
      .def_readonly("condition_estimate", &LspiRun::condition_estimate,
                    "LSTD-Q's condition estimate in the last iteration (nan when not computed).")
      .def_readonly("solver", &LspiRun::solver,
                    "The LSTD-Q back-end that ran in the last iteration (solver='auto' resolved).")
      .def_readonly("nnz", &LspiRun::nnz, "Stored non-zeros of LSTD-Q's A in the last iteration.")
      .def_readonly("unsampled_features", &LspiRun::unsampled_features,
                    "Features never sampled (empty rows of A) in the last iteration.")
      .def_readonly("basis_nonzeros", &LspiRun::basis_nonzeros,
                    "Stored entries of the state basis (n p dense; the non-zeros if sparse).")
      .def_readonly("max_abs_weight", &LspiRun::max_abs_weight, "The largest |weight|.")
      .def_readonly("flags", &LspiRun::flags,
                    "Diagnostic flags (ill-conditioned, rank-deficient, q-out-of-range, ...).")
      .def_readonly("warnings", &LspiRun::warnings, "One sentence per flag or domain warning.")
      .def_readonly("graph_ms", &LspiRun::graph_ms, "Time of the sample graph.")
      .def_readonly("basis_ms", &LspiRun::basis_ms,
                    "Time of the basis (the shortest-path searches included).")
      .def_readonly("lspi_ms", &LspiRun::lspi_ms, "Time of LSPI.")
      .def_readonly("total_ms", &LspiRun::total_ms, "Time of the whole run.")
      .def_readonly("history", &LspiRun::history,
                    "With history=True: one dict per iteration (weight_change, policy_changes, "
                    "condition_estimate, rank, mse, fraction_optimal).")
      .def_readonly("sigmas", &LspiRun::sigmas, "ggk.tune: the tuned widths (one or p).")
      .def_readonly("objective_before", &LspiRun::objective_before,
                    "ggk.tune: the objective at the start.")
      .def_readonly("objective_after", &LspiRun::objective_after,
                    "ggk.tune: the objective at the end.")
      .def_readonly("rounds", &LspiRun::rounds, "ggk.tune: tuning rounds.")
      .def_readonly("evaluations", &LspiRun::evaluations, "ggk.tune: objective evaluations.")
      .def_readonly("tune_ms", &LspiRun::tune_ms, "ggk.tune: tuning time.")
      .def_readonly(
          "refined", &LspiRun::refined,
          "ggk.tune, policy-value with per_kernel: whether the Ceres refinement was kept.")
      .def_readonly("refined_score", &LspiRun::refined_score,
                    "ggk.tune, policy-value with per_kernel: the refined widths' score (NaN "
                    "otherwise).")
      .def_readonly("refined_sigmas", &LspiRun::refined_sigmas,
                    "ggk.tune, policy-value with per_kernel: the refined widths, kept or not.")
      .def("__repr__", [](const LspiRun& r) {
        return fmt::format(
            "<ggk.LspiResult {}: {} iterations ({}), mse {:.4g}, fraction optimal {:.3f}{}>",
            r.method, r.iterations, r.termination, r.mse, r.fraction_optimal,
            r.flags.empty() ? "" : ", flagged");
      });

  m.def(
      "_lspi",
      [](const Domain& domain, const SampleSet& samples, const std::string& basis, int kernels,
         double sigma, std::uint64_t seed, const std::string& centers, const std::string& extension,
         double gamma, int max_iterations, const std::string& solver, double ridge,
         const std::string& form, double rank_tolerance, bool history, double support) {
        CheckGamma(gamma);
        MethodSpec method =
            MethodForBasis(basis, kernels, sigma, centers, extension, domain.num_states());
        if (support > 0.0) method.basis.support = support;
        SetLspiOptions(&method, max_iterations, solver, ridge, form, rank_tolerance);
        method.score_iterations = history;
        TrialResult r;
        {
          py::gil_scoped_release release;
          const ExactSolution exact = SolveExactly(domain.TrueMdp(gamma), ExactSolverOptions());
          r = RunTrial(method, domain, samples, exact, gamma, seed, 0);
        }
        LspiRun out = Describe(r, method.name);
        if (history) FillHistory(r, &out);
        return out;
      },
      py::arg("domain"), py::arg("samples"), py::arg("basis"), py::arg("kernels"), py::arg("sigma"),
      py::arg("seed"), py::arg("centers"), py::arg("extension"), py::arg("gamma"),
      py::arg("max_iterations"), py::arg("solver"), py::arg("ridge"), py::arg("form"),
      py::arg("rank_tolerance"), py::arg("history"), py::arg("support"));

  m.def(
      "_time_lspi_in_cpp",
      [](const Domain& domain, const SampleSet& samples, const std::string& basis, int kernels,
         double sigma, std::uint64_t seed, double gamma, int repetitions) {
        CheckGamma(gamma);
        if (repetitions < 1) throw InvalidArgument("repetitions must be >= 1");
        const MethodSpec method =
            MethodForBasis(basis, kernels, sigma, "", "", domain.num_states());
        std::vector<double> ms;
        py::gil_scoped_release release;
        for (int i = 0; i < repetitions; ++i) {
          // The work of one ggk.lspi call, timed inside C++: the exact solution and the trial.
          const Stopwatch watch;
          const ExactSolution exact = SolveExactly(domain.TrueMdp(gamma), ExactSolverOptions());
          const TrialResult r = RunTrial(method, domain, samples, exact, gamma, seed, 0);
          ms.push_back(watch.ElapsedMs());
          if (r.lspi_iterations < 1) throw InternalError("LSPI ran no iteration");
        }
        return ms;
      },
      py::arg("domain"), py::arg("samples"), py::arg("basis"), py::arg("kernels"), py::arg("sigma"),
      py::arg("seed"), py::arg("gamma"), py::arg("repetitions"),
      "Benchmarks only (benchmarks/python): the milliseconds of `repetitions` runs of what one "
      "ggk.lspi call does, timed in C++ without the binding.");

  m.def(
      "_tune",
      [](const Domain& domain, const SampleSet& samples, const std::string& basis, int kernels,
         double sigma, std::uint64_t seed, const std::string& objective, int rounds,
         bool per_kernel, double shrinkage, int folds, const std::vector<double>& starts,
         bool all_starts, double min_sigma, double max_sigma, double gamma,
         const std::string& refine_objective, double support) {
        CheckGamma(gamma);
        if (basis != "ggk" && basis != "ogk")
          throw InvalidArgument(
              fmt::format("tune: basis '{}' has no width (use ggk or ogk)", basis));
        MethodSpec method = MethodForBasis(basis, kernels, sigma, "", "", domain.num_states());
        if (support > 0.0) method.basis.support = support;
        method.basis.Validate();
        WidthTuner::Options tuning;
        tuning.objective = WidthObjectiveFromString(objective);
        tuning.per_kernel = per_kernel;
        tuning.refine_objective = WidthObjectiveFromString(refine_objective);
        tuning.shrinkage = shrinkage;
        tuning.folds = folds;
        tuning.starts = starts;
        tuning.screen_starts = !all_starts;
        tuning.min_sigma = min_sigma;
        tuning.max_sigma = max_sigma;
        tuning.seed = seed;
        tuning.Validate();
        if (rounds < 1) throw InvalidArgument(fmt::format("rounds = {} must be >= 1", rounds));
        TunedTrialResult r;
        {
          py::gil_scoped_release release;
          const ExactSolution exact = SolveExactly(domain.TrueMdp(gamma), ExactSolverOptions());
          r = RunTunedTrial(method, tuning, domain, samples, exact, gamma, seed, 0, rounds);
        }
        LspiRun out = Describe(r.trial, method.name);
        out.sigmas = r.sigmas;
        out.objective_before = r.objective_before;
        out.objective_after = r.objective_after;
        out.rounds = r.rounds;
        out.evaluations = r.evaluations;
        out.tune_ms = r.tune_ms;
        out.refined = r.refined;
        out.refined_score = r.refined_score;
        out.refined_sigmas = r.refined_sigmas;
        return out;
      },
      py::arg("domain"), py::arg("samples"), py::arg("basis"), py::arg("kernels"), py::arg("sigma"),
      py::arg("seed"), py::arg("objective"), py::arg("rounds"), py::arg("per_kernel"),
      py::arg("shrinkage"), py::arg("folds"), py::arg("starts"), py::arg("all_starts"),
      py::arg("min_sigma"), py::arg("max_sigma"), py::arg("gamma"), py::arg("refine_objective"),
      py::arg("support"));

  m.def(
      "run_experiment",
      [](const std::string& config_path, int jobs, const std::string& out, bool quick) {
        const ExperimentConfig config = ExperimentConfig::FromFile(config_path);
        ExperimentOptions options;
        options.out_folder = out.empty() ? "results/" + config.name : out;
        options.jobs = jobs;
        options.quick = quick;
        std::vector<SummaryRow> rows;
        {
          py::gil_scoped_release release;
          rows = RunExperiment(config, options);
        }
        py::list list;
        for (const SummaryRow& r : rows) list.append(SummaryRowDict(r));
        return list;
      },
      py::arg("config_path"), py::arg("jobs") = 2, py::arg("out") = "", py::arg("quick") = false,
      "Runs (or resumes) an experiment config as `ggk experiment CONFIG --jobs J --out OUT`; "
      "writes trials.csv and summary.csv into `out` (default results/<name>) and returns the "
      "summary rows as dicts (the columns of summary.csv). The tables do not depend on `jobs`.");
}

}  // namespace ggk::python
