// ggk compare: two methods of a finished experiment on one metric, per number of kernels, with
// the paired (or Welch) 95% interval, the p-value and, given the claimed direction, a verdict.

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "command.h"
#include "flag_checks.h"
#include "ggk/core/error.h"
#include "ggk/validation/method_comparison.h"

namespace ggk::cli {
namespace {

struct CompareFlags {
  std::string results;
  std::string a;
  std::string b;
  std::string metric = "fraction_optimal";
  std::string metric_b;
  std::string goal;
  std::string expect;
  double confidence = 0.95;
  bool pool = false;
  bool json = false;
};

void Run(const CompareFlags& flags) {
  std::filesystem::path table(flags.results);
  if (std::filesystem::is_directory(table)) table /= "trials.csv";
  const std::vector<TrialRecord> records = ReadTrialFile(table.string());
  MethodSelector a = MethodSelector::Parse(flags.a);
  MethodSelector b = MethodSelector::Parse(flags.b);
  a.goal = b.goal = flags.goal;
  const std::vector<KernelComparison> rows =
      CompareMethods(records, a, b, flags.metric, {flags.confidence, flags.pool, flags.metric_b});
  const std::string metric_b = flags.metric_b.empty() ? flags.metric : flags.metric_b;
  const int sign = flags.expect == "greater" ? 1 : flags.expect == "less" ? -1 : 0;
  if (flags.json) {
    nlohmann::json list = nlohmann::json::array();
    for (const KernelComparison& k : rows) {
      const Comparison& c = k.comparison;
      nlohmann::json j{{"kernels", k.kernels},
                       {"kernels_b", k.kernels_b},
                       {"test", c.paired ? "paired t" : "Welch t"},
                       {"n_a", c.n_a},
                       {"n_b", c.n_b},
                       {"mean_a", c.mean_a},
                       {"mean_b", c.mean_b},
                       {"difference", c.difference},
                       {"low", c.low},
                       {"high", c.high},
                       {"t", c.t},
                       {"df", c.df},
                       {"p_value", c.p_value}};
      j["verdict"] = sign != 0 ? nlohmann::json(Verdict(c, sign)) : nlohmann::json();
      list.push_back(std::move(j));
    }
    std::cout << nlohmann::json{{"table", table.string()},
                                {"a", a.ToString()},
                                {"b", b.ToString()},
                                {"metric", flags.metric},
                                {"metric_b", metric_b},
                                {"confidence", flags.confidence},
                                {"expect", flags.expect.empty() ? nlohmann::json()
                                                                : nlohmann::json(flags.expect)},
                                {"rows", list}}
                     .dump()
              << '\n';
    return;
  }
  std::cout << fmt::format("{} of {} - {}{} in {} ({:g}% intervals)\n", flags.metric, a.ToString(),
                           metric_b == flags.metric ? "" : metric_b + " of ", b.ToString(),
                           table.string(), 100 * flags.confidence);
  std::cout << fmt::format("{:>7} {:>9} {:>4} {:>12} {:>12} {:>12} {:>27} {:>9} {:>10}{}\n",
                           "kernels", "test", "n", "mean A", "mean B", "A - B", "interval", "t",
                           "p", sign != 0 ? "  verdict" : "");
  for (const KernelComparison& k : rows) {
    const Comparison& c = k.comparison;
    std::cout << fmt::format(
        "{:>7} {:>9} {:>4} {:>12.5g} {:>12.5g} {:>12.5g} {:>27} {:>9.3g} {:>10.3g}{}\n",
        k.kernels == 0             ? std::string("all")
        : k.kernels_b == k.kernels ? std::to_string(k.kernels)
                                   : fmt::format("{}/{}", k.kernels, k.kernels_b),
        c.paired ? "paired" : "Welch", c.paired ? c.n_a : c.n_a + c.n_b, c.mean_a, c.mean_b,
        c.difference, fmt::format("[{:.5g}, {:.5g}]", c.low, c.high), c.t, c.p_value,
        sign != 0 ? std::string("  ").append(Verdict(c, sign)) : std::string());
  }
}

}  // namespace

void AddCompareCommand(CLI::App& app) {
  auto flags = std::make_shared<CompareFlags>();
  CLI::App* command = app.add_subcommand(
      "compare",
      "Compare two methods of an experiment on one metric at every number of kernels: paired t "
      "on shared trials (else Welch's t), interval, p-value, verdict");
  command->add_option("results", flags->results, "An experiment's output folder or its trials.csv")
      ->required();
  command
      ->add_option("--a", flags->a,
                   "Method A: NAME, NAME:SIGMA, NAME@P or NAME:SIGMA@P (as in trials.csv); @P "
                   "compares at that number of kernels only")
      ->required();
  command
      ->add_option("--b", flags->b,
                   "Method B, as --a; a different @P than A's pairs the trials across the two p")
      ->required();
  command
      ->add_option(
          "--metric", flags->metric,
          "mse, fraction_optimal, fraction_locally_optimal, success_rate, test_score, or a time: "
          "total_ms, graph_ms, basis_ms, lspi_ms")
      ->capture_default_str();
  command->add_option("--metric-b", flags->metric_b,
                      "B's metric when it is not A's (basis_ms against lspi_ms of one method)");
  command->add_option("--goal", flags->goal, "Only rows of this goal convention (absorbing, ...)");
  command
      ->add_option("--expect", flags->expect,
                   "The claim to judge: greater (A > B) or less (A < B); adds the verdict")
      ->check(CLI::IsMember({"greater", "less"}));
  command->add_option("--confidence", flags->confidence, "Interval level, in (0, 1)")
      ->capture_default_str()
      ->check(Between(0.5, 0.999999));
  command->add_flag("--pool", flags->pool,
                    "One paired test of each trial's mean over the shared numbers of kernels "
                    "(kernels 0 in the output) instead of one test per p");
  command->add_flag("--json", flags->json, "Print one JSON object");
  command->callback([flags] { Run(*flags); });
}

}  // namespace ggk::cli
