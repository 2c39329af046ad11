// ggk experiment and ggk reproduce: run experiment configs (trials in parallel, resumable).

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "command.h"
#include "flag_checks.h"
#include "ggk/core/atomic_file.h"
#include "ggk/core/error.h"
#include "ggk/validation/experiment.h"
#include "ggk/validation/tuning_benchmark.h"
#include "ggk/validation/tuning_comparison.h"
#include "mpi_session.h"
#if GGK_HAVE_MPI
#include "mpi_trial_queue.h"
#endif

namespace ggk::cli {
namespace {

namespace fs = std::filesystem;

struct ExperimentFlags {
  std::string config;
  std::string name;
  std::string out;
  std::string data;
  int jobs = 1;
  bool quick = false;
  bool keys = false;
  double rank_timeout = 120.0;
};

// The data folder next to the binary: <folder of ggk>/../share/ggk/data (installed, or the build
// tree's link to the sources' data/).
std::string DefaultDataFolder() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path data = exe.parent_path().parent_path() / "share" / "ggk" / "data";
    if (fs::is_directory(data / "experiments", error)) return data.string();
  }
  throw InvalidArgument(
      "cannot find ggk's data folder (expected next to the binary in ../share/ggk/data); give "
      "it with --data, for example --data data in a checkout");
}

// A name of `ggk reproduce`: the configs it runs, named in `configs` or every config in
// <data>/experiments/<name>/ (`folder`; `writer` names the script that writes that folder, if
// one does), and whether `all` runs it (the paper's figures do; the studies beyond them run by
// name).
struct Reproduction {
  std::string name;
  std::vector<std::string> configs;
  bool in_all = true;
  bool folder = false;
  std::string writer;
};

// In the order `all` runs them: the width study first, so the paper's headline comparison
// (Figures 8-9) is the last table printed.
const std::vector<Reproduction>& Reproductions() {
  static const std::vector<Reproduction> table = {
      // name, configs, in `all`, a folder of configs, the script that writes the folder
      {"sensitivity", {"sensitivity-sutton", "sensitivity-three_room"}, true, false, ""},
      {"fig1-4", {"fig1-4"}, true, false, ""},
      {"fig6-7", {"fig6-7-sutton", "fig6-7-three_room"}, true, false, ""},
      {"fig8-9", {"fig8-9-sutton", "fig8-9-three_room"}, true, false, ""},
      {"fig8-9-cutoffs", {"fig8-9-sutton-cutoffs", "fig8-9-three_room-cutoffs"}, false, false, ""},
      {"fig10", {"fig8-9-sutton", "fig8-9-three_room"}, true, false, ""},
      {"arm", {"fig11-13-arm", "fig11-13-arm-band"}, true, false, ""},
      {"arm-sweep", {"arm-sweep"}, false, false, ""},
      {"khepera", {"fig14-19-khepera"}, true, false, ""},
      {"khepera-sensitivity", {}, false, true, ""},
      {"khepera-factorial", {}, false, true, "scripts/khepera-factorial"},
      {"tuning", {}, false, true, "data/tuning/generate"},
      {"classic", {}, false, true, ""},
      {"noise", {}, false, true, "scripts/noise-configs"},
      {"bases", {}, false, true, "scripts/bases-configs"},
  };
  return table;
}

// Every config in <data>/experiments/<r.name>/, by name, sorted.
std::vector<std::string> ConfigsIn(const std::string& data, const Reproduction& r) {
  std::vector<std::string> names;
  std::error_code error;
  const fs::path folder = fs::path(data) / "experiments" / r.name;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    if (it->path().extension() == ".json")
      names.push_back(r.name + "/" + it->path().stem().string());
  }
  if (names.empty()) {
    throw InvalidArgument(fmt::format("{}: no configs (*.json) there{}", folder.string(),
                                      r.writer.empty() ? "" : "; " + r.writer + " writes them"));
  }
  std::sort(names.begin(), names.end());
  return names;
}

// The benchmark's distribution per half, tuned method and p; written beside the layouts' results.
void ReportTuningBenchmark(const std::vector<TuningBenchmarkRow>& rows, const fs::path& folder,
                           const std::string& suffix) {
  const std::vector<TuningBenchmarkSummary> summary = SummarizeTuningBenchmark(rows);
  std::cout << fmt::format(
      "\nwidth-selection benchmark: share of the best grid width's fraction of optimal states\n"
      "  {:<8} {:<10} {:>4} {:>7} {:>10} {:>17} {:<12} {:>12} {:>10} {:<20} {:>9} {:>10} "
      "{:>13}\n",
      "half", "method", "p", "layouts", "mean share", "95% interval", "mean >= 95%", "median share",
      "min share", "(layout)", "below 80%", "LSPI runs", "tuned optimal");
  for (const TuningBenchmarkSummary& s : summary) {
    std::cout << fmt::format(
        "  {:<8} {:<10} {:>4} {:>7} {:>9.1f}% {:>17} {:<12} {:>11.1f}% {:>9.1f}% {:<20} {:>9} "
        "{:>10.1f} {:>13.3f}\n",
        s.split, s.method, s.kernels, s.layouts, 100.0 * s.mean_share,
        std::isnan(s.share_low)
            ? std::string("-")
            : fmt::format("[{:.1f}, {:.1f}]%", 100.0 * s.share_low, 100.0 * s.share_high),
        s.mean_verdict, 100.0 * s.median_share, 100.0 * s.min_share, s.worst_layout, s.below_80,
        s.mean_lspi_runs, s.mean_tuned_optimal);
  }
  WriteFileAtomically((folder / ("benchmark" + suffix + ".csv")).string(),
                      [&](std::ostream& o) { o << TuningBenchmarkCsv(rows); });
  WriteFileAtomically((folder / ("benchmark-summary" + suffix + ".csv")).string(),
                      [&](std::ostream& o) { o << TuningBenchmarkSummaryCsv(summary); });
  std::cout << fmt::format(
      "  per layout in {}/benchmark{}.csv, this table in benchmark-summary{}.csv\n",
      folder.string(), suffix, suffix);
}

void PrintTable(const ExperimentConfig& config, const std::vector<SummaryRow>& rows) {
  // One line per method and width: means over the kernel sweep, and the largest p.
  std::cout << fmt::format("\n{} ({} trials of {} walks x {})\n", config.name,
                           rows.empty() ? 0 : rows.front().trials, config.sampling.num_walks,
                           config.sampling.walk_length);
  if (config.continuous()) {
    // No exact solution: the test score (mean, standard error) at every p, and with a grid
    // reference (reference_resolution) the MSE of V-hat against it.
    const bool reference = !config.reference_resolution.empty();
    std::cout << fmt::format(
        "  {:<10} {:>6} {:>7} {:>18}{} {:>12}\n", "method", "sigma", "kernels", "test score (se)",
        reference ? fmt::format(" {:>20}", "MSE vs reference (se)") : "", "time (ms)");
    for (const SummaryRow& r : rows) {
      std::cout << fmt::format(
          "  {:<10} {:>6g} {:>7} {:>18}{} {:>12.1f}\n", r.method, r.sigma, r.kernels,
          fmt::format("{:.2f} ({:.2f})", r.test_score.mean, r.test_score.se),
          reference ? fmt::format(" {:>20}", fmt::format("{:.4g} ({:.2g})", r.mse.mean, r.mse.se))
                    : "",
          r.total_ms_mean);
    }
    return;
  }
  // Domains with a policy test (the arm) add its success rate.
  const bool success = !rows.empty() && !std::isnan(rows.front().success_rate.mean);
  std::cout << fmt::format("  {:<11} {:<10} {:>6} {:>14} {:>12} {:>14} {:>12}{}\n", "goal",
                           "method", "sigma", "optimal(mean)", "MSE(mean)", "optimal(max p)",
                           "MSE(max p)", success ? "  success(mean)  success(max p)" : "");
  std::map<std::tuple<std::string, std::string, double>, std::vector<const SummaryRow*>> groups;
  std::vector<std::tuple<std::string, std::string, double>> order;
  for (const SummaryRow& r : rows) {
    const auto key = std::make_tuple(r.goal, r.method, r.sigma);
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(&r);
  }
  for (const auto& key : order) {
    const auto& g = groups[key];
    double optimal = 0.0;
    double mse = 0.0;
    double success_mean = 0.0;
    const SummaryRow* last = g.front();
    for (const SummaryRow* r : g) {
      success_mean += r->success_rate.mean / static_cast<double>(g.size());
      optimal += r->fraction_optimal.mean / static_cast<double>(g.size());
      mse += r->mse.mean / static_cast<double>(g.size());
      if (r->kernels > last->kernels) last = r;
    }
    const double sigma = std::get<2>(key);
    std::cout << fmt::format(
        "  {:<11} {:<10} {:>6} {:>14.3f} {:>12.3e} {:>14.3f} {:>12.3e}{}\n", std::get<0>(key),
        std::get<1>(key), sigma > 0 ? fmt::format("{:g}", sigma) : "-", optimal, mse,
        last->fraction_optimal.mean, last->mse.mean,
        success ? fmt::format("  {:>13.3f}  {:>14.3f}", success_mean, last->success_rate.mean)
                : "");
  }
}

// For each tuned method and p (tuning_comparison.h): the best grid width in hindsight against
// the tuned widths, the paired difference and the tuning time in LSPI runs.
std::vector<TuningComparison> PrintTuningTable(const ExperimentConfig& config,
                                               const std::vector<SummaryRow>& rows,
                                               const std::string& out_folder) {
  bool tuned = false;
  for (const MethodSweep& sweep : config.methods) tuned = tuned || sweep.method.tune;
  if (!tuned) return {};
  const std::vector<TuningComparison> comparisons = CompareTunedWithGrid(
      config, rows, ReadTrialFile((fs::path(out_folder) / "trials.csv").string()));
  if (comparisons.empty()) return {};
  std::cout << fmt::format(
      "\n  tuned widths against the best grid width in hindsight (tuning.csv)\n"
      "  {:<11} {:<17} {:>4} {:>11} {:>17} {:>12} {:>17} {:>7} {:>24} {:>13}\n",
      "goal", "method", "p", "best sigma", "best optimal(se)", "tuned sigma", "tuned optimal(se)",
      "share", "tuned - best [95%]", "tune/LSPI run");
  for (const TuningComparison& c : comparisons) {
    std::cout << fmt::format(
        "  {:<11} {:<17} {:>4} {:>11g} {:>17} {:>12.3g} {:>17} {:>6.0f}% {:>24} {:>13.1f}\n",
        c.goal, c.method, c.kernels, c.best_sigma,
        fmt::format("{:.3f}({:.3f})", c.best.mean, c.best.se), c.tuned_sigma,
        fmt::format("{:.3f}({:.3f})", c.tuned.mean, c.tuned.se), 100.0 * c.share,
        fmt::format("{:+.3f} [{:.3f}, {:.3f}]", c.difference.difference, c.difference.low,
                    c.difference.high),
        c.tune_in_lspi_runs);
  }
  return comparisons;
}

// Progress on stderr: one line per event; under MPI each rank counts its own trials.
void PrintProgress(const std::string& name, const ExperimentEvent& e) {
  switch (e.kind) {
    case ExperimentEvent::Kind::kTrialFinished:
      std::cerr << fmt::format("{}: trial {} done ({}/{}, {:.1f} s)\n", name, e.trial, e.done,
                               e.total, e.seconds);
      break;
    case ExperimentEvent::Kind::kTrialKept:
      break;  // resumed trials are counted in the next finished line
    case ExperimentEvent::Kind::kTrialIncomplete:
      std::cerr << fmt::format("{}: trial {}'s file is incomplete ({}); running it again\n", name,
                               e.trial, e.message);
      break;
    case ExperimentEvent::Kind::kStaleFilesRemoved:
      std::cerr << fmt::format("{}: removed {} temporary file(s) of an interrupted run\n", name,
                               e.count);
      break;
  }
}

// Runs one config: alone (session empty) or as this rank's share of an MPI job. Returns its
// tuned-against-grid comparisons (tuning.csv) in the process that wrote the tables.
std::vector<TuningComparison> RunOne(const std::string& path, const std::string& out,
                                     const ExperimentFlags& flags, MpiSession* session) {
  ExperimentOptions options;
  options.jobs = flags.jobs;
  options.quick = flags.quick;
#if GGK_HAVE_MPI
  std::unique_ptr<MpiTrialQueue> queue;
  if (session != nullptr) {
    MpiQueueOptions mpi;
    mpi.timeout_seconds = flags.rank_timeout;
    queue = std::make_unique<MpiTrialQueue>(*session, mpi);
    options.queue = queue.get();
  }
#endif
  const std::string prefix = session != nullptr ? session->Prefix() : std::string();
  ExperimentConfig config;
  std::vector<SummaryRow> rows;
  try {
    config = ExperimentConfig::FromFile(path);
    options.out_folder = out.empty() ? (fs::path("results") / config.name).string() : out;
    options.progress = [name = prefix + config.name](const ExperimentEvent& e) {
      PrintProgress(name, e);
    };
    // Ctrl-C, or mpirun ending the job because a rank died: one line on how to go on (from rank 0
    // only, so that a job of many ranks prints it once).
    if (session == nullptr || session->rank() == 0) {
      SetSignalMessage(fmt::format(
          "ggk: {}{}: stopped by a signal{}; the trials already complete are kept in {}: rerun the "
          "same command{} to run the rest",
          prefix, config.name,
          session != nullptr && session->size() > 1
              ? " (mpirun ends every rank when one dies; its own message names that rank)"
              : "",
          options.out_folder, session != nullptr ? " (with any number of ranks)" : ""));
    }
    rows = RunExperiment(config, options);
    SetSignalMessage("");
  } catch (const ExitStatus&) {
    throw;
#if GGK_HAVE_MPI
  } catch (const RankFailure&) {
    throw;
  } catch (...) {
    if (!queue) throw;
    // Before the run: agree with the other ranks so that none waits for this one. During it:
    // a failure rank 0 has heard of is printed there, once.
    const auto [message, status] = FailureOf(std::current_exception());
    if (!queue->entered_setup()) queue->Withdraw(message, status);
    if (session->rank() != 0 && queue->reported()) throw RankFailure("", status, true, false);
    throw;
#endif
  }
  if (session != nullptr && session->rank() != 0) return {};  // rank 0 prints the tables
  PrintTable(config, rows);
  std::vector<TuningComparison> comparisons = PrintTuningTable(config, rows, options.out_folder);
  std::cout << fmt::format("  results in {}/ (trials.csv, summary.csv)\n", options.out_folder);
#if GGK_HAVE_MPI
  if (queue && session->size() > 1) {
    // The queue's cost per trial: how long workers waited for their next trial number.
    // Trials kept from an earlier run are not counted as run: a resume that runs nothing says so.
    std::string per_rank;
    int ran = 0;
    int kept = 0;
    int requests = 0;
    double wait = 0.0;
    double max_wait = 0.0;
    for (const MpiQueueStats& s : queue->stats()) {
      per_rank += fmt::format("{}{}", per_rank.empty() ? "" : ", ", s.trials - s.kept);
      ran += s.trials - s.kept;
      kept += s.kept;
      requests += s.requests;
      wait += s.wait_seconds;
      max_wait = std::max(max_wait, s.max_wait_seconds);
    }
    if (ran == 0) {
      std::cerr << fmt::format(
          "{}: nothing to run: all {} trials were complete already in {} ({} ranks)\n", config.name,
          kept, options.out_folder, session->size());
    } else {
      std::cerr << fmt::format(
          "{}: {} ranks ran {} trials{}; waiting for a trial took {:.3f} ms on average over {} "
          "requests (at most {:.3f} ms)\n",
          config.name, session->size(), per_rank,
          kept > 0 ? fmt::format(" ({} more kept from an earlier run)", kept) : "",
          requests > 0 ? 1e3 * wait / requests : 0.0, requests, 1e3 * max_wait);
    }
  }
#endif
  return comparisons;
}

// Runs `body` alone, or inside an MPI session when a launcher started this process as one of
// several ranks. Under MPI every message is printed before MPI_Finalize (a rank that exits
// non-zero makes mpirun stop the others) and the process then ends with its status.
void WithRanks(const std::function<void(MpiSession*)>& body) {
  const int ranks = LaunchedAsRanks();
  if (ranks == 0 || (ranks == 1 && !BuiltWithMpi())) {
    body(nullptr);
    return;
  }
  int status = 0;
  {
    MpiSession session;
    try {
      body(&session);
#if GGK_HAVE_MPI
    } catch (const RankFailure& e) {
      if (!e.quiet()) PrintError(e.what());
      status = e.status();
      if (e.abort()) {
        std::cerr.flush();
        session.Abort(status);
      }
#endif
    } catch (const ExitStatus& e) {
      status = e.status;
    } catch (const CLI::Error&) {
      throw;
    } catch (...) {
      const auto [message, failure] = FailureOf(std::current_exception());
      PrintError(session.Prefix() + message);
      status = failure;
    }
    std::cout.flush();
    std::cerr.flush();
  }
  if (status != 0) throw ExitStatus{status};
}

void AddRankTimeout(CLI::App& command, ExperimentFlags& flags) {
  command
      .add_option("--rank-timeout", flags.rank_timeout,
                  "Under mpirun: seconds of silence after which a rank is taken for dead "
                  "(docs/distributed.md)")
      ->capture_default_str()
      ->check(Between(0.1, 86400.0));
}

}  // namespace

void AddExperimentCommands(CLI::App& app) {
  auto flags = std::make_shared<ExperimentFlags>();
  CLI::App* experiment = app.add_subcommand(
      "experiment", "Run an experiment config: trials -> trials.csv, summary.csv");
  experiment->add_option("config", flags->config,
                         "Experiment config (JSON), see docs/experiments.md");
  experiment->add_flag("--keys", flags->keys,
                       "Print the tables of config keys (type, rule, default) and exit");
  experiment->add_option("--out", flags->out,
                         "Output folder (default results/<name>); reruns resume there");
  experiment
      ->add_option("--jobs", flags->jobs, "Trials run in parallel; results do not depend on it")
      ->capture_default_str()
      ->check(Between(1, ExperimentOptions::kMaxJobs));
  experiment->add_flag("--quick", flags->quick, "Run the config's quick_trials instead of trials");
  AddRankTimeout(*experiment, *flags);
  experiment->callback([flags] {
    if (flags->keys) {
      std::cout << ConfigKeysMarkdown();
      return;
    }
    if (flags->config.empty())
      throw InvalidArgument("experiment: a config file is required (or --keys)");
    WithRanks([&](MpiSession* session) { RunOne(flags->config, flags->out, *flags, session); });
  });

  auto rflags = std::make_shared<ExperimentFlags>();
  CLI::App* reproduce = app.add_subcommand("reproduce",
                                           "Reproduce a figure of the paper (fig1-4, fig6-7, "
                                           "fig8-9, fig10, arm = Figures 11-13, khepera = Figures "
                                           "14-19), the width "
                                           "study (sensitivity), or all");
  reproduce
      ->add_option("name", rflags->name,
                   "fig1-4, fig6-7, fig8-9, fig8-9-cutoffs (Figures 8-9 at two more LSTD-Q rank "
                   "cutoffs, not part of all), fig10, arm (both geometries, both goal "
                   "conventions), arm-sweep (the arm's width and rank-cutoff sweep, not part of "
                   "all), khepera, khepera-sensitivity and khepera-factorial (the Khepera's "
                   "reconstruction sweep, one at a time and the factorial of the three most "
                   "influential settings; not part of all), sensitivity, tuning (the "
                   "width-selection benchmark over 40 room mazes, not part of all) or all")
      ->required()
      ->check(CLI::IsMember([] {
        std::vector<std::string> names;
        for (const Reproduction& r : Reproductions()) names.push_back(r.name);
        names.push_back("all");
        return names;
      }()));
  reproduce->add_option("--out", rflags->out, "Parent folder of the results (default results/)");
  reproduce->add_option("--data", rflags->data,
                        "Folder with experiments/*.json and mazes/ (default: the data installed "
                        "beside ggk, ../share/ggk/data)");
  reproduce->add_option("--jobs", rflags->jobs, "Trials run in parallel")
      ->capture_default_str()
      ->check(Between(1, ExperimentOptions::kMaxJobs));
  reproduce->add_flag("--quick", rflags->quick,
                      "Fewer trials (each config's quick_trials), same figures");
  AddRankTimeout(*reproduce, *rflags);
  reproduce->callback([rflags] {
    const std::string data = rflags->data.empty() ? DefaultDataFolder() : rflags->data;
    std::vector<std::string> configs;
    for (const Reproduction& r : Reproductions()) {
      if (rflags->name == "all" ? !r.in_all : r.name != rflags->name) continue;
      for (const std::string& c : r.folder ? ConfigsIn(data, r) : r.configs) {
        if (std::find(configs.begin(), configs.end(), c) == configs.end()) configs.push_back(c);
      }
    }
    const bool benchmark = rflags->name == "tuning";
    const std::string parent = rflags->out.empty() ? "results" : rflags->out;
    WithRanks([&](MpiSession* session) {
      std::vector<TuningBenchmarkRow> rows;
      for (const std::string& c : configs) {
        const std::string path = (fs::path(data) / "experiments" / (c + ".json")).string();
        const std::string folder = (fs::path(parent) / (rflags->quick ? c + "-quick" : c)).string();
        const std::string name = fs::path(c).filename().string();
        for (TuningComparison& comparison : RunOne(path, folder, *rflags, session))
          rows.push_back({name, TuningSplit(name), std::move(comparison)});
      }
      if (benchmark && (session == nullptr || session->rank() == 0)) {
        ReportTuningBenchmark(rows, fs::path(parent) / "tuning", rflags->quick ? "-quick" : "");
      }
    });
  });
}

}  // namespace ggk::cli
