// The experiment scheduler: checks the config against its domain, then runs or resumes trials in
// parallel; the config, trial rows and summary live in their own files.

#include "ggk/validation/experiment.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <new>
#include <optional>
#include <thread>
#include <utility>

#include "ggk/core/atomic_file.h"
#include "ggk/core/error.h"
#include "ggk/core/stopwatch.h"
#include "ggk/domains/domain_spec.h"
#include "ggk/domains/state_space_domain.h"
#include "ggk/domains/true_model_memory.h"
#include "ggk/solvers/exact_solver.h"
#include "ggk/validation/continuous_trial.h"
#include "ggk/validation/grid_reference.h"
#include "ggk/validation/policy_error_record.h"
#include "ggk/validation/state_table.h"
#include "ggk/validation/trial_queue.h"
#include "ggk/validation/tuned_trial.h"
#include "ggk/validation/tuning_comparison.h"

namespace ggk {
namespace {

namespace fs = std::filesystem;

// Rules that need the domain: every p and explicit center fits its states.
void CheckAgainstDomain(const ExperimentConfig& config, const Domain& domain) {
  const int n = domain.num_states();
  for (std::size_t i = 0; i < config.methods.size(); ++i) {
    const MethodSweep& m = config.methods[i];
    if (m.method.basis.type == BasisType::kTabular) continue;
    for (int p : m.kernels) {
      if (p > n) {
        throw InvalidArgument(
            fmt::format("config '{}': methods[{}].kernels: {} is more than the {} states of {}",
                        config.name, i, p, n, config.domain));
      }
    }
    for (StateId c : m.method.basis.centers.centers) {
      if (c >= n) {
        throw InvalidArgument(
            fmt::format("config '{}': methods[{}].center_states: state {} does not exist ({} has "
                        "states 0 to {})",
                        config.name, i, c, config.domain, n - 1));
      }
    }
  }
}

// Rules that need the continuous domains: a test to run, and every p within the units.
void CheckContinuousConfig(const ExperimentConfig& config, const ContinuousDomain& domain,
                           const ContinuousDomain& test) {
  if (test.test_protocol() == nullptr) {
    throw InvalidArgument(fmt::format(
        "config '{}': the test domain {} has no test start (its file gives no \"start\")",
        config.name, config.test_domain));
  }
  if (test.dimension() != domain.dimension() || test.num_actions() != domain.num_actions()) {
    throw InvalidArgument(
        fmt::format("config '{}': {} and its test domain {} differ in states or "
                    "actions",
                    config.name, config.domain, config.test_domain));
  }
  const std::size_t samples =
      static_cast<std::size_t>(config.sampling.num_walks) * config.sampling.walk_length;
  const int units = UnitCount(DiscretizationFromString(config.discretize), samples);
  for (std::size_t i = 0; i < config.methods.size(); ++i) {
    for (int p : config.methods[i].kernels) {
      if (p > units) {
        throw InvalidArgument(
            fmt::format("config '{}': methods[{}].kernels: {} is more than the {} units of {}",
                        config.name, i, p, units, config.discretize));
      }
    }
  }
}

// config.json: the first run writes it; later runs must bring the same config (trial counts may
// differ) and then record theirs.
void CheckOrWriteConfig(const ExperimentConfig& config, const fs::path& out) {
  const fs::path saved = out / "config.json";
  std::error_code error;
  if (fs::exists(saved, error)) {
    ExperimentConfig existing;
    try {
      existing = ExperimentConfig::FromFile(saved.string());
    } catch (const ParseError& e) {
      throw InvalidArgument(fmt::format(
          "{} holds a config.json that does not load ({}); use another --out folder or delete it",
          out.string(), e.what()));
    }
    if (existing.CanonicalJson(false) != config.CanonicalJson(false)) {
      throw InvalidArgument(fmt::format(
          "{} holds results of a different config; use another --out folder or delete it",
          out.string()));
    }
  }
  const std::string canonical = config.CanonicalJson();
  WriteFileAtomically(saved.string(), [&](std::ostream& o) { o << canonical; });
}

// Before the exact solutions: the domains with their solutions, one per goal convention, and the
// largest trial times the trials that run side by side.
void CheckExperimentMemory(const ExperimentConfig& config, const Domain& domain,
                           const ExperimentOptions& options) {
  const double n = domain.num_states();
  const int m = domain.num_actions();
  const double samples =
      static_cast<double>(config.sampling.num_walks) * config.sampling.walk_length;
  MemoryEstimate largest;
  for (const MethodSweep& sweep : config.methods) {
    for (int kernels : sweep.kernels) {
      MethodSpec method = sweep.method;
      method.basis.num_features = std::max(kernels, 1);
      MemoryEstimate trial = TrialMemory(method, n, m, samples, domain.coordinate_dimension());
      if (trial.bytes() > largest.bytes()) largest = std::move(trial);
    }
  }
  const int side_by_side = std::min(options.jobs, std::max(config.trials, 1));
  MemoryEstimate memory;
  memory.Add(TrueModelMemory(domain), static_cast<double>(config.goals.size()))
      .Add(largest, side_by_side);
  memory.Check(
      fmt::format("the experiment ({} trial(s) side by side, the largest method's)", side_by_side));
}

}  // namespace

std::vector<SummaryRow> RunExperiment(const ExperimentConfig& config,
                                      const ExperimentOptions& options) {
  if (options.jobs < 1 || options.jobs > ExperimentOptions::kMaxJobs) {
    throw InvalidArgument(
        fmt::format("--jobs {} is outside 1 to {}", options.jobs, ExperimentOptions::kMaxJobs));
  }
  // Domains and exact solutions, once per goal convention (continuous domains: the training and
  // test domains); nothing is written before the config has passed every check.
  std::vector<std::unique_ptr<Domain>> domains;
  std::vector<ExactSolution> exact;
  std::unique_ptr<ContinuousDomain> continuous;
  std::unique_ptr<ContinuousDomain> continuous_test;
  std::optional<ReferenceValues> reference;
  if (config.continuous()) {
    continuous = LoadContinuousDomain(config.domain, "", config.simulator);
    continuous_test = LoadContinuousDomain(config.test_domain, "", config.simulator);
    CheckContinuousConfig(config, *continuous, *continuous_test);
    reference = ConfigReference(config, *continuous, std::max(1, options.jobs));
  } else {
    for (GoalConvention g : config.goals) {
      domains.push_back(LoadDomain(config.domain, g));
      if (domains.back()->goal_convention() != g) {
        throw InvalidArgument(fmt::format(
            "config '{}': {} has {} goals only (its reward states end nothing); set goals to "
            "[\"{}\"]",
            config.name, config.domain, ToString(domains.back()->goal_convention()),
            ToString(domains.back()->goal_convention())));
      }
      CheckAgainstDomain(config, *domains.back());
      if (domains.size() == 1) CheckExperimentMemory(config, *domains.back(), options);
      exact.push_back(SolveExactly(domains.back()->TrueMdp(config.gamma), ExactSolverOptions()));
    }
    GGK_CHECK(!domains.empty());
  }

  const fs::path out(options.out_folder);
  LocalTrialQueue local_queue;
  TrialQueue& queue = options.queue != nullptr ? *options.queue : local_queue;
  std::mutex mutex;  // serialises progress calls and guards `failure`
  const auto report = [&](const ExperimentEvent& event) {
    if (!options.progress) return;
    std::lock_guard<std::mutex> lock(mutex);
    options.progress(event);
  };
  // The folder, config.json and the clean-up of killed runs, in one process before any trial.
  queue.Setup([&] {
    std::error_code error;
    fs::create_directories(out / "trials", error);
    if (error) {
      throw IoError(
          fmt::format("{}: cannot create the output folder ({})", out.string(), error.message()));
    }
    CheckOrWriteConfig(config, out);
    int stale = 0;
    for (const fs::path& folder : {out, out / "trials", out / "states", out / "trajectories"})
      stale += RemoveStaleTemporaryFiles(folder.string());
    if (stale > 0) {
      ExperimentEvent event;
      event.kind = ExperimentEvent::Kind::kStaleFilesRemoved;
      event.count = stale;
      report(event);
    }
  });

  const int trials = options.quick ? config.quick_trials : config.trials;
  const int rows_per_trial = static_cast<int>(config.RunsPerTrial());
  const auto trial_file = [&](int t) {
    return (out / "trials" / fmt::format("trial_{:04d}.csv", t)).string();
  };
  // With policy_errors, a trial's errors file is written before its trial file, so a kept trial
  // file has one; a trial whose errors file is missing or malformed runs again.
  const auto errors_file = [&](int t) {
    return (out / "trials" / fmt::format("errors_{:04d}.csv", t)).string();
  };
  const int max_states = domains.empty() ? 0 : domains.front()->num_states();
  const auto kept_errors =
      [&](int t, std::string* reason) -> std::optional<std::vector<PolicyErrorRecord>> {
    std::error_code missing;
    if (!fs::is_regular_file(errors_file(t), missing)) {
      *reason = "its errors file is missing";
      return std::nullopt;
    }
    try {
      std::vector<PolicyErrorRecord> rows = ReadPolicyErrorFile(errors_file(t), max_states);
      for (const PolicyErrorRecord& r : rows) {
        if (r.trial != t) {
          *reason = fmt::format("its errors file holds a row of trial {}", r.trial);
          return std::nullopt;
        }
      }
      if (static_cast<int>(rows.size()) != rows_per_trial) {
        *reason = fmt::format("its errors file has {} rows where the config makes {}", rows.size(),
                              rows_per_trial);
        return std::nullopt;
      }
      return rows;
    } catch (const ParseError& e) {
      *reason = e.what();
      return std::nullopt;
    }
  };

  // Each trial's rows, kept or computed; merged after the run without reading the files again.
  std::vector<std::vector<TrialRecord>> trial_rows(static_cast<std::size_t>(trials));
  std::vector<std::vector<PolicyErrorRecord>> error_rows(static_cast<std::size_t>(trials));
  // Which trials this process holds rows of; the merging process reads the others' files.
  std::vector<char> have(static_cast<std::size_t>(trials), 0);
  std::atomic<int> done{0};
  std::exception_ptr failure;
  const auto failed = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return failure != nullptr;
  };
  const Stopwatch started;
  const auto seconds = [&] { return started.ElapsedSeconds(); };
  const auto work = [&] {
    for (std::optional<int> next = queue.Next(); next && !failed(); next = queue.Next()) {
      const int t = *next;
      try {
        std::string reason;
        if (auto kept = ReadCompleteTrialFile(trial_file(t), t, rows_per_trial, &reason)) {
          std::optional<std::vector<PolicyErrorRecord>> errors;
          if (!config.policy_errors || (errors = kept_errors(t, &reason))) {
            trial_rows[static_cast<std::size_t>(t)] = std::move(*kept);
            if (errors) error_rows[static_cast<std::size_t>(t)] = std::move(*errors);
            have[static_cast<std::size_t>(t)] = 1;
            queue.Finished(t, true);
            report({ExperimentEvent::Kind::kTrialKept, t, ++done, trials, 0, seconds(), ""});
            continue;
          }
        }
        if (reason != "missing") {
          report({ExperimentEvent::Kind::kTrialIncomplete, t, done.load(), trials, 0, seconds(),
                  reason});
        }
        std::vector<TrialRecord> records;
        std::vector<PolicyErrorRecord> errors;
        // Learning curves: each budget learns from the first `budget` walks of the trial's
        // stream; per-state files, trajectories and policy errors come from the largest.
        const std::vector<int> budgets = config.WalkBudgets();
        const int largest = *std::max_element(budgets.begin(), budgets.end());
        for (const int budget : budgets) {
          const std::size_t first = records.size();
          ExperimentConfig at_budget = config;
          at_budget.sampling.num_walks = budget;
          const bool keep_files = budget == largest;
          if (continuous) {
            std::vector<TrialRecord> part = RunContinuousTrial(
                at_budget, *continuous, *continuous_test, t,
                keep_files ? out.string() : std::string(), reference ? &*reference : nullptr);
            records.insert(records.end(), part.begin(), part.end());
          }
          for (std::size_t g = 0; g < domains.size(); ++g) {
            const Domain& domain = *domains[g];
            const std::string goal = ToString(config.goals[g]);
            Rng sampling = Rng::ForStream(config.seed, static_cast<std::uint64_t>(t),
                                          StreamPurpose::kSampling);
            const SampleSet samples =
                RandomWalkSampler(at_budget.sampling).Sample(domain, sampling);
            for (const MethodSweep& sweep : config.methods) {
              for (double sigma : sweep.sigmas) {
                for (int kernels : sweep.kernels) {
                  MethodSpec method = sweep.method;
                  method.basis.sigma = sigma > 0 ? sigma : 5.0;
                  method.basis.num_features = std::max(kernels, 1);
                  const TrialResult r =
                      method.tune ? RunTunedTrial(method, method.tuning, domain, samples, exact[g],
                                                  config.gamma, config.seed,
                                                  static_cast<std::uint64_t>(t), method.tune_rounds)
                                        .trial
                                  : RunTrial(method, domain, samples, exact[g], config.gamma,
                                             config.seed, static_cast<std::uint64_t>(t));
                  // A peer basis' p follows from its parameters: the kernels column holds it.
                  const int p = PeerBasisSpec::IsPeer(method.basis.type)
                                    ? r.num_features / domain.num_actions()
                                    : kernels;
                  records.push_back(TrialRecord::Of(t, goal, method, sigma, p, r));
                  if (config.policy_errors && keep_files) {
                    errors.push_back(
                        PolicyErrorRecord::Of(t, goal, method.name, sigma, kernels, r.metrics));
                  }
                  if (config.save_states && t == 0 && keep_files) {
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
          for (std::size_t i = first; i < records.size(); ++i) records[i].walks = budget;
        }
        if (config.policy_errors) {
          WriteFileAtomically(errors_file(t), [&](std::ostream& o) {
            o << PolicyErrorHeader() << "\n";
            for (const PolicyErrorRecord& r : errors) o << FormatPolicyErrorRecord(r);
          });
        }
        WriteFileAtomically(trial_file(t), [&](std::ostream& o) {
          o << TrialHeader() << "\n";
          for (const TrialRecord& r : records) o << FormatTrialRecord(r);
        });
        trial_rows[static_cast<std::size_t>(t)] = std::move(records);
        error_rows[static_cast<std::size_t>(t)] = std::move(errors);
        have[static_cast<std::size_t>(t)] = 1;
        queue.Finished(t, false);
        report({ExperimentEvent::Kind::kTrialFinished, t, ++done, trials, 0, seconds(), ""});
      } catch (...) {
        const std::exception_ptr error = std::current_exception();
        {
          std::lock_guard<std::mutex> lock(mutex);
          if (failure) return;
          failure = error;
        }
        const auto [message, status] = FailureOf(error);
        queue.Fail(fmt::format("trial {}: {}", t, message), status);
        return;
      }
    }
  };
  queue.Start(trials);
  const int jobs = std::max(1, std::min(options.jobs, trials));
  if (jobs == 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (int j = 0; j < jobs; ++j) pool.emplace_back(work);
    for (auto& th : pool) th.join();
  }
  if (failure) {
    // The other processes learn of it through the queue; this process's error is the one to
    // report here.
    try {
      queue.Finish();
    } catch (const Error&) {
    }
    std::rethrow_exception(failure);
  }
  if (!queue.Finish()) return {};

  // Trials other processes ran: their files, complete, on the shared output folder.
  for (int t = 0; t < trials; ++t) {
    if (have[static_cast<std::size_t>(t)]) continue;
    std::string reason;
    std::optional<std::vector<TrialRecord>> rows =
        ReadCompleteTrialFile(trial_file(t), t, rows_per_trial, &reason);
    std::optional<std::vector<PolicyErrorRecord>> errors;
    if (rows && config.policy_errors && !(errors = kept_errors(t, &reason))) rows.reset();
    if (!rows) {
      throw IoError(fmt::format(
          "{}: trial {} ran in another process but its file is not complete here ({}); the "
          "output folder must be one file system that every process sees (docs/distributed.md)",
          trial_file(t), t, reason));
    }
    trial_rows[static_cast<std::size_t>(t)] = std::move(*rows);
    if (errors) error_rows[static_cast<std::size_t>(t)] = std::move(*errors);
  }

  // Merge the finished trials in trial order and aggregate.
  std::vector<TrialRecord> records;
  for (const std::vector<TrialRecord>& rows : trial_rows)
    records.insert(records.end(), rows.begin(), rows.end());
  WriteFileAtomically((out / "trials.csv").string(), [&](std::ostream& o) {
    o << TrialHeader() << "\n";
    for (const TrialRecord& r : records) o << FormatTrialRecord(r);
  });
  if (config.policy_errors) {
    std::vector<PolicyErrorRecord> errors;
    for (std::vector<PolicyErrorRecord>& rows : error_rows)
      errors.insert(errors.end(), std::make_move_iterator(rows.begin()),
                    std::make_move_iterator(rows.end()));
    std::map<std::string, const Domain*> by_goal;
    for (std::size_t g = 0; g < domains.size(); ++g)
      by_goal[ToString(config.goals[g])] = domains[g].get();
    WritePolicyErrorMap((out / "policy_errors.csv").string(), errors, by_goal);
  }
  const std::vector<SummaryRow> summary = Summarize(records);
  WriteFileAtomically((out / "summary.csv").string(),
                      [&](std::ostream& o) { o << SummaryCsv(summary); });
  const std::vector<TuningComparison> tuning = CompareTunedWithGrid(config, summary, records);
  if (!tuning.empty()) {
    WriteFileAtomically((out / "tuning.csv").string(),
                        [&](std::ostream& o) { o << TuningComparisonCsv(tuning); });
  }
  return summary;
}

}  // namespace ggk
