// ggk compare against a direct computation from trials.csv, and the diagnostics of ggk lspi.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <vector>

#include "ggk/validation/statistics.h"
#include "ggk/validation/trial_table.h"
#include "testing/cli_runner.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using testing::CommandResult;
using testing::Ggk;
using ::testing::HasSubstr;
using testing::ReadAll;

// `ggk compare RESULTS ARGS` exits 2 with `message` in its error.
void ExpectCompareRefuses(const std::string& results, const std::string& args,
                          const std::string& message) {
  const CommandResult r = Ggk("compare " + results + " " + args);
  EXPECT_EQ(r.status, 2) << args;
  EXPECT_THAT(r.err, HasSubstr(message)) << args;
}

TEST(GgkCompare, PairedDifferencesMatchTheTrialsTable) {
  testing::TemporaryFolder folder;
  const std::string config = folder.Write(
      "c.json",
      "{\"name\": \"cmp\", \"domain\": \"maze:" + testing::MazePath("sutton") +
          "\", \"walks\": 6, \"length\": 150, \"trials\": 6, \"seed\": 2, \"methods\": ["
          "{\"name\": \"GGK\", \"basis\": \"ggk\", \"sigma\": [5], \"kernels\": [6, 12]},"
          "{\"name\": \"OGK\", \"basis\": \"ogk\", \"sigma\": [1, 5], \"kernels\": [6, 12]}]}");
  ASSERT_EQ(Ggk("experiment " + config + " --out " + folder.File("r")).status, 0);
  const CommandResult run =
      Ggk("compare " + folder.File("r") +
          " --a GGK --b OGK:5 --metric fraction_optimal --expect greater --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  ASSERT_EQ(j["rows"].size(), 2u);
  // The same numbers straight from trials.csv: per-trial differences at p = 6.
  std::map<int, double> ggk, ogk;
  for (const TrialRecord& r : ReadTrialFile(folder.File("r/trials.csv"))) {
    if (r.kernels != 6) continue;
    if (r.method == "GGK") ggk[r.trial] = r.fraction_optimal;
    if (r.method == "OGK" && r.sigma == 5) ogk[r.trial] = r.fraction_optimal;
  }
  double mean = 0.0;
  for (const auto& [t, v] : ggk) mean += (v - ogk.at(t)) / 6.0;
  double var = 0.0;
  for (const auto& [t, v] : ggk) var += std::pow(v - ogk.at(t) - mean, 2) / 5.0;
  const nlohmann::json& row = j["rows"][0];
  EXPECT_EQ(row["kernels"], 6);
  EXPECT_EQ(row["test"], "paired t");
  EXPECT_EQ(row["n_a"], 6);
  EXPECT_NEAR(row["difference"].get<double>(), mean, 1e-12);
  if (var > 0) {
    EXPECT_NEAR(row["t"].get<double>(), mean / std::sqrt(var / 6.0), 1e-9);
    // t quantile 0.975 at 5 degrees of freedom: 2.5705818366147395.
    EXPECT_NEAR(row["high"].get<double>() - row["low"].get<double>(),
                2 * 2.5705818366147395 * std::sqrt(var / 6.0), 1e-9);
  }
  const std::string verdict = row["verdict"];
  EXPECT_TRUE(verdict == "reproduced" || verdict == "inconclusive" || verdict == "not reproduced");
  // Text output too, and the rules.
  EXPECT_THAT(Ggk("compare " + folder.File("r") + " --a GGK --b OGK:5").out, HasSubstr("paired"));
  const auto fails = [&](const std::string& args, const std::string& message) {
    ExpectCompareRefuses(folder.File("r"), args, message);
  };
  fails("--a GGK --b OGK", "OGK ran at 2 widths: give one, for example OGK:1");
  fails("--a GGK --b DW", "no trial of DW");
  fails("--a GGK --b OGK:5 --metric speed", "metric 'speed' is unknown");
  fails("--a GGK --b OGK:5 --metric success_rate", "not defined on this domain");
  fails("--a GGK:x --b OGK:5", "must be a positive number");
  fails("--a GGK --b OGK:5 --goal continuing", "no trial of GGK");
}

// Paired differences of one trial's two values, computed here from trials.csv.
struct Paired {
  double mean = 0.0;
  int n = 0;
};

Paired PairedMean(const std::map<int, double>& a, const std::map<int, double>& b) {
  Paired out;
  for (const auto& [t, v] : a) {
    out.mean += v - b.at(t);
    ++out.n;
  }
  out.mean /= out.n;
  return out;
}

TEST(GgkCompare, SelectsANumberOfKernelsPairsAcrossTwoAndComparesTwoMetrics) {
  testing::TemporaryFolder folder;
  const std::string config = folder.Write(
      "c.json",
      "{\"name\": \"cmp\", \"domain\": \"maze:" + testing::MazePath("sutton") +
          "\", \"walks\": 6, \"length\": 150, \"trials\": 5, \"seed\": 3, \"methods\": ["
          "{\"name\": \"GGK\", \"basis\": \"ggk\", \"sigma\": [5], \"kernels\": [4, 8, 12]},"
          "{\"name\": \"OGK\", \"basis\": \"ogk\", \"sigma\": [5], \"kernels\": [4, 8, 12]}]}");
  ASSERT_EQ(Ggk("experiment " + config + " --out " + folder.File("r")).status, 0);
  std::map<std::string, std::map<int, std::map<int, double>>> optimal;  // method, p, trial
  std::map<int, std::map<int, double>> basis_ms, lspi_ms;               // GGK: p, trial
  for (const TrialRecord& r : ReadTrialFile(folder.File("r/trials.csv"))) {
    optimal[r.method][r.kernels][r.trial] = r.fraction_optimal;
    if (r.method == "GGK") {
      basis_ms[r.kernels][r.trial] = r.basis_ms;
      lspi_ms[r.kernels][r.trial] = r.lspi_ms;
    }
  }
  const auto rows = [&](const std::string& args) {
    const CommandResult run = Ggk("compare " + folder.File("r") + " " + args + " --json");
    EXPECT_EQ(run.status, 0) << args << ": " << run.err;
    return run.status == 0 ? nlohmann::json::parse(run.out)["rows"] : nlohmann::json::array();
  };
  // @P on one side restricts both sides to that p.
  nlohmann::json one = rows("--a GGK@8 --b OGK:5");
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0]["kernels"], 8);
  EXPECT_EQ(one[0]["kernels_b"], 8);
  EXPECT_NEAR(one[0]["difference"].get<double>(),
              PairedMean(optimal["GGK"][8], optimal["OGK"][8]).mean, 1e-12);
  // Two different p: one row pairing each trial's GGK at 4 with its OGK at 12.
  nlohmann::json cross = rows("--a GGK:5@4 --b OGK@12");
  ASSERT_EQ(cross.size(), 1u);
  EXPECT_EQ(cross[0]["kernels"], 4);
  EXPECT_EQ(cross[0]["kernels_b"], 12);
  EXPECT_EQ(cross[0]["n_a"], 5);
  EXPECT_NEAR(cross[0]["difference"].get<double>(),
              PairedMean(optimal["GGK"][4], optimal["OGK"][12]).mean, 1e-12);
  // Two metrics of one method, at every p and pooled over p.
  nlohmann::json times = rows("--a GGK --metric basis_ms --b GGK --metric-b lspi_ms");
  ASSERT_EQ(times.size(), 3u);
  for (const nlohmann::json& row : times) {
    const int p = row["kernels"];
    EXPECT_NEAR(row["difference"].get<double>(), PairedMean(basis_ms[p], lspi_ms[p]).mean, 1e-9);
  }
  nlohmann::json pooled = rows("--a GGK --metric basis_ms --b GGK --metric-b lspi_ms --pool");
  ASSERT_EQ(pooled.size(), 1u);
  double pooled_mean = 0.0;
  for (int t = 0; t < 5; ++t) {
    for (int p : {4, 8, 12}) pooled_mean += (basis_ms[p][t] - lspi_ms[p][t]) / 15.0;
  }
  EXPECT_NEAR(pooled[0]["difference"].get<double>(), pooled_mean, 1e-9);
  const CommandResult text =
      Ggk("compare " + folder.File("r") + " --a GGK:5@4 --b OGK@12 --metric mse");
  EXPECT_THAT(text.out, HasSubstr("4/12"));
  const auto fails = [&](const std::string& args, const std::string& message) {
    ExpectCompareRefuses(folder.File("r"), args, message);
  };
  fails("--a GGK@0 --b OGK", "must be a positive integer");
  fails("--a GGK@x --b OGK", "must be a positive integer");
  fails("--a GGK@7 --b OGK", "no trial of GGK@7");
  fails("--a GGK --b OGK --metric-b speed", "metric 'speed' is unknown");
}

// Issue 32: two identical methods over 3 trials printed t = 9.42e+15, p = 1.13e-32 and
// "reproduced". Equal trials now get an exact statement and "A > B" is not reproduced; the
// signed-rank test is computed from trials.csv here; --expect equivalent judges the interval
// against the margin.
TEST(GgkCompare, EqualTrialsAreAnExactStatementAndEquivalenceNeedsTheIntervalInTheBand) {
  testing::TemporaryFolder folder;
  const std::string config = folder.Write(
      "c.json", "{\"name\": \"same\", \"domain\": \"maze:" + testing::MazePath("sutton") +
                    "\", \"walks\": 6, \"length\": 150, \"trials\": 8, \"seed\": 2, \"methods\": ["
                    "{\"name\": \"GGK\", \"basis\": \"ggk\", \"sigma\": [5], \"kernels\": [6]},"
                    "{\"name\": \"GGK2\", \"basis\": \"ggk\", \"sigma\": [5], \"kernels\": [6]},"
                    "{\"name\": \"OGK\", \"basis\": \"ogk\", \"sigma\": [1], \"kernels\": [6]}]}");
  ASSERT_EQ(Ggk("experiment " + config + " --out " + folder.File("r")).status, 0);
  const auto row = [&](const std::string& args) {
    const CommandResult run = Ggk("compare " + folder.File("r") + " " + args + " --json");
    EXPECT_EQ(run.status, 0) << args << ": " << run.err;
    return run.status == 0 ? nlohmann::json::parse(run.out)["rows"][0] : nlohmann::json();
  };
  const nlohmann::json same = row("--a GGK --b GGK2 --expect greater");
  EXPECT_EQ(same["test"], "exact");
  EXPECT_TRUE(same["constant"].get<bool>());
  EXPECT_EQ(same["statement"], "equal in every trial");
  EXPECT_TRUE(same["t"].is_null());
  EXPECT_TRUE(same["p_value"].is_null());
  EXPECT_EQ(same["verdict"], "not reproduced");
  EXPECT_EQ(row("--a GGK --b GGK2 --metric mse --expect equivalent --margin 1%")["verdict"],
            "reproduced");
  EXPECT_THAT(Ggk("compare " + folder.File("r") + " --a GGK --b GGK2 --expect less").out,
              HasSubstr("(equal in every trial)"));

  // GGK against OGK: the signed-rank test of the per-trial differences, from trials.csv.
  std::map<int, double> ggk, ogk;
  for (const TrialRecord& r : ReadTrialFile(folder.File("r/trials.csv"))) {
    if (r.method == "GGK") ggk[r.trial] = r.mse;
    if (r.method == "OGK") ogk[r.trial] = r.mse;
  }
  std::vector<double> d;
  for (const auto& [t, v] : ggk) d.push_back(v - ogk.at(t));
  const SignedRankTest expected = WilcoxonSignedRank(d);
  const nlohmann::json mse = row("--a GGK --b OGK --metric mse");
  ASSERT_FALSE(mse["constant"].get<bool>());
  EXPECT_EQ(mse["signed_rank"]["n"], expected.n);
  EXPECT_DOUBLE_EQ(mse["signed_rank"]["w_plus"].get<double>(), expected.w_plus);
  EXPECT_DOUBLE_EQ(mse["signed_rank"]["p_value"].get<double>(), expected.p_value);
  // Equivalence: the verdict follows the interval and the band (25% of |mean B|, or an absolute
  // margin larger than any difference).
  const double low = mse["low"], high = mse["high"];
  const double band = 0.25 * std::abs(mse["mean_b"].get<double>());
  EXPECT_EQ(row("--a GGK --b OGK --metric mse --expect equivalent --margin 25%")["verdict"],
            EquivalenceVerdict(low, high, -band, band));
  EXPECT_EQ(row("--a GGK --b OGK --metric mse --expect equivalent --margin 1e6")["verdict"],
            "reproduced");
  const auto fails = [&](const std::string& args, const std::string& message) {
    ExpectCompareRefuses(folder.File("r"), args, message);
  };
  fails("--a GGK --b OGK --expect equivalent", "--expect equivalent needs --margin");
  fails("--a GGK --b OGK --expect greater --margin 1", "--margin is only taken with --expect");
  fails("--a GGK --b OGK --expect equivalent --margin 0",
        "--margin: must be a number greater than 0");
  fails("--a GGK --b OGK --expect equivalent --margin 5%%", "not '5%%'");
  fails("--a GGK --b OGK --expect equivalent --margin x", "not 'x'");
}

TEST(GgkLspiDiagnostics, JsonCarriesConditionFlagsWarningsAndHistory) {
  testing::TemporaryFolder folder;
  const CommandResult run =
      Ggk("lspi --domain maze:" + testing::MazePath("sutton") +
          " --walks 10 --length 200 --kernels 12 --sigma 5 --json --history --rank-tolerance 1e-12 "
          "--weights-out " +
          folder.File("w.csv") + " --out " + folder.File("s.csv"));
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_GT(j["condition_estimate"].get<double>(), 1.0);
  EXPECT_EQ(j["rank_tolerance"], 1e-12);
  EXPECT_GT(j["max_abs_weight"].get<double>(), 0.0);
  EXPECT_TRUE(j["warnings"].is_array());
  EXPECT_TRUE(j["flags"].is_array());
  ASSERT_EQ(j["history"].size(), j["iterations"].get<std::size_t>());
  EXPECT_TRUE(j["history"][0].contains("policy_changes"));
  // The learning curve ends at the run's own score: the last iteration's weights are the final.
  const nlohmann::json& last = j["history"].back();
  EXPECT_EQ(last["fraction_optimal"], j["fraction_optimal"]);
  EXPECT_EQ(last["mse"], j["mse"]);
  for (const nlohmann::json& h : j["history"]) {
    EXPECT_GE(h["fraction_optimal"].get<double>(), 0.0);
    EXPECT_LE(h["fraction_optimal"].get<double>(), 1.0);
  }
  // One weight per feature: 4 actions x 12 kernels.
  const std::string weights = ReadAll(folder.File("w.csv"));
  EXPECT_EQ(std::count(weights.begin(), weights.end(), '\n'), 1 + 48);
  EXPECT_THAT(weights, HasSubstr("feature,action,kernel,weight\n0,up,0,"));
  // The state table's error column is |v_hat - v_star|.
  const std::string table = ReadAll(folder.File("s.csv"));
  EXPECT_THAT(table, HasSubstr(",error,q_up,q_down,q_left,q_right\n"));
  // A sample set that never reaches the goal is flagged and said.
  const CommandResult blind = Ggk("lspi --domain maze:" + testing::MazePath("sutton") +
                                  " --walks 1 --length 2 --seed 5 --kernels 2 --json");
  ASSERT_EQ(blind.status, 0) << blind.err;
  const nlohmann::json b = nlohmann::json::parse(blind.out);
  EXPECT_THAT(b["flags"].dump(), HasSubstr("no-goal-sampled"));
  EXPECT_THAT(b["warnings"].dump(), HasSubstr("no sample enters a goal"));
}

}  // namespace
}  // namespace ggk
