// ggk compare: two methods of a finished experiment on one metric, per number of kernels, with
// the paired (or Welch) 95% interval, the p-value, the signed-rank test beside the paired t and,
// given the claim (A > B, A < B, or A = B up to a margin), a verdict. Trials whose differences are
// all the same number get an exact statement instead of a t statistic.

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
#include "ggk/core/number_rule.h"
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
  int walks = 0;
  std::string expect;
  std::string margin;
  double confidence = 0.95;
  bool pool = false;
  bool json = false;
};

// --margin: an absolute number, or a percentage of |mean B| per row ("25%").
struct Margin {
  double value = 0.0;
  bool relative = false;
  double For(const Comparison& c) const { return relative ? value * std::abs(c.mean_b) : value; }
  std::string ToString() const {
    return relative ? fmt::format("{:g}% of |mean B|", 100 * value) : fmt::format("{:g}", value);
  }
};

Margin ParseMargin(const CompareFlags& flags) {
  if (flags.expect != "equivalent") {
    if (!flags.margin.empty())
      throw InvalidArgument("--margin is only taken with --expect equivalent");
    return {};
  }
  if (flags.margin.empty())
    throw InvalidArgument("--expect equivalent needs --margin (a number, or a percentage: 25%)");
  Margin m;
  std::string text = flags.margin;
  if (text.back() == '%') {
    m.relative = true;
    text.pop_back();
  }
  const NumberRule rule =
      m.relative ? NumberRule{0.0, 1000.0, true, false} : NumberRule{0.0, 1e300, true, false};
  double value = 0.0;
  if (!ParseNumber(text, value) || !rule.Holds(value)) {
    throw InvalidArgument(fmt::format("--margin: must be a number {}{}, not '{}'", rule.Text(),
                                      m.relative ? " followed by %" : " (or a percentage)",
                                      flags.margin));
  }
  m.value = m.relative ? value / 100.0 : value;
  return m;
}

// The claim's verdict for one row, or "" without --expect.
std::string RowVerdict(const CompareFlags& flags, const Margin& margin, const Comparison& c) {
  if (flags.expect.empty()) return "";
  if (flags.expect == "equivalent") {
    // Constant differences have low = high = the difference, so the band decides them exactly.
    const double m = margin.For(c);
    return EquivalenceVerdict(c.low, c.high, -m, m);
  }
  return Verdict(c, flags.expect == "greater" ? 1 : -1, flags.confidence);
}

// The exact statement of a row whose differences are all one number.
std::string Statement(const Comparison& c) {
  if (!c.constant) return "";
  if (c.difference == 0.0) return "equal in every trial";
  return fmt::format("A - B = {:.6g} in every trial", c.difference);
}

std::string TestName(const Comparison& c) {
  if (c.constant) return "exact";
  return c.paired ? "paired t" : "Welch t";
}

void Run(const CompareFlags& flags) {
  const Margin margin = ParseMargin(flags);
  std::filesystem::path table(flags.results);
  if (std::filesystem::is_directory(table)) table /= "trials.csv";
  const std::vector<TrialRecord> records = ReadTrialFile(table.string());
  MethodSelector a = MethodSelector::Parse(flags.a);
  MethodSelector b = MethodSelector::Parse(flags.b);
  a.goal = b.goal = flags.goal;
  if (flags.walks > 0) a.walks = b.walks = flags.walks;
  const std::vector<KernelComparison> rows =
      CompareMethods(records, a, b, flags.metric, {flags.confidence, flags.pool, flags.metric_b});
  const std::string metric_b = flags.metric_b.empty() ? flags.metric : flags.metric_b;
  if (flags.json) {
    nlohmann::json list = nlohmann::json::array();
    for (const KernelComparison& k : rows) {
      const Comparison& c = k.comparison;
      nlohmann::json j{{"kernels", k.kernels},
                       {"kernels_b", k.kernels_b},
                       {"test", TestName(c)},
                       {"paired", c.paired},
                       {"constant", c.constant},
                       {"n_a", c.n_a},
                       {"n_b", c.n_b},
                       {"mean_a", c.mean_a},
                       {"mean_b", c.mean_b},
                       {"difference", c.difference},
                       {"low", c.low},
                       {"high", c.high},
                       {"df", c.df}};
      // No t statistic for constant differences: "equal in every trial" is exact.
      j["t"] = c.constant ? nlohmann::json() : nlohmann::json(c.t);
      j["p_value"] = c.constant ? nlohmann::json() : nlohmann::json(c.p_value);
      j["statement"] = c.constant ? nlohmann::json(Statement(c)) : nlohmann::json();
      j["signed_rank"] = c.paired ? nlohmann::json{{"n", c.signed_rank.n},
                                                   {"w_plus", c.signed_rank.w_plus},
                                                   {"p_value", c.signed_rank.p_value},
                                                   {"exact", c.signed_rank.exact}}
                                  : nlohmann::json();
      if (flags.expect == "equivalent") j["margin"] = margin.For(c);
      const std::string verdict = RowVerdict(flags, margin, c);
      j["verdict"] = verdict.empty() ? nlohmann::json() : nlohmann::json(verdict);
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
                                {"margin", flags.margin.empty()
                                               ? nlohmann::json()
                                               : nlohmann::json(margin.ToString())},
                                {"rows", list}}
                     .dump()
              << '\n';
    return;
  }
  std::cout << fmt::format("{} of {} - {}{} in {} ({:g}% intervals)\n", flags.metric, a.ToString(),
                           metric_b == flags.metric ? "" : metric_b + " of ", b.ToString(),
                           table.string(), 100 * flags.confidence);
  if (flags.expect == "equivalent")
    std::cout << "claim: |A - B| <= " << margin.ToString() << " (the interval inside the band)\n";
  std::cout << fmt::format("{:>7} {:>9} {:>4} {:>12} {:>12} {:>12} {:>27} {:>9} {:>10} {:>10}{}\n",
                           "kernels", "test", "n", "mean A", "mean B", "A - B", "interval", "t",
                           "p", "rank p", flags.expect.empty() ? "" : "  verdict");
  for (const KernelComparison& k : rows) {
    const Comparison& c = k.comparison;
    const std::string verdict = RowVerdict(flags, margin, c);
    std::cout << fmt::format(
        "{:>7} {:>9} {:>4} {:>12.5g} {:>12.5g} {:>12.5g} {:>27} {:>9} {:>10} {:>10}{}{}\n",
        k.kernels == 0             ? std::string("all")
        : k.kernels_b == k.kernels ? std::to_string(k.kernels)
                                   : fmt::format("{}/{}", k.kernels, k.kernels_b),
        c.constant ? "exact"
        : c.paired ? "paired"
                   : "Welch",
        c.paired ? c.n_a : c.n_a + c.n_b, c.mean_a, c.mean_b, c.difference,
        fmt::format("[{:.5g}, {:.5g}]", c.low, c.high),
        c.constant ? "-" : fmt::format("{:.3g}", c.t),
        c.constant ? "-" : fmt::format("{:.3g}", c.p_value),
        c.paired ? fmt::format("{:.3g}", c.signed_rank.p_value) : "-",
        verdict.empty() ? std::string() : "  " + verdict,
        c.constant ? "  (" + Statement(c) + ")" : std::string());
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
      ->add_option("--walks", flags->walks,
                   "Only rows of this learning-curve budget (the walks column of a config with "
                   "budgets)")
      ->check(IntegerIn(1, 1000000));
  command
      ->add_option("--expect", flags->expect,
                   "The claim to judge: greater (A > B), less (A < B) or equivalent (|A - B| "
                   "within --margin); adds the verdict")
      ->check(CLI::IsMember({"greater", "less", "equivalent"}));
  command->add_option("--margin", flags->margin,
                      "With --expect equivalent: the band, a number or a percentage of |mean B| "
                      "(25%)");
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
