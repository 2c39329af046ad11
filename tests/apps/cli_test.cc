// End-to-end tests of the ggk binary: exit codes, messages, output files.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ggk/core/sample_set.h"
#include "ggk/domains/grid_world.h"
#include "testing/cli_runner.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using testing::CommandResult;
using testing::Ggk;
using ::testing::HasSubstr;
using testing::ReadAll;
using testing::Shell;

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

TEST(GgkSolve, CsvMatchesTheClosedForm) {
  for (const char* goal : {"absorbing", "continuing"}) {
    testing::TemporaryFolder folder;
    const std::string csv = folder.File("vstar.csv");
    const CommandResult run = Ggk("solve --domain maze:" + testing::MazePath("three_room") +
                                  " --goal " + goal + " --out " + csv);
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_THAT(run.out, HasSubstr("92 states, 4 actions"));
    GridWorld::Options options;
    options.goal_convention = GoalConventionFromString(goal);
    const GridWorld maze = GridWorld::FromFile(testing::MazePath("three_room"), options);
    const Eigen::VectorXd expected = testing::ClosedFormValues(maze, 0.9);
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "state,x,y,is_goal,distance_to_goal,v_star,policy,q_up,q_down,q_left,q_right");
    int rows = 0;
    while (std::getline(in, line)) {
      const std::vector<std::string> f = Split(line);
      ASSERT_EQ(f.size(), 11u) << line;
      const StateId s = std::stoi(f[0]);
      EXPECT_EQ(std::stoi(f[1]), maze.x(s));
      EXPECT_EQ(std::stoi(f[2]), maze.y(s));
      EXPECT_EQ(std::stoi(f[4]), maze.DistanceToGoal()[s]);
      EXPECT_NEAR(std::stod(f[5]), expected[s], 1e-9);
      for (ActionId a = 0; a < 4; ++a) {
        EXPECT_EQ(f[7 + a].empty(), !maze.IsAllowed(s, a)) << line;  // empty, never NaN
      }
      ++rows;
    }
    EXPECT_EQ(rows, 92);
  }
}

TEST(GgkSolve, JsonSummaryHasTheDocumentedKeys) {
  const CommandResult run =
      Ggk("solve --domain maze:" + testing::MazePath("sutton") + " --method pi --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["states"], 47);
  EXPECT_EQ(j["method"], "pi");
  EXPECT_TRUE(j["converged"]);
  EXPECT_NEAR(j["v_max"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(j["v_min"].get<double>(), 0.0, 1e-12);
}

TEST(GgkSolve, BadInputExitsWithStatusTwoAndOneLineReason) {
  const std::string sutton = " --domain maze:" + testing::MazePath("sutton");
  CommandResult run = Ggk("solve --domain maze:/nonexistent/m.txt");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("/nonexistent/m.txt: cannot open maze file"));
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1);
  run = Ggk("solve" + sutton + " --gamma 1.5");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("--gamma"));
  run = Ggk("solve" + sutton + " --goal sideways");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("--goal"));
  run = Ggk("solve" + sutton + " --no-such-flag");
  EXPECT_EQ(run.status, 2);
  run = Ggk("solve --domain graph:x");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("use maze:PATH"));
  testing::TemporaryFolder folder;
  const std::string ragged = folder.Write("ragged.txt", "..G\n.\n");
  run = Ggk("solve --domain maze:" + ragged);
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr(ragged + ":2:2: row has 1 cells"));
  run = Ggk("solve" + sutton + " --out /nonexistent/folder/v.csv");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("cannot create file"));
}

TEST(GgkSolve, HelpDocumentsFlagsAndDefaults) {
  const CommandResult run = Ggk("solve --help");
  EXPECT_EQ(run.status, 0);
  for (const char* flag :
       {"--domain", "--goal", "--gamma", "--method", "--tolerance", "--out", "--json"}) {
    EXPECT_THAT(run.out, HasSubstr(flag));
  }
  EXPECT_THAT(run.out, HasSubstr("0.9"));
  EXPECT_THAT(run.out, HasSubstr("absorbing"));
}

TEST(GgkSample, WritesSamplesOfTheDomain) {
  testing::TemporaryFolder folder;
  const std::string csv = folder.File("samples.csv");
  const std::string flags = "sample --domain maze:" + testing::MazePath("sutton") +
                            " --walks 5 --length 40 --seed 3 --out " + csv;
  const CommandResult run = Ggk(flags);
  ASSERT_EQ(run.status, 0) << run.err;
  const GridWorld maze = GridWorld::FromFile(testing::MazePath("sutton"));
  const SampleSet samples = SampleSet::ReadCsv(csv, &maze);
  EXPECT_EQ(samples.size(), 200u);
  const std::string first = ReadAll(csv);
  ASSERT_EQ(Ggk(flags).status, 0);
  EXPECT_EQ(ReadAll(csv), first);  // one seed, one sample set
  EXPECT_EQ(
      Ggk("sample --domain maze:" + testing::MazePath("sutton") + " --walks 0 --out " + csv).status,
      2);
}

}  // namespace
}  // namespace ggk
