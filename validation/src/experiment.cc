#include "ggk/validation/experiment.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "ggk/core/atomic_file.h"
#include "ggk/core/csv_reader.h"
#include "ggk/core/domain_spec.h"
#include "ggk/core/error.h"
#include "ggk/solvers/exact_solver.h"
#include "ggk/validation/state_table.h"
#include "ggk/validation/tuned_trial.h"

namespace ggk {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

[[noreturn]] void FieldError(const std::string& path, const std::string& field,
                             const std::string& message) {
  throw ParseError(path, 0, 0, fmt::format("field '{}': {}", field, message));
}

template <typename T>
T Get(const json& object, const char* key, const T& fallback, const std::string& path,
      const std::string& where) {
  if (!object.contains(key)) return fallback;
  try {
    return object.at(key).get<T>();
  } catch (const json::exception&) {
    FieldError(path, where + key, fmt::format("has the wrong type ({})", object.at(key).dump()));
  }
}

template <typename T>
std::vector<T> GetList(const json& object, const char* key, const std::vector<T>& fallback,
                       const std::string& path, const std::string& where) {
  if (!object.contains(key)) return fallback;
  const json& value = object.at(key);
  try {
    if (value.is_array()) return value.get<std::vector<T>>();
    return {value.get<T>()};
  } catch (const json::exception&) {
    FieldError(path, where + key,
               fmt::format("must be a number or a list of numbers, not {}", value.dump()));
  }
}

struct Row {
  int trial;
  std::string goal;
  std::string method;
  std::string basis;
  std::string extension;
  double sigma;
  int kernels;
  TrialResult result;
};

constexpr const char* kTrialHeader =
    "trial,goal,method,basis,extension,sigma,kernels,features,mse,fraction_optimal,fraction_"
    "locally_optimal,"
    "iterations,termination,rank,fallback,graph_ms,basis_ms,lspi_ms,total_ms,tuned_sigma,tune_ms";

std::string FormatRow(const Row& r, int num_actions) {
  const PolicyMetrics& m = r.result.metrics;
  return fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.trial,
                     r.goal, r.method, r.basis, r.extension, r.sigma, r.kernels,
                     r.kernels * num_actions, m.mse, m.fraction_optimal, m.fraction_locally_optimal,
                     r.result.lspi_iterations, ToString(r.result.termination), r.result.rank,
                     r.result.fallback_used ? 1 : 0, r.result.graph_ms, r.result.basis_ms,
                     r.result.lspi_ms, r.result.total_ms, r.result.tuned_sigma, r.result.tune_ms);
}

bool SweepsSigma(BasisType type) {
  return type == BasisType::kGeodesicGaussian || type == BasisType::kOrdinaryGaussian;
}

}  // namespace

ExperimentConfig ExperimentConfig::FromFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, 0, "cannot open experiment config (does it exist?)");
  json root;
  try {
    root = json::parse(in);
  } catch (const json::parse_error& e) {
    throw ParseError(path, 0, 0, fmt::format("not valid JSON at byte {}: {}", e.byte, e.what()));
  }
  if (!root.is_object()) throw ParseError(path, 0, 0, "the config must be a JSON object");
  static const std::vector<std::string> kKeys = {"name",  "domain",      "goals",   "gamma",
                                                 "walks", "length",      "trials",  "quick_trials",
                                                 "seed",  "save_states", "methods", "description"};
  for (const auto& [key, value] : root.items()) {
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end()) {
      FieldError(path, key,
                 "is not a config key (allowed: name, domain, goals, gamma, walks, length, trials, "
                 "quick_trials, seed, save_states, methods, description)");
    }
  }
  ExperimentConfig c;
  c.name = Get<std::string>(root, "name", "", path, "");
  if (c.name.empty()) FieldError(path, "name", "is required");
  c.domain = Get<std::string>(root, "domain", "", path, "");
  if (c.domain.empty())
    FieldError(path, "domain", "is required, for example \"maze:../mazes/sutton.txt\"");
  c.base_folder = fs::path(path).parent_path().string();
  c.goals.clear();
  try {
    for (const auto& g : GetList<std::string>(root, "goals", {"absorbing"}, path, ""))
      c.goals.push_back(GoalConventionFromString(g));
  } catch (const InvalidArgument& e) {
    FieldError(path, "goals", e.what());
  }
  c.gamma = Get<double>(root, "gamma", 0.9, path, "");
  if (!(c.gamma >= 0.0 && c.gamma < 1.0))
    FieldError(path, "gamma", fmt::format("{} is outside [0, 1)", c.gamma));
  c.sampling.num_walks = Get<int>(root, "walks", 20, path, "");
  c.sampling.walk_length = Get<int>(root, "length", 300, path, "");
  try {
    c.sampling.Validate();
  } catch (const InvalidArgument& e) {
    FieldError(path, "walks/length", e.what());
  }
  c.trials = Get<int>(root, "trials", 100, path, "");
  c.quick_trials = Get<int>(root, "quick_trials", 5, path, "");
  if (c.trials < 1 || c.quick_trials < 1)
    FieldError(path, "trials", "trials and quick_trials must be >= 1");
  c.seed = Get<std::uint64_t>(root, "seed", 1, path, "");
  c.save_states = Get<bool>(root, "save_states", false, path, "");
  if (!root.contains("methods") || !root["methods"].is_array() || root["methods"].empty()) {
    FieldError(path, "methods", "must be a non-empty list of methods");
  }
  for (std::size_t i = 0; i < root["methods"].size(); ++i) {
    const json& m = root["methods"][i];
    const std::string where = fmt::format("methods[{}].", i);
    if (!m.is_object()) FieldError(path, where, "each method must be a JSON object");
    static const std::vector<std::string> kMethodKeys = {
        "name",           "basis",          "extension",   "centers",         "weights",
        "normalized",     "levels",         "precision",   "solver",          "ridge",
        "form",           "max_iterations", "tune",        "tune_per_kernel", "tune_rounds",
        "tune_shrinkage", "tune_folds",     "tune_starts", "tune_screen",     "tune_min_sigma",
        "tune_max_sigma", "sigma",          "kernels"};
    for (const auto& [key, value] : m.items()) {
      if (std::find(kMethodKeys.begin(), kMethodKeys.end(), key) == kMethodKeys.end()) {
        FieldError(path, where + key,
                   fmt::format("is not a method key (known: {})", fmt::join(kMethodKeys, ", ")));
      }
    }
    MethodSweep sweep;
    try {
      sweep.method.name = Get<std::string>(m, "name", "", path, where);
      if (sweep.method.name.empty()) FieldError(path, where + "name", "is required");
      if (sweep.method.name.find(',') != std::string::npos)
        FieldError(path, where + "name", "must not contain a comma");
      sweep.method.basis.type =
          BasisTypeFromString(Get<std::string>(m, "basis", "ggk", path, where));
      const bool ggk = sweep.method.basis.type == BasisType::kGeodesicGaussian;
      sweep.method.extension = ActionExtensionFromString(
          Get<std::string>(m, "extension", ggk ? "shift" : "copy", path, where));
      sweep.method.basis.centers.strategy =
          CenterStrategyFromString(Get<std::string>(m, "centers", "goals-uniform", path, where));
      sweep.method.weights =
          EdgeWeightsFromString(Get<std::string>(m, "weights", "unit", path, where));
      sweep.method.basis.gle.normalized = Get<bool>(m, "normalized", false, path, where);
      sweep.method.basis.dw.levels = Get<int>(m, "levels", 10, path, where);
      sweep.method.basis.dw.precision = Get<double>(m, "precision", 1e-10, path, where);
      sweep.method.lspi.lstd.solver =
          LinearSolverTypeFromString(Get<std::string>(m, "solver", "dense-qr", path, where));
      sweep.method.lspi.lstd.ridge = Get<double>(m, "ridge", 0.0, path, where);
      sweep.method.lspi.lstd.form =
          LstdFormFromString(Get<std::string>(m, "form", "fixed-point", path, where));
      sweep.method.lspi.max_iterations = Get<int>(m, "max_iterations", 20, path, where);
      sweep.method.lspi.Validate();
      if (m.contains("tune")) {
        sweep.method.tune = true;
        sweep.method.tuning.objective =
            WidthObjectiveFromString(Get<std::string>(m, "tune", "cv-td", path, where));
        sweep.method.tuning.per_kernel = Get<bool>(m, "tune_per_kernel", false, path, where);
        sweep.method.tuning.shrinkage = Get<double>(m, "tune_shrinkage", 0.0, path, where);
        sweep.method.tuning.seed = Get<std::uint64_t>(root, "seed", 1, path, "");
        sweep.method.tune_rounds = Get<int>(m, "tune_rounds", 3, path, where);
        sweep.method.tuning.folds = Get<int>(m, "tune_folds", 5, path, where);
        sweep.method.tuning.starts =
            GetList<double>(m, "tune_starts", sweep.method.tuning.starts, path, where);
        sweep.method.tuning.screen_starts = Get<bool>(m, "tune_screen", true, path, where);
        sweep.method.tuning.min_sigma =
            Get<double>(m, "tune_min_sigma", sweep.method.tuning.min_sigma, path, where);
        sweep.method.tuning.max_sigma =
            Get<double>(m, "tune_max_sigma", sweep.method.tuning.max_sigma, path, where);
        sweep.method.tuning.Validate();
        if (!SweepsSigma(sweep.method.basis.type)) {
          FieldError(path, where + "tune", "width tuning needs basis ggk or ogk");
        }
      }
    } catch (const InvalidArgument& e) {
      FieldError(path, where, e.what());
    }
    sweep.sigmas = SweepsSigma(sweep.method.basis.type)
                       ? GetList<double>(m, "sigma", {5.0}, path, where)
                       : std::vector<double>{0.0};
    for (double s : sweep.sigmas) {
      if (SweepsSigma(sweep.method.basis.type) && !(s > 0.0 && std::isfinite(s))) {
        FieldError(path, where + "sigma", fmt::format("{} must be finite and > 0", s));
      }
    }
    sweep.kernels = GetList<int>(m, "kernels", {10}, path, where);
    for (int k : sweep.kernels) {
      if (k < 1) FieldError(path, where + "kernels", fmt::format("{} must be >= 1", k));
    }
    c.methods.push_back(std::move(sweep));
  }
  return c;
}

std::string ExperimentConfig::CanonicalJson() const {
  json j;
  j["name"] = name;
  j["domain"] = domain;
  std::vector<std::string> goal_names;
  for (auto g : goals) goal_names.push_back(ToString(g));
  j["goals"] = goal_names;
  j["gamma"] = gamma;
  j["walks"] = sampling.num_walks;
  j["length"] = sampling.walk_length;
  j["seed"] = seed;
  j["save_states"] = save_states;
  for (const MethodSweep& m : methods) {
    j["methods"].push_back({{"name", m.method.name},
                            {"basis", ToString(m.method.basis.type)},
                            {"extension", ToString(m.method.extension)},
                            {"centers", ToString(m.method.basis.centers.strategy)},
                            {"weights", ToString(m.method.weights)},
                            {"normalized", m.method.basis.gle.normalized},
                            {"levels", m.method.basis.dw.levels},
                            {"precision", m.method.basis.dw.precision},
                            {"solver", ToString(m.method.lspi.lstd.solver)},
                            {"ridge", m.method.lspi.lstd.ridge},
                            {"form", ToString(m.method.lspi.lstd.form)},
                            {"max_iterations", m.method.lspi.max_iterations},
                            {"tune", m.method.tune ? ToString(m.method.tuning.objective) : ""},
                            {"tune_per_kernel", m.method.tuning.per_kernel},
                            {"tune_shrinkage", m.method.tuning.shrinkage},
                            {"tune_rounds", m.method.tune_rounds},
                            {"tune_folds", m.method.tuning.folds},
                            {"tune_starts", m.method.tuning.starts},
                            {"tune_screen", m.method.tuning.screen_starts},
                            {"tune_min_sigma", m.method.tuning.min_sigma},
                            {"tune_max_sigma", m.method.tuning.max_sigma},
                            {"sigma", m.sigmas},
                            {"kernels", m.kernels}});
  }
  return j.dump(2) + "\n";
}

std::vector<SummaryRow> RunExperiment(const ExperimentConfig& config,
                                      const ExperimentOptions& options) {
  if (options.jobs < 1) throw InvalidArgument(fmt::format("--jobs {} must be >= 1", options.jobs));
  const fs::path out(options.out_folder);
  std::error_code error;
  fs::create_directories(out / "trials", error);
  if (error)
    throw IoError(
        fmt::format("{}: cannot create the output folder ({})", out.string(), error.message()));
  const std::string canonical = config.CanonicalJson();
  const fs::path config_copy = out / "config.json";
  if (fs::exists(config_copy)) {
    std::ifstream in(config_copy);
    std::stringstream existing;
    existing << in.rdbuf();
    if (existing.str() != canonical) {
      throw InvalidArgument(fmt::format(
          "{} holds results of a different config; use another --out folder or delete it",
          out.string()));
    }
  } else {
    WriteFileAtomically(config_copy.string(), [&](std::ostream& o) { o << canonical; });
  }

  // Domains and exact solutions, once per goal convention.
  std::vector<std::unique_ptr<Domain>> domains;
  std::vector<ExactSolution> exact;
  for (GoalConvention g : config.goals) {
    domains.push_back(LoadDomain(config.domain, g, config.base_folder));
    exact.push_back(SolveExactly(domains.back()->TrueMdp(config.gamma), ExactSolverOptions()));
  }
  const int num_actions = domains.front()->num_actions();
  const int trials = options.quick ? config.quick_trials : config.trials;
  const auto trial_file = [&](int t) {
    return (out / "trials" / fmt::format("trial_{:04d}.csv", t)).string();
  };

  std::atomic<int> next{0};
  std::atomic<int> finished{0};
  std::mutex mutex;
  std::exception_ptr failure;
  const auto started = std::chrono::steady_clock::now();
  const auto work = [&] {
    for (int t = next.fetch_add(1); t < trials; t = next.fetch_add(1)) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (failure) return;
      }
      try {
        if (fs::exists(trial_file(t))) {
          ++finished;
          continue;  // resumed: this trial finished in an earlier run
        }
        std::string rows;
        for (std::size_t g = 0; g < domains.size(); ++g) {
          const Domain& domain = *domains[g];
          Rng sampling =
              Rng::ForStream(config.seed, static_cast<std::uint64_t>(t), StreamPurpose::kSampling);
          const SampleSet samples = RandomWalkSampler(config.sampling).Sample(domain, sampling);
          for (const MethodSweep& sweep : config.methods) {
            for (double sigma : sweep.sigmas) {
              for (int kernels : sweep.kernels) {
                MethodSpec method = sweep.method;
                method.basis.sigma = sigma > 0 ? sigma : 5.0;
                method.basis.num_features = kernels;
                TrialResult r;
                if (method.tune) {
                  const TunedTrialResult tuned =
                      RunTunedTrial(method, method.tuning, domain, samples, exact[g], config.gamma,
                                    config.seed, static_cast<std::uint64_t>(t), method.tune_rounds);
                  r = tuned.trial;
                  r.tuned_sigma = tuned.median_sigma();
                  r.tune_ms = tuned.tune_ms;
                } else {
                  r = RunTrial(method, domain, samples, exact[g], config.gamma, config.seed,
                               static_cast<std::uint64_t>(t));
                }
                const std::string goal = ToString(config.goals[g]);
                rows += FormatRow({t, goal, sweep.method.name, ToString(method.basis.type),
                                   ToString(method.extension), sigma, kernels, r},
                                  num_actions);
                if (config.save_states && t == 0) {
                  const std::string label =
                      fmt::format("{}_{}_s{}_p{}", goal, sweep.method.name, sigma, kernels);
                  fs::create_directories(out / "states");
                  WriteStateTable((out / "states" / (label + ".csv")).string(), domain, exact[g],
                                  r.lspi.q, r.lspi.policy);
                }
              }
            }
          }
        }
        WriteFileAtomically(trial_file(t), [&](std::ostream& o) { o << rows; });
        const int done = ++finished;
        if (options.progress) {
          const double seconds =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
          std::lock_guard<std::mutex> lock(mutex);
          std::cerr << fmt::format("{}: trial {} done ({}/{}, {:.1f} s)\n", config.name, t, done,
                                   trials, seconds);
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        return;
      }
    }
  };
  const int jobs = std::min(options.jobs, trials);
  if (jobs == 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (int j = 0; j < jobs; ++j) pool.emplace_back(work);
    for (auto& th : pool) th.join();
  }
  if (failure) std::rethrow_exception(failure);

  // Merge the finished trials in trial order and aggregate.
  std::string merged = std::string(kTrialHeader) + "\n";
  struct Accumulator {
    std::vector<double> mse, optimal, local, total, basis, lspi, tuned, tune;
  };
  std::map<std::tuple<std::string, std::string, double, int>, Accumulator> groups;
  std::vector<std::tuple<std::string, std::string, double, int>> order;
  for (int t = 0; t < trials; ++t) {
    std::ifstream in(trial_file(t));
    std::stringstream text;
    text << in.rdbuf();
    merged += text.str();
    CsvReader reader(trial_file(t));
    while (reader.NextRow()) {
      if (reader.num_fields() != 21)
        reader.Fail(0, "a trial row must have 21 fields; delete the file to rerun it");
      const auto key =
          std::make_tuple(std::string(reader.field(1)), std::string(reader.field(2)),
                          reader.Double(5, "sigma"), static_cast<int>(reader.Int(6, "kernels")));
      if (!groups.count(key)) order.push_back(key);
      Accumulator& a = groups[key];
      a.mse.push_back(reader.Double(8, "mse"));
      a.optimal.push_back(reader.Double(9, "fraction_optimal"));
      a.local.push_back(reader.Double(10, "fraction_locally_optimal"));
      a.basis.push_back(reader.Double(16, "basis_ms"));
      a.lspi.push_back(reader.Double(17, "lspi_ms"));
      a.total.push_back(reader.Double(18, "total_ms"));
      a.tuned.push_back(reader.Double(19, "tuned_sigma"));
      a.tune.push_back(reader.Double(20, "tune_ms"));
    }
  }
  WriteFileAtomically((out / "trials.csv").string(), [&](std::ostream& o) { o << merged; });
  const auto mean = [](const std::vector<double>& x) {
    double s = 0.0;
    for (double v : x) s += v;
    return x.empty() ? 0.0 : s / static_cast<double>(x.size());
  };
  const auto stddev = [&](const std::vector<double>& x) {
    if (x.size() < 2) return 0.0;
    const double m = mean(x);
    double s = 0.0;
    for (double v : x) s += (v - m) * (v - m);
    return std::sqrt(s / static_cast<double>(x.size() - 1));
  };
  std::vector<SummaryRow> summary;
  for (const auto& key : order) {
    const Accumulator& a = groups[key];
    SummaryRow row;
    std::tie(row.goal, row.method, row.sigma, row.kernels) = key;
    row.trials = static_cast<int>(a.mse.size());
    const double root_n = std::sqrt(static_cast<double>(row.trials));
    row.mse_mean = mean(a.mse);
    row.mse_std = stddev(a.mse);
    row.mse_se = row.mse_std / root_n;
    row.optimal_mean = mean(a.optimal);
    row.optimal_std = stddev(a.optimal);
    row.optimal_se = row.optimal_std / root_n;
    row.local_mean = mean(a.local);
    row.total_ms_mean = mean(a.total);
    row.basis_ms_mean = mean(a.basis);
    row.lspi_ms_mean = mean(a.lspi);
    row.tuned_sigma_mean = mean(a.tuned);
    row.tune_ms_mean = mean(a.tune);
    summary.push_back(row);
  }
  WriteFileAtomically((out / "summary.csv").string(), [&](std::ostream& o) {
    o << "goal,method,sigma,kernels,trials,mse_mean,mse_std,mse_se,fraction_optimal_mean,fraction_"
         "optimal_std,"
         "fraction_optimal_se,fraction_locally_optimal_mean,total_ms_mean,basis_ms_mean,lspi_ms_"
         "mean,tuned_sigma_mean,"
         "tune_ms_mean\n";
    for (const SummaryRow& r : summary) {
      o << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.goal, r.method,
                       r.sigma, r.kernels, r.trials, r.mse_mean, r.mse_std, r.mse_se,
                       r.optimal_mean, r.optimal_std, r.optimal_se, r.local_mean, r.total_ms_mean,
                       r.basis_ms_mean, r.lspi_ms_mean, r.tuned_sigma_mean, r.tune_ms_mean);
    }
  });
  return summary;
}

}  // namespace ggk
