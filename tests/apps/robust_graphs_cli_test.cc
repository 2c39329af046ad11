// Noisy domains and robust sample graphs through the command line (docs/robust-graphs.md): the
// noise suffix, ggk graph --diagnose against the graph it writes, --graph-method on ggk lspi
// against the experiment runner's graph key, and the refusals.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "ggk/graph/graph_file.h"
#include "testing/cli_runner.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using testing::CommandResult;
using testing::Ggk;
using ::testing::HasSubstr;
using testing::ReadAll;

const std::string kNoisy = "'maze:" + testing::MazePath("three_room") + "@slip=0.1,teleport=0.01'";

// The rows of a CSV file, header first, split at commas.
std::vector<std::vector<std::string>> Rows(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(ReadAll(path));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
    rows.push_back(fields);
  }
  return rows;
}

TEST(GgkRobustGraphs, DiagnoseDescribesTheGraphItWrites) {
  const testing::TemporaryFolder folder;
  const CommandResult sample =
      Ggk("sample --domain " + kNoisy + " --walks 20 --length 300 --seed 2 --out " +
          folder.File("s.csv"));
  ASSERT_EQ(sample.status, 0) << sample.err;
  const CommandResult graph =
      Ggk("graph --domain " + kNoisy + " --samples " + folder.File("s.csv") +
          " --graph-method prune --diagnose " + folder.File("edges.csv") + " --out " +
          folder.File("g.mtx") + " --json");
  ASSERT_EQ(graph.status, 0) << graph.err;
  const nlohmann::json j = nlohmann::json::parse(graph.out);
  EXPECT_EQ(j["graph_method"], "prune:3:3");
  const auto rows = Rows(folder.File("edges.csv"));
  ASSERT_GT(rows.size(), 1u);
  EXPECT_EQ(rows[0][7], "shortcut_score");
  EXPECT_EQ(rows[0][9], "kept");
  const std::size_t edges = rows.size() - 1;
  EXPECT_EQ(j["diagnose"]["edges"].get<std::size_t>(), edges);
  std::size_t kept = 0;
  int transitions = 0;
  int single = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    kept += rows[i][9] == "1" ? 1 : 0;
    transitions += std::stoi(rows[i][4]);
    single += rows[i][4] == "1" ? 1 : 0;
  }
  EXPECT_EQ(j["diagnose"]["removed_by_method"].get<std::size_t>(), edges - kept);
  EXPECT_GT(edges - kept, 0u);  // teleports pruned
  EXPECT_EQ(j["diagnose"]["single_transition_edges"].get<int>(), single);
  // The kept edges are the written graph's, both arcs each.
  const Graph written = ReadGraphFile(folder.File("g.mtx"));
  EXPECT_EQ(written.num_arcs(), 2 * kept);
  // Every transition between two different states is counted once.
  int moves = 0;
  const auto samples = Rows(folder.File("s.csv"));
  for (std::size_t i = 1; i < samples.size(); ++i) moves += samples[i][0] != samples[i][3];
  EXPECT_EQ(transitions, moves);
}

TEST(GgkRobustGraphs, LspiWithAGraphMethodEqualsTheExperimentsTrial) {
  const testing::TemporaryFolder folder;
  std::string config = R"({"name": "noisy", "domain": )";
  config += "\"maze:" + testing::MazePath("three_room") + "@teleport=0.01\"";
  config += R"(, "walks": 20, "length": 300, "trials": 1, "seed": 5,
    "methods": [{"name": "GGK", "basis": "ggk", "graph": "min-count", "sigma": [5],
                 "kernels": [40]}]})";
  const CommandResult run =
      Ggk("experiment " + folder.Write("c.json", config) + " --out " + folder.File("out"));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(ReadAll(folder.File("out/config.json")), HasSubstr("\"graph\": \"min-count:2\""));
  const CommandResult lspi = Ggk("lspi --domain 'maze:" + testing::MazePath("three_room") +
                                 "@teleport=0.01' --walks 20 --length 300 --seed 5 --kernels 40 "
                                 "--sigma 5 --graph-method min-count:2 --json");
  ASSERT_EQ(lspi.status, 0) << lspi.err;
  const nlohmann::json j = nlohmann::json::parse(lspi.out);
  EXPECT_EQ(j["graph_method"], "min-count:2");
  const auto trials = Rows(folder.File("out/trials.csv"));
  ASSERT_EQ(trials.size(), 2u);
  EXPECT_EQ(trials[0][10], "fraction_optimal");
  EXPECT_EQ(std::stod(trials[1][10]), j["fraction_optimal"].get<double>());
}

TEST(GgkRobustGraphs, ContinuousDiagnoseListsTheStraddlingUnitsItSplits) {
  const testing::TemporaryFolder folder;
  const CommandResult sample =
      Ggk("sample --domain wall-room --walks 1000 --length 20 --seed 7 "
          "--out " +
          folder.File("w.csv"));
  ASSERT_EQ(sample.status, 0) << sample.err;
  const std::string common = "graph --continuous-samples " + folder.File("w.csv") +
                             " --discretize som:12x12 --json --graph-method ";
  const CommandResult naive = Ggk(common + "naive --out " + folder.File("naive.mtx"));
  ASSERT_EQ(naive.status, 0) << naive.err;
  const CommandResult split = Ggk(common + "split --out " + folder.File("split.mtx") +
                                  " --diagnose " + folder.File("units.csv"));
  ASSERT_EQ(split.status, 0) << split.err;
  const nlohmann::json a = nlohmann::json::parse(naive.out);
  const nlohmann::json b = nlohmann::json::parse(split.out);
  EXPECT_EQ(a["units"].get<int>(), 144);
  const auto& records = b["straddling_units"];
  ASSERT_GT(records.size(), 0u);
  // Both runs diagnose the same units; the split graph has one more unit per split.
  EXPECT_EQ(a["straddling_units"], records);
  EXPECT_EQ(b["units"].get<std::size_t>(), 144 + records.size());
  EXPECT_EQ(ReadGraphFile(folder.File("split.mtx")).num_nodes(), 144 + records.size());
  for (const auto& r : records) {
    double norm = 0.0;
    for (double x : r["normal"]) norm += x * x;
    EXPECT_NEAR(norm, 1.0, 1e-12);
    EXPECT_GE(r["near_transitions"].get<int>(), 30);
    EXPECT_GE(r["states_below"].get<int>(), 3);
    EXPECT_GE(r["states_above"].get<int>(), 3);
  }
  // One row per unit; the rows that came from a split are the parts of the split units.
  const auto rows = Rows(folder.File("units.csv"));
  ASSERT_EQ(rows.size(), 145 + records.size());
  EXPECT_EQ(rows[0][0], "unit");
  std::set<int> split_units;
  for (const auto& r : records) split_units.insert(r["unit"].get<int>());
  std::size_t parts = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const bool part = rows[i][2] == "1";
    parts += part ? 1 : 0;
    EXPECT_EQ(part, split_units.contains(std::stoi(rows[i][1]))) << i;
  }
  EXPECT_EQ(parts, split_units.size() + records.size());
}

TEST(GgkRobustGraphs, RefusesBadNoiseAndMethodsWithOneLine) {
  const std::string maze = "maze:" + testing::MazePath("three_room");
  for (const auto& [command, message] : std::vector<std::pair<std::string, std::string>>{
           {"solve --domain '" + maze + "@slip=1'", "slip=1 must be at least 0 and less than 1"},
           {"solve --domain '" + maze + "@wind=0.1'", "unknown noise key 'wind'"},
           {"solve --domain chain@slip=0.1", "deterministic domains"},
           {"lspi --domain " + maze + " --graph-method prune:0.5", "greater than 1"},
           {"lspi --domain " + maze + " --graph-method split", "continuous states' unit graphs"},
           {"lspi --domain wall-room --graph-method min-count:2", "naive or split"},
       }) {
    const CommandResult r = Ggk(command);
    EXPECT_EQ(r.status, 2) << command;
    EXPECT_THAT(r.err, HasSubstr(message)) << command;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  // The dense teleport rows count against the memory budget before anything is built: exit 3.
  ::setenv("GGK_MEMORY_LIMIT", "20000000", 1);
  const CommandResult big =
      Ggk("solve --domain 'maze:" + testing::SourcePath("data/tuning/layouts/layout_13.txt") +
          "@teleport=0.01'");
  ::unsetenv("GGK_MEMORY_LIMIT");
  EXPECT_EQ(big.status, 3) << big.err;
  EXPECT_THAT(big.err, HasSubstr("the teleport rows of the true model"));
  // The exact model of a noisy maze solves.
  const CommandResult solve = Ggk("solve --domain '" + maze + "@slip=0.2,teleport=0.01' --json");
  ASSERT_EQ(solve.status, 0) << solve.err;
  EXPECT_THAT(solve.out, HasSubstr("@slip=0.2,teleport=0.01"));
}

}  // namespace
}  // namespace ggk
