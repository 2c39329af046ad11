// End-to-end tests of `ggk graph` and `ggk sp`.

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ggk/graph/graph_file.h"
#include "ggk/graph/shortest_path_engine.h"
#include "testing/cli_runner.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using testing::CommandResult;
using testing::Ggk;
using ::testing::HasSubstr;
using testing::ReadAll;
using testing::Shell;

class GgkSp : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string maze = " --domain maze:" + testing::MazePath("three_room");
    ASSERT_EQ(
        Ggk("sample" + maze + " --walks 10 --length 200 --seed 4 --out " + folder_.File("s.csv"))
            .status,
        0);
    const CommandResult run = Ggk("graph" + maze + " --samples " + folder_.File("s.csv") +
                                  " --out " + folder_.File("g.mtx"));
    ASSERT_EQ(run.status, 0) << run.err;
    ASSERT_EQ(Ggk("graph" + maze + " --samples " + folder_.File("s.csv") + " --out " +
                  folder_.File("g.gr"))
                  .status,
              0);
  }
  testing::TemporaryFolder folder_;
};

TEST_F(GgkSp, EveryEngineReportsTheSameChecksumAsTheLibrary) {
  const Graph graph = ReadGraphFile(folder_.File("g.mtx"));
  EXPECT_EQ(graph, ReadGraphFile(folder_.File("g.gr")));
  auto engine = ShortestPathEngine::Create(graph, ShortestPathEngine::Options());
  std::vector<NodeId> sources;
  for (NodeId k = 0; k < 5; ++k) sources.push_back(k * graph.num_nodes() / 5);
  const DistanceTable table = engine->ManyToAll(sources);
  double expected = 0.0;
  for (std::size_t i = 0; i < 5; ++i) {
    for (double d : table.Row(i)) expected += std::isfinite(d) ? d : 0.0;
  }
  for (const char* e : {"naive", "binary", "binary-lazy", "fibonacci", "alt", "bfs"}) {
    for (const char* file : {"g.mtx", "g.gr"}) {
      const CommandResult run = Ggk(std::string("sp --graph ") + folder_.File(file) + " --engine " +
                                    e + " --num-sources 5 --threads 2 --json");
      ASSERT_EQ(run.status, 0) << run.err;
      const nlohmann::json j = nlohmann::json::parse(run.out);
      EXPECT_EQ(j["checksum"].get<double>(), expected) << e;
      EXPECT_EQ(j["queries"], 5);
      EXPECT_EQ(j["engine"], e);
      EXPECT_EQ(j["nodes"], graph.num_nodes());
      for (const char* key :
           {"arcs", "load_ms", "preprocess_ms", "mean_query_ms", "mean_settled"}) {
        EXPECT_TRUE(j.contains(key)) << key;
      }
    }
  }
}

TEST_F(GgkSp, CompareAlternatesEnginesAndReportsStatisticsNamedAsMeansOrTotals) {
  const CommandResult run =
      Ggk("sp --graph " + folder_.File("g.gr") +
          " --compare binary,fibonacci,alt,bfs --num-sources 4 --repetitions 3 --warmup 1 "
          "--threads 2 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json list = nlohmann::json::parse(run.out);
  ASSERT_TRUE(list.is_array());
  ASSERT_EQ(list.size(), 4u);
  const Graph graph = ReadGraphFile(folder_.File("g.gr"));
  for (const nlohmann::json& j : list) {
    const std::string e = j["engine"];
    EXPECT_EQ(j["checksum"], list[0]["checksum"]) << e;
    EXPECT_EQ(j["queries"], 4);
    EXPECT_EQ(j["repetitions"], 3);
    EXPECT_EQ(j["warmup"], 1);
    EXPECT_EQ(j["threads"], 2);
    EXPECT_EQ(j["sources"].size(), 4u);
    EXPECT_EQ(j["graph"], folder_.File("g.gr"));
    EXPECT_EQ(j["engine_options"]["landmarks"], 16);
    // Statistics over the 3 x 4 measured queries, in order, and counters as means and totals.
    EXPECT_LE(j["min_query_ms"].get<double>(), j["median_query_ms"].get<double>()) << e;
    EXPECT_LE(j["median_query_ms"].get<double>(), j["max_query_ms"].get<double>()) << e;
    EXPECT_LE(j["min_query_ms"].get<double>(), j["mean_query_ms"].get<double>()) << e;
    EXPECT_LE(j["mean_query_ms"].get<double>(), j["max_query_ms"].get<double>()) << e;
    EXPECT_GT(j["queries_per_second"].get<double>(), 0.0) << e;
    EXPECT_EQ(j["total_settled"].get<double>(), 12 * j["mean_settled"].get<double>()) << e;
    EXPECT_EQ(j["total_pushes"].get<double>(), 12 * j["mean_pushes"].get<double>()) << e;
    // One-to-all settles every node reachable from each source, whatever the engine.
    EXPECT_LE(j["mean_settled"].get<double>(), graph.num_nodes()) << e;
  }
  // ALT's landmarks are preprocessing, timed apart from the queries.
  EXPECT_GT(list[2]["preprocess_ms"].get<double>(), 0.0);
  const CommandResult text = Ggk("sp --graph " + folder_.File("g.gr") +
                                 " --compare binary,binary-lazy --random-pairs 20 --repetitions 2");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_THAT(text.out, HasSubstr("mean settled"));
  EXPECT_THAT(text.out, HasSubstr("every engine gave the same distances"));
  EXPECT_THAT(text.out, HasSubstr("20 point-to-point queries"));
  const CommandResult twice =
      Ggk("sp --graph " + folder_.File("g.gr") + " --compare binary,binary");
  EXPECT_EQ(twice.status, 2);
  EXPECT_THAT(twice.err, HasSubstr("names engine 'binary' twice"));
  const CommandResult zero = Ggk("sp --graph " + folder_.File("g.gr") + " --repetitions 0");
  EXPECT_EQ(zero.status, 2);
}

TEST_F(GgkSp, PlotEnginesDrawsComparisonsAcrossGraphSizes) {
  std::string inputs;
  for (const char* size : {"20x20", "40x40"}) {
    const std::string grid = folder_.File(std::string("grid") + size + ".gr");
    ASSERT_EQ(
        Ggk(std::string("graph --random-grid ") + size + " --grid-weights random --out " + grid)
            .status,
        0);
    const CommandResult run =
        Ggk("sp --graph " + grid +
            " --compare binary,radix,bidirectional,bidirectional-alt --random-pairs 30 --json");
    ASSERT_EQ(run.status, 0) << run.err;
    const std::string json = folder_.Write(std::string("sp") + size + ".json", run.out);
    inputs += " " + json;
  }
  const std::string png = folder_.File("engines.png");
  const CommandResult plot =
      Shell(testing::SourcePath("scripts/plot") + " engines" + inputs + " --out " + png);
  ASSERT_EQ(plot.status, 0) << plot.err;
  EXPECT_EQ(ReadAll(png).substr(1, 3), "PNG");
  const std::string bad = folder_.Write("bad.json", "{\"engine\": \"binary\"}");
  const CommandResult refused =
      Shell(testing::SourcePath("scripts/plot") + " engines " + bad + " --out " + png);
  EXPECT_EQ(refused.status, 2);
  EXPECT_THAT(refused.err, HasSubstr("not the JSON of ggk sp --json"));
}

// scripts/sp-bidirectional-ratio: each seed's ratio is ALT's mean settled count over
// bidirectional ALT's in `ggk sp --seed S` (recomputed here for both seeds), and the interval is
// the mean's 95% t interval (df = 1: t = 12.706).
TEST_F(GgkSp, BidirectionalRatioScriptGivesTheSeedsMeanAndInterval) {
  const std::string grid = folder_.File("grid.gr");
  ASSERT_EQ(Ggk("graph --random-grid 30x30 --grid-weights random --out " + grid).status, 0);
  std::vector<double> ratios;
  for (int seed : {1, 2}) {
    const CommandResult run =
        Ggk("sp --graph " + grid + " --compare alt,bidirectional-alt --random-pairs 40 --seed " +
            std::to_string(seed) + " --json");
    ASSERT_EQ(run.status, 0) << run.err;
    const nlohmann::json rows = nlohmann::json::parse(run.out);
    ratios.push_back(rows[0]["mean_settled"].get<double>() / rows[1]["mean_settled"].get<double>());
  }
  const std::string script = testing::SourcePath("scripts/sp-bidirectional-ratio");
  const CommandResult table =
      Shell(script + " " + grid + " --seeds 2 --pairs 40 --target 1.2 --ggk " +
            ggk::testing::GgkBinary());
  ASSERT_EQ(table.status, 0) << table.err;
  const double mean = (ratios[0] + ratios[1]) / 2.0;
  // The script's arithmetic (scripts/ggk_stats.py mean_ci), step by step.
  const double sd =
      std::sqrt((ratios[0] - mean) * (ratios[0] - mean) + (ratios[1] - mean) * (ratios[1] - mean));
  const double half = 12.706 * sd / std::sqrt(2.0);
  const std::string verdict = mean - half >= 1.2  ? "met"
                              : mean + half < 1.2 ? "missed"
                                                  : "inconclusive";
  EXPECT_THAT(table.out, HasSubstr(fmt::format("| grid.gr | 2 | {:.3f} | {:.3f} to {:.3f} |", mean,
                                               mean - half, mean + half)));
  EXPECT_THAT(table.out, HasSubstr("| " + verdict + " |"));
  for (const std::string& bad : {std::string("--seeds 1"), std::string("--pairs x"),
                                 std::string("--frobnicate"), std::string("--target -1")}) {
    const CommandResult refused = Shell(script + " " + grid + " " + bad);
    EXPECT_EQ(refused.status, 2) << bad;
    EXPECT_THAT(refused.err, HasSubstr("scripts/sp-bidirectional-ratio: ")) << bad;
  }
  const CommandResult missing = Shell(script + " " + folder_.File("none.gr"));
  EXPECT_EQ(missing.status, 2);
  EXPECT_THAT(missing.err, HasSubstr("does not exist"));
}

TEST_F(GgkSp, PathsAreShortestRoutesOfTheGraph) {
  const Graph graph = ReadGraphFile(folder_.File("g.gr"));
  const auto query = ShortestPathEngine::Create(graph, {})->CreateQuery();
  ASSERT_EQ(Ggk("sp --graph " + folder_.File("g.gr") + " --sources 3,10 --paths " +
                folder_.File("tree.csv"))
                .status,
            0);
  std::istringstream tree(ReadAll(folder_.File("tree.csv")));
  std::string line;
  std::getline(tree, line);
  EXPECT_EQ(line, "node,pred_3,pred_10");
  std::vector<double> from3(graph.num_nodes());
  query->OneToAll(3, from3);
  const auto weight = [&](NodeId u, NodeId v) {
    const auto heads = graph.Neighbors(u);
    for (std::size_t k = 0; k < heads.size(); ++k) {
      if (heads[k] == v) return graph.Weights(u)[k];
    }
    return std::nan("");
  };
  int checked = 0;
  for (NodeId v = 0; std::getline(tree, line); ++v) {
    const long pred = std::stol(line.substr(line.find(',') + 1));
    if (v == 3 || std::isinf(from3[v])) {
      EXPECT_EQ(pred, -1) << line;
      continue;
    }
    // The predecessor's arc is tight: d(pred) + w(pred, v) = d(v).
    const auto u = static_cast<NodeId>(pred);
    EXPECT_EQ(from3[u] + weight(u, v), from3[v]) << line;
    ++checked;
  }
  EXPECT_GT(checked, 10);
  const std::string pairs = folder_.Write("pairs.txt", "0 5\n7 2\n");
  ASSERT_EQ(Ggk("sp --graph " + folder_.File("g.gr") + " --engine alt --pairs " + pairs +
                " --paths " + folder_.File("routes.csv"))
                .status,
            0);
  std::istringstream routes(ReadAll(folder_.File("routes.csv")));
  std::getline(routes, line);
  EXPECT_EQ(line, "source,target,distance,path");
  while (std::getline(routes, line)) {
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
    ASSERT_GE(f.size(), 3u);
    if (f[2] == "inf") continue;
    std::istringstream nodes(f[3]);
    std::vector<NodeId> path;
    for (NodeId v; nodes >> v;) path.push_back(v);
    ASSERT_FALSE(path.empty()) << line;
    EXPECT_EQ(path.front(), static_cast<NodeId>(std::stoul(f[0])));
    EXPECT_EQ(path.back(), static_cast<NodeId>(std::stoul(f[1])));
    double length = 0.0;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) length += weight(path[i], path[i + 1]);
    EXPECT_EQ(length, std::stod(f[2])) << line;
  }
}

TEST_F(GgkSp, WritesDistanceTablesAndPairDistances) {
  const Graph graph = ReadGraphFile(folder_.File("g.gr"));
  auto engine = ShortestPathEngine::Create(graph, ShortestPathEngine::Options());
  const auto query = engine->CreateQuery();
  ASSERT_EQ(
      Ggk("sp --graph " + folder_.File("g.gr") + " --sources 3,10 --out " + folder_.File("d.csv"))
          .status,
      0);
  std::istringstream table(ReadAll(folder_.File("d.csv")));
  std::string line;
  std::getline(table, line);
  EXPECT_EQ(line, "node,d_3,d_10");
  std::vector<double> from3(graph.num_nodes());
  query->OneToAll(3, from3);
  for (NodeId v = 0; std::getline(table, line); ++v) {
    const std::string field = line.substr(line.find(',') + 1, line.rfind(',') - line.find(',') - 1);
    EXPECT_EQ(field == "inf" ? kUnreachable : std::stod(field), from3[v]) << line;
  }
  const std::string pairs = folder_.Write("pairs.txt", "# source target\n0 5\n\n7 2\n3 3\n");
  ASSERT_EQ(Ggk("sp --graph " + folder_.File("g.gr") + " --engine alt --pairs " + pairs +
                " --out " + folder_.File("p.csv"))
                .status,
            0);
  std::istringstream rows(ReadAll(folder_.File("p.csv")));
  std::getline(rows, line);
  EXPECT_EQ(line, "source,target,distance");
  for (const auto& [s, t] : std::vector<std::pair<NodeId, NodeId>>{{0, 5}, {7, 2}, {3, 3}}) {
    ASSERT_TRUE(std::getline(rows, line));
    EXPECT_EQ(line, fmt::format("{},{},{}", s, t, query->PointToPoint(s, t)));
  }
}

TEST_F(GgkSp, BadInputExitsWithStatusTwo) {
  const std::string g = " --graph " + folder_.File("g.gr");
  CommandResult run = Ggk("sp" + g + " --sources 0 --random-pairs 5");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("at most one of"));
  run = Ggk("sp" + g + " --sources 0,100000");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("node 100000 is outside"));
  run = Ggk("sp" + g + " --engine dial");
  EXPECT_EQ(run.status, 2);
  const std::string bad = folder_.Write("bad.gr", "p sp 3 1\na 1 4 1\n");
  run = Ggk("sp --graph " + bad);
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr(bad + ":2:5: head 4 is outside [1, 3]"));
  const std::string weighted = folder_.Write("w.gr", "p sp 2 1\na 1 2 3\n");
  run = Ggk("sp --graph " + weighted + " --engine bfs");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("needs unit weights"));
  const std::string pairs = folder_.Write("pairs.txt", "0 1\n1 99999\n");
  run = Ggk("sp" + g + " --pairs " + pairs);
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr(pairs + ":2:3: target 99999 is outside"));
  run = Ggk("graph --random-grid 10by10 --out " + folder_.File("x.gr"));
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("WIDTHxHEIGHT"));
}

TEST(GgkGraph, GeneratesBenchmarkGraphs) {
  testing::TemporaryFolder folder;
  ASSERT_EQ(
      Ggk("graph --random-grid 30x20 --grid-weights random --seed 3 --out " + folder.File("g.mtx"))
          .status,
      0);
  const Graph g = ReadGraphFile(folder.File("g.mtx"));
  EXPECT_TRUE(g.is_symmetric());
  EXPECT_FALSE(g.has_unit_weights());
  ASSERT_EQ(Ggk("graph --knn 200 --dimension 3 --k 4 --out " + folder.File("k.gr")).status, 0);
  EXPECT_EQ(ReadGraphFile(folder.File("k.gr")).num_nodes(), 200u);
}

}  // namespace
}  // namespace ggk
