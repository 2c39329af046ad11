// ggk experiment and ggk reproduce: run experiment configs (trials in parallel, resumable).

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "command.h"
#include "ggk/core/error.h"
#include "ggk/validation/experiment.h"
#include "ggk/validation/tuning_comparison.h"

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

// The reproductions of the paper's figures and the configs each runs.
// In the order `all` runs them: the width study first, so the paper's headline comparison
// (Figures 8-9) is the last table printed.
const std::vector<std::pair<std::string, std::vector<std::string>>>& Reproductions() {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> table = {
      {"sensitivity", {"sensitivity-sutton", "sensitivity-three_room"}},
      {"fig1-4", {"fig1-4"}},
      {"fig6-7", {"fig6-7-sutton", "fig6-7-three_room"}},
      {"fig8-9", {"fig8-9-sutton", "fig8-9-three_room"}},
      {"fig10", {"fig8-9-sutton", "fig8-9-three_room"}},
      {"arm", {"fig11-13-arm"}},
      {"khepera", {"fig14-19-khepera"}},
  };
  return table;
}

void PrintTable(const ExperimentConfig& config, const std::vector<SummaryRow>& rows) {
  // One line per method and width: means over the kernel sweep, and the largest p.
  std::cout << fmt::format("\n{} ({} trials of {} walks x {})\n", config.name,
                           rows.empty() ? 0 : rows.front().trials, config.sampling.num_walks,
                           config.sampling.walk_length);
  if (config.continuous()) {
    // No exact solution: the test score (mean, standard error) at every p.
    std::cout << fmt::format("  {:<10} {:>6} {:>7} {:>18} {:>12}\n", "method", "sigma", "kernels",
                             "test score (se)", "time (ms)");
    for (const SummaryRow& r : rows) {
      std::cout << fmt::format(
          "  {:<10} {:>6g} {:>7} {:>18} {:>12.1f}\n", r.method, r.sigma, r.kernels,
          fmt::format("{:.2f} ({:.2f})", r.test_score.mean, r.test_score.se), r.total_ms_mean);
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
void PrintTuningTable(const ExperimentConfig& config, const std::vector<SummaryRow>& rows,
                      const std::string& out_folder) {
  bool tuned = false;
  for (const MethodSweep& sweep : config.methods) tuned = tuned || sweep.method.tune;
  if (!tuned) return;
  const std::vector<TuningComparison> comparisons = CompareTunedWithGrid(
      config, rows, ReadTrialFile((fs::path(out_folder) / "trials.csv").string()));
  if (comparisons.empty()) return;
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
}

// Progress on stderr: one line per event.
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

void RunOne(const std::string& path, const std::string& out, int jobs, bool quick) {
  const ExperimentConfig config = ExperimentConfig::FromFile(path);
  ExperimentOptions options;
  options.out_folder = out.empty() ? (fs::path("results") / config.name).string() : out;
  options.jobs = jobs;
  options.quick = quick;
  options.progress = [name = config.name](const ExperimentEvent& e) { PrintProgress(name, e); };
  const auto rows = RunExperiment(config, options);
  PrintTable(config, rows);
  PrintTuningTable(config, rows, options.out_folder);
  std::cout << fmt::format("  results in {}/ (trials.csv, summary.csv)\n", options.out_folder);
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
      ->check(CLI::Range(1, ExperimentOptions::kMaxJobs));
  experiment->add_flag("--quick", flags->quick, "Run the config's quick_trials instead of trials");
  experiment->callback([flags] {
    if (flags->keys) {
      std::cout << ConfigKeysMarkdown();
      return;
    }
    if (flags->config.empty())
      throw InvalidArgument("experiment: a config file is required (or --keys)");
    RunOne(flags->config, flags->out, flags->jobs, flags->quick);
  });

  auto rflags = std::make_shared<ExperimentFlags>();
  CLI::App* reproduce = app.add_subcommand("reproduce",
                                           "Reproduce a figure of the paper (fig1-4, fig6-7, "
                                           "fig8-9, fig10, arm = Figures 11-13, khepera = Figures "
                                           "14-19), the width "
                                           "study (sensitivity), or all");
  reproduce
      ->add_option("name", rflags->name,
                   "fig1-4, fig6-7, fig8-9, fig10, arm, khepera, sensitivity or all")
      ->required()
      ->check(CLI::IsMember(
          {"fig1-4", "fig6-7", "fig8-9", "fig10", "arm", "khepera", "sensitivity", "all"}));
  reproduce->add_option("--out", rflags->out, "Parent folder of the results (default results/)");
  reproduce->add_option("--data", rflags->data,
                        "Folder with experiments/*.json and mazes/ (default: the data installed "
                        "beside ggk, ../share/ggk/data)");
  reproduce->add_option("--jobs", rflags->jobs, "Trials run in parallel")
      ->capture_default_str()
      ->check(CLI::Range(1, ExperimentOptions::kMaxJobs));
  reproduce->add_flag("--quick", rflags->quick,
                      "Fewer trials (each config's quick_trials), same figures");
  reproduce->callback([rflags] {
    std::vector<std::string> configs;
    for (const auto& [name, list] : Reproductions()) {
      if (rflags->name != "all" && name != rflags->name) continue;
      for (const std::string& c : list) {
        if (std::find(configs.begin(), configs.end(), c) == configs.end()) configs.push_back(c);
      }
    }
    const std::string data = rflags->data.empty() ? DefaultDataFolder() : rflags->data;
    for (const std::string& c : configs) {
      const std::string path = (fs::path(data) / "experiments" / (c + ".json")).string();
      const std::string parent = rflags->out.empty() ? "results" : rflags->out;
      const std::string folder = (fs::path(parent) / (rflags->quick ? c + "-quick" : c)).string();
      RunOne(path, folder, rflags->jobs, rflags->quick);
    }
  });
}

}  // namespace ggk::cli
