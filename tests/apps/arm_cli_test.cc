// End-to-end runs of the arm (paper section 6.1) through the command line: solve, lspi with its
// success rate and trajectory, and a one-trial experiment with the success_rate column.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "ggk/domains/arm_domain.h"
#include "testing/cli_runner.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using testing::CommandResult;
using testing::Ggk;
using testing::ReadAll;

std::vector<std::vector<std::string>> Rows(const std::string& path) {
  std::istringstream in(ReadAll(path));
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream ls(line);
    std::string f;
    while (std::getline(ls, f, ',')) fields.push_back(f);
    if (!line.empty() && line.back() == ',') fields.push_back("");
    rows.push_back(fields);
  }
  return rows;
}

const std::string kArm = "arm:" + testing::SourcePath("data/arm/paper.json");

TEST(GgkArm, SolveWritesJointAnglesAndCounts) {
  testing::TemporaryFolder folder;
  const CommandResult run = Ggk("solve --domain " + kArm + " --json --out " + folder.File("v.csv"));
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  // The reconstruction's declared shape (scripts/arm-reconstruction, docs/arm.md): 1606 free
  // configurations, 16 goals, one connected free space around one island obstacle.
  EXPECT_EQ(j["states"], 1606);
  EXPECT_EQ(j["goals"], 16);
  EXPECT_EQ(j["unreachable_states"], 0);
  EXPECT_EQ(j["colliding_configurations"], 37 * 59 - 1606);
  EXPECT_EQ(j["components"], 1);
  EXPECT_EQ(j["obstacle_regions"], 1);
  EXPECT_EQ(j["obstacle_regions_at_edge"], 0);
  const auto rows = Rows(folder.File("v.csv"));
  ASSERT_EQ(rows.size(), 1607u);
  EXPECT_EQ(rows[0][1], "theta1");
  EXPECT_EQ(rows[0][2], "theta2");
  EXPECT_EQ(rows[0][7], "q_shoulder+");
  EXPECT_EQ(rows[0][10], "q_elbow-");
}

// The shape ggk solve reports (components of the moves, regions of colliding configurations and
// whether they touch an edge of the joint ranges) against a breadth-first search over the joint
// grid of the state file. Sweeps are not checked here, so a move is allowed exactly when both
// neighbouring configurations are free, which the search assumes.
struct GridShape {
  int components = 0;
  int regions = 0;
  int regions_at_edge = 0;
};

GridShape SearchGrid(const std::vector<std::vector<std::string>>& rows, int rows1, int rows2,
                     double min1, double min2, double step) {
  std::vector<int> free(static_cast<std::size_t>(rows1) * rows2, 0);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const int a = static_cast<int>(std::lround((std::stod(rows[i][1]) - min1) / step));
    const int b = static_cast<int>(std::lround((std::stod(rows[i][2]) - min2) / step));
    free[static_cast<std::size_t>(a) * rows2 + b] = 1;
  }
  GridShape shape;
  std::vector<int> seen(free.size(), 0);
  for (int kind : {1, 0}) {
    for (std::size_t start = 0; start < free.size(); ++start) {
      if (free[start] != kind || seen[start]) continue;
      bool at_edge = false;
      std::vector<std::size_t> stack{start};
      seen[start] = 1;
      while (!stack.empty()) {
        const std::size_t c = stack.back();
        stack.pop_back();
        const int a = static_cast<int>(c) / rows2, b = static_cast<int>(c) % rows2;
        if (a == 0 || b == 0 || a == rows1 - 1 || b == rows2 - 1) at_edge = true;
        const int da[4] = {1, -1, 0, 0}, db[4] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
          const int x = a + da[k], y = b + db[k];
          if (x < 0 || y < 0 || x >= rows1 || y >= rows2) continue;
          const std::size_t n = static_cast<std::size_t>(x) * rows2 + y;
          if (free[n] == kind && !seen[n]) {
            seen[n] = 1;
            stack.push_back(n);
          }
        }
      }
      if (kind == 1) {
        ++shape.components;
      } else {
        ++shape.regions;
        if (at_edge) ++shape.regions_at_edge;
      }
    }
  }
  return shape;
}

TEST(GgkArm, SolveReportsTheShapeOfTheJointSpace) {
  testing::TemporaryFolder folder;
  // An island (a disc out of link 1's reach), a band (a disc that link 1 meets) and two islands.
  const std::string island =
      R"("obstacles": [{"type": "disc", "center": [0, 1.85], "radius": 0.8}])";
  const std::string band = R"("obstacles": [{"type": "disc", "center": [0, 1.1], "radius": 0.47}])";
  const std::string two = R"("obstacles": [{"type": "disc", "center": [-1.2, 1.2], "radius": 0.25},
                                          {"type": "disc", "center": [1.2, 1.2], "radius": 0.25}])";
  // What each should look like: one region inside one free space; a region from edge to edge
  // that splits the free space; two regions (each touching the elbow's range edge).
  const std::vector<std::vector<int>> expected = {{1, 1, 0}, {2, 1, 1}, {1, 2, 2}};
  int checked = 0;
  for (const std::string& obstacles : {island, band, two}) {
    const std::string tag = std::to_string(checked);
    std::string text = R"({"links": [1, 1], "base": [0, 0], "theta1": {"min": 0, "max": 180},
        "theta2": {"min": -140, "max": 140}, "step_deg": 5, "check_sweep": false, )";
    text += obstacles;
    text += R"(, "object": {"center": [0, 0.3], "radius": 2.5}})";
    const std::string path = folder.Write("arm" + tag + ".json", text);
    const std::string csv = folder.File("v" + tag + ".csv");
    const CommandResult run = Ggk("solve --domain arm:" + path + " --json --out " + csv);
    ASSERT_EQ(run.status, 0) << run.err;
    const nlohmann::json j = nlohmann::json::parse(run.out);
    const GridShape oracle = SearchGrid(Rows(csv), 37, 57, 0, -140, 5);
    EXPECT_EQ(j["components"], oracle.components) << obstacles;
    EXPECT_EQ(j["obstacle_regions"], oracle.regions) << obstacles;
    EXPECT_EQ(j["obstacle_regions_at_edge"], oracle.regions_at_edge) << obstacles;
    EXPECT_EQ((std::vector<int>{oracle.components, oracle.regions, oracle.regions_at_edge}),
              expected[checked]);
    ++checked;
  }
  EXPECT_EQ(checked, 3);
}

// The trajectory is a path of the arm: one step on one joint per row, every pose collision-free
// by the geometry's own test, ending at a goal exactly when the JSON says so; the success rate is
// the share of non-goal states whose reaches_goal is 1.
TEST(GgkArm, LspiReportsSuccessRateAndAValidTrajectory) {
  testing::TemporaryFolder folder;
  const CommandResult run = Ggk(
      "lspi --domain " + kArm +
      " --walks 20 --length 500 --seed 3 --kernels 20 --sigma 10 --json --out " +
      folder.File("states.csv") + " --trajectory-from A --trajectory-out " + folder.File("a.csv"));
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  const double success = j["success_rate"].get<double>();
  EXPECT_GE(success, 0.0);
  EXPECT_LE(success, 1.0);
  EXPECT_EQ(j["test_starts"], 1606 - 16);
  const auto states = Rows(folder.File("states.csv"));
  const auto column = std::find(states[0].begin(), states[0].end(), "reaches_goal");
  ASSERT_NE(column, states[0].end());
  const auto at = static_cast<std::size_t>(column - states[0].begin());
  int reached = 0, starts = 0;
  for (std::size_t i = 1; i < states.size(); ++i) {
    if (states[i][3] == "1") continue;
    ++starts;
    reached += states[i][at] == "1";
  }
  EXPECT_EQ(starts, 1590);
  EXPECT_DOUBLE_EQ(success, static_cast<double>(reached) / starts);

  const ArmDomain arm =
      ArmDomain::FromFile(testing::SourcePath("data/arm/paper.json"), ArmDomain::Options());
  const auto path = Rows(folder.File("a.csv"));
  ASSERT_GE(path.size(), 2u);  // header and the start
  EXPECT_EQ(path[0][7], "hand_x");
  EXPECT_EQ(path[1][2], "30");  // A
  EXPECT_EQ(path[1][3], "0");
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double t1 = std::stod(path[i][2]), t2 = std::stod(path[i][3]);
    EXPECT_FALSE(arm.geometry().Collides(t1, t2)) << i;
    if (i > 1) {
      const double d1 = std::abs(t1 - std::stod(path[i - 1][2]));
      const double d2 = std::abs(t2 - std::stod(path[i - 1][3]));
      EXPECT_EQ(d1 + d2, 5.0) << "row " << i << " moves one joint by one step";
    }
    const ArmPose pose = arm.geometry().Pose(t1, t2);
    EXPECT_NEAR(std::stod(path[i][7]), pose.hand.x(), 1e-12);
  }
  EXPECT_EQ(j["trajectory_reaches_goal"].get<bool>(), path.back()[4] == "1");
}

// ggk sample writes arm samples that load back: LSPI on the file gives the run on the same seed's
// samples in memory, to the last digit.
TEST(GgkArm, SampleFilesRoundTrip) {
  testing::TemporaryFolder folder;
  const std::string flags = " --kernels 16 --sigma 10 --seed 9 --json";
  ASSERT_EQ(Ggk("sample --domain " + kArm + " --walks 8 --length 400 --seed 9 --out " +
                folder.File("s.csv"))
                .status,
            0);
  const CommandResult from_file =
      Ggk("lspi --domain " + kArm + " --samples " + folder.File("s.csv") + flags);
  const CommandResult in_memory = Ggk("lspi --domain " + kArm + " --walks 8 --length 400" + flags);
  ASSERT_EQ(from_file.status, 0) << from_file.err;
  ASSERT_EQ(in_memory.status, 0) << in_memory.err;
  const nlohmann::json a = nlohmann::json::parse(from_file.out);
  const nlohmann::json b = nlohmann::json::parse(in_memory.out);
  for (const char* key : {"mse", "success_rate", "fraction_optimal", "iterations", "rank"})
    EXPECT_EQ(a[key], b[key]) << key;
}

TEST(GgkArm, ExperimentWritesTheSuccessRateColumn) {
  testing::TemporaryFolder folder;
  std::ofstream(folder.File("arm.json"))
      << R"({"name": "arm-tiny", "domain": "arm:)" << testing::SourcePath("data/arm/paper.json")
      << R"(", "walks": 10, "length": 300, "trials": 2, "seed": 5,
      "methods": [{"name": "GGK", "basis": "ggk", "sigma": 10, "kernels": [16, 20]},
                  {"name": "OGK", "basis": "ogk", "extension": "copy", "sigma": 10, "kernels": 16}]})";
  const CommandResult run =
      Ggk("experiment " + folder.File("arm.json") + " --out " + folder.File("out"));
  ASSERT_EQ(run.status, 0) << run.err;
  const auto trials = Rows(folder.File("out/trials.csv"));
  const auto& header = trials[0];
  const auto column = std::find(header.begin(), header.end(), "success_rate") - header.begin();
  ASSERT_LT(column, static_cast<long>(header.size()));
  ASSERT_EQ(trials.size(), 1u + 2u * 3u);
  for (std::size_t i = 1; i < trials.size(); ++i) {
    const double v = std::stod(trials[i][column]);
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
  }
  const std::string summary = ReadAll(folder.File("out/summary.csv"));
  EXPECT_THAT(summary, ::testing::HasSubstr("success_rate_mean,success_rate_std,success_rate_se"));
  // A rerun resumes from the trial files: every success rate reads back exactly, so the summary
  // (timings included, they come from the files) is unchanged.
  const CommandResult again =
      Ggk("experiment " + folder.File("arm.json") + " --out " + folder.File("out"));
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(ReadAll(folder.File("out/summary.csv")), summary);
}

}  // namespace
}  // namespace ggk
