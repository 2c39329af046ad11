// scripts/verdicts and scripts/plot errors on small experiments named like the reproduction's,
// their numbers checked against a computation here from the tables the runner wrote.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "ggk/validation/policy_error_record.h"
#include "ggk/validation/trial_table.h"
#include "testing/cli_runner.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using testing::CommandResult;
using testing::Ggk;
using ::testing::HasSubstr;
using testing::ReadAll;
using testing::Shell;

std::string Fixed(double v, int digits) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(digits);
  out << v;
  return out.str();
}

class Verdicts : public ::testing::Test {
 protected:
  void Run(const std::string& name, const std::string& maze, const std::string& methods,
           const std::string& extra = "") {
    const std::string config =
        folder_.Write(name + ".json",
                      "{\"name\": \"" + name + "\", \"domain\": \"maze:" + testing::MazePath(maze) +
                          "\", \"walks\": 6, \"length\": 120, \"trials\": 4, \"seed\": 5" + extra +
                          ", \"methods\": [" + methods + "]}");
    const CommandResult run =
        Ggk("experiment " + config + " --jobs 2 --out " + folder_.File("results/" + name));
    ASSERT_EQ(run.status, 0) << run.err;
  }
  // The figure 1-4 experiment: the four families on the two-room maze, with policy errors.
  void RunFig14() {
    Run("fig1-4", "two_room",
        "{\"name\": \"GGK\", \"basis\": \"ggk\", \"sigma\": 5, \"kernels\": 8},"
        "{\"name\": \"OGK\", \"basis\": \"ogk\", \"extension\": \"copy\", \"sigma\": 5, "
        "\"kernels\": 8},"
        "{\"name\": \"GLE\", \"basis\": \"gle\", \"kernels\": 8},"
        "{\"name\": \"DW\", \"basis\": \"dw\", \"kernels\": 8}",
        ", \"policy_errors\": true");
  }
  testing::TemporaryFolder folder_;
};

TEST_F(Verdicts, TablesFollowTheTrialsAndReplaceTheReportsBlocks) {
  ASSERT_NO_FATAL_FAILURE(RunFig14());
  std::string sweep;
  for (const char* family : {"GGK", "OGK"}) {
    sweep += std::string(sweep.empty() ? "" : ",") + "{\"name\": \"" + family +
             "\", \"basis\": \"" + (family[0] == 'G' ? "ggk" : "ogk") +
             "\", \"sigma\": [1, 5, 9], \"kernels\": [4, 8]}";
  }
  ASSERT_NO_FATAL_FAILURE(Run("fig8-9-sutton", "sutton",
                              sweep +
                                  ",{\"name\": \"GLE\", \"basis\": \"gle\", \"kernels\": [4, 8]},"
                                  "{\"name\": \"DW\", \"basis\": \"dw\", \"kernels\": [4, 8]}"));
  const std::string report =
      folder_.Write("report.md",
                    "# report\n<!-- verdicts:fig3-4 -->\nstale\n<!-- /verdicts:fig3-4 -->\nmiddle\n"
                    "<!-- verdicts:fig8-9 -->\n<!-- /verdicts:fig8-9 -->\n<!-- verdicts:fig10 -->\n"
                    "<!-- /verdicts:fig10 -->\n<!-- verdicts:tails -->\n<!-- /verdicts:tails -->\n"
                    "<!-- verdicts:fig9-means -->\n<!-- /verdicts:fig9-means -->\n"
                    "<!-- verdicts:fig10-times -->\n<!-- /verdicts:fig10-times -->\nend\n");
  const CommandResult run =
      Shell(testing::SourcePath("scripts/verdicts") + " " + folder_.File("results") + " --ggk " +
            ggk::testing::GgkBinary() + " --out " + folder_.File("v.md") + " --into " + report);
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string text = ReadAll(report);
  EXPECT_THAT(text, ::testing::Not(HasSubstr("stale")));
  EXPECT_THAT(text, HasSubstr("middle"));
  EXPECT_THAT(text, HasSubstr("Fig. 4b: OGK errs"));
  EXPECT_THAT(text, HasSubstr("the tail effect of wide OGKs"));
  EXPECT_THAT(text, HasSubstr("costs less than LSPI"));
  EXPECT_THAT(text, HasSubstr("| sutton | GGK:1 | 4 |"));
  // Fig. 4a: GGK optimal in k of 4 trials, with the 95% Wilson interval computed here.
  int k = 0;
  for (const TrialRecord& r : ReadTrialFile(folder_.File("results/fig1-4/trials.csv"))) {
    if (r.method == "GGK" && r.goal == "absorbing") k += r.fraction_optimal == 1.0;
  }
  const double n = 4, z = 1.959963984540054, p = k / n;
  const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n);
  EXPECT_THAT(text, HasSubstr("optimal in " + std::to_string(k) +
                              " of 4 trials, 95% Wilson "
                              "interval [" +
                              Fixed(std::max(0.0, centre - half), 2) + ", " +
                              Fixed(std::min(1.0, centre + half), 2) + "]"));
  // Fig. 4b: OGK's per-trial share of wrong actions at x = 10, y = 2..9 minus elsewhere.
  std::map<StateId, std::pair<int, int>> cells;
  {
    std::istringstream in(ReadAll(folder_.File("results/fig1-4/policy_errors.csv")));
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::vector<std::string> f;
      std::stringstream fields(line);
      for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
      if (f[0] == "absorbing" && f[1] == "OGK")
        cells[std::stoi(f[4])] = {std::stoi(f[5]), std::stoi(f[6])};
    }
  }
  std::set<StateId> region;
  for (const auto& [s, xy] : cells) {
    if (xy.first == 10 && xy.second >= 2 && xy.second <= 9) region.insert(s);
  }
  ASSERT_EQ(region.size(), 8u);
  double mean = 0.0;
  for (int t = 0; t < 4; ++t) {
    const std::string file =
        folder_.File("results/fig1-4/trials/errors_000" + std::to_string(t) + ".csv");
    for (const PolicyErrorRecord& r : ReadPolicyErrorFile(file, 1000)) {
      if (r.method != "OGK" || r.goal != "absorbing") continue;
      int in_region = 0;
      for (StateId s : r.not_locally_optimal) in_region += region.count(s) > 0;
      const int elsewhere = static_cast<int>(r.not_locally_optimal.size()) - in_region;
      mean += (in_region / 8.0 - elsewhere / static_cast<double>(cells.size() - 8)) / 4.0;
    }
  }
  std::ostringstream expected;
  expected << "minus elsewhere, per trial: " << (mean >= 0 ? "+" : "") << Fixed(mean, 3);
  EXPECT_THAT(text, HasSubstr(expected.str()));

  // Fig. 3a, a printed value: the equivalence rule against +-25% of 1.03e-2, from the 95% t
  // interval of GGK's MSE computed here (t quantile 3.182 at 3 degrees of freedom).
  std::vector<double> mse;
  for (const TrialRecord& r : ReadTrialFile(folder_.File("results/fig1-4/trials.csv"))) {
    if (r.method == "GGK" && r.goal == "absorbing") mse.push_back(r.mse);
  }
  ASSERT_EQ(mse.size(), 4u);
  double m = 0.0, v = 0.0;
  for (double x : mse) m += x / 4;
  for (double x : mse) v += (x - m) * (x - m) / 3;
  const double h = 3.182 * std::sqrt(v / 4);
  const double lo = 1.03e-2 * 0.75, hi = 1.03e-2 * 1.25;
  const std::string rule = (m - h >= lo && m + h <= hi) ? "reproduced"
                           : (m + h < lo || m - h > hi) ? "not reproduced"
                                                        : "inconclusive";
  const std::size_t row = text.find("| Fig. 3a: GGK's MSE is 0.0103 |");
  ASSERT_NE(row, std::string::npos);
  const std::string line = text.substr(row, text.find('\n', row) - row);
  EXPECT_THAT(line, HasSubstr("(equivalence, TOST) | **" + rule + "** |")) << line;
  // The best-family claim compares each family at its own best width.
  EXPECT_THAT(text, HasSubstr("GGK is the best family, each family at its own best width"));
  EXPECT_THAT(text, HasSubstr("by t and signed rank"));
}

// Split from the test above (which would take over 30 s under the sanitizers): the same figure
// 1-4 results drawn as a frequency map, and the requests scripts/plot and scripts/verdicts refuse.
TEST_F(Verdicts, ErrorMapDrawsAndBadRequestsAreRefused) {
  ASSERT_NO_FATAL_FAILURE(RunFig14());
  // The frequency map draws; bad requests exit 2 with the reason.
  const std::string errors = folder_.File("results/fig1-4/policy_errors.csv");
  const std::string plot = testing::SourcePath("scripts/plot") + " errors " + errors + " --maze " +
                           testing::MazePath("two_room");
  const CommandResult drawn = Shell(plot + " --method OGK --out " + folder_.File("e.png"));
  ASSERT_EQ(drawn.status, 0) << drawn.err;
  EXPECT_EQ(ReadAll(folder_.File("e.png")).substr(1, 3), "PNG");
  const CommandResult unknown = Shell(plot + " --method XYZ --out " + folder_.File("x.png"));
  EXPECT_EQ(unknown.status, 2);
  EXPECT_THAT(unknown.err, HasSubstr("no rows of method XYZ"));
  const CommandResult column =
      Shell(plot + " --method OGK --column v_hat --out " + folder_.File("x.png"));
  EXPECT_EQ(column.status, 2);
  EXPECT_THAT(column.err, HasSubstr("--column must be"));
  // A report without a section's block, and a folder without results, are refused.
  const std::string bare = folder_.Write("bare.md", "# no blocks\n");
  const CommandResult no_block =
      Shell(testing::SourcePath("scripts/verdicts") + " " + folder_.File("results") + " --ggk " +
            ggk::testing::GgkBinary() + " --out " + folder_.File("v2.md") + " --into " + bare);
  EXPECT_EQ(no_block.status, 2);
  EXPECT_THAT(no_block.err, HasSubstr("no block <!-- verdicts:fig3-4 -->"));
  EXPECT_EQ(ReadAll(bare), "# no blocks\n");
  const CommandResult empty = Shell(testing::SourcePath("scripts/verdicts") + " " +
                                    folder_.File("nothing") + " --out " + folder_.File("v3.md"));
  EXPECT_EQ(empty.status, 2);
  EXPECT_THAT(empty.err, HasSubstr("no fig1-4"));
}

}  // namespace
}  // namespace ggk
