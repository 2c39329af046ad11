#include "ggk/domains/grid_world.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "ggk/core/error.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using ::testing::HasSubstr;
using testing::MazePath;

struct MazeFacts {
  const char* name;
  int free_cells;
  int max_distance;
  int width;
  int height;
  friend void PrintTo(const MazeFacts& f, std::ostream* os) { *os << f.name; }
};

class PaperMaze : public ::testing::TestWithParam<MazeFacts> {};

TEST_P(PaperMaze, HasTheReferenceSizeAndDistances) {
  const MazeFacts facts = GetParam();
  const GridWorld maze = GridWorld::FromFile(MazePath(facts.name));
  EXPECT_EQ(maze.num_states(), facts.free_cells);
  EXPECT_EQ(maze.width(), facts.width);
  EXPECT_EQ(maze.height(), facts.height);
  ASSERT_EQ(maze.goals().size(), 1u);
  const auto d = maze.DistanceToGoal();
  EXPECT_EQ(*std::max_element(d.begin(), d.end()), facts.max_distance);
  EXPECT_EQ(*std::min_element(d.begin(), d.end()), 0);  // every cell reaches the goal
}

TEST_P(PaperMaze, DistanceIsOneMoreThanTheBestNeighbour) {
  // The BFS distances satisfy the shortest-path equations, checked by brute force.
  const GridWorld maze = GridWorld::FromFile(MazePath(GetParam().name));
  const auto d = maze.DistanceToGoal();
  for (StateId s = 0; s < maze.num_states(); ++s) {
    if (maze.IsGoal(s)) continue;
    int best = 1 << 30;
    for (ActionId a = 0; a < 4; ++a) {
      if (maze.Successor(s, a) >= 0) best = std::min(best, d[maze.Successor(s, a)]);
    }
    EXPECT_EQ(d[s], best + 1) << "state " << s;
  }
}

INSTANTIATE_TEST_SUITE_P(Mazes, PaperMaze,
                         ::testing::Values(MazeFacts{"two_room", 326, 47, 20, 17},
                                           MazeFacts{"sutton", 47, 15, 9, 6},
                                           MazeFacts{"three_room", 92, 24, 17, 6}),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(GridWorld, CoordinatesCountXFromTheLeftAndYFromTheBottom) {
  const GridWorld maze = GridWorld::FromFile(MazePath("two_room"));
  const StateId goal = maze.goals()[0];
  EXPECT_EQ(maze.x(goal), 20);
  EXPECT_EQ(maze.y(goal), 1);
  EXPECT_EQ(maze.StateAt(11, 14), -1);  // partition
  EXPECT_EQ(maze.StateAt(11, 1), -1);
  EXPECT_GE(maze.StateAt(11, 15), 0);  // opening
  EXPECT_EQ(maze.StateAt(0, 5), -1);   // outside
  EXPECT_EQ(maze.StateAt(1, 18), -1);
  EXPECT_EQ(maze.Coordinates(goal), Eigen::Vector2d(20, 1));
  // State 0 is the top-left cell.
  EXPECT_EQ(maze.x(0), 1);
  EXPECT_EQ(maze.y(0), 17);
}

TEST(GridWorld, MovesIntoWallsOrOffTheGridAreDisallowed) {
  const GridWorld maze = GridWorld::FromString("#.G\n...\n", "tiny");
  const StateId top_middle = maze.StateAt(2, 2);
  EXPECT_FALSE(maze.IsAllowed(top_middle, GridWorld::kUp));
  EXPECT_FALSE(maze.IsAllowed(top_middle, GridWorld::kLeft));
  EXPECT_TRUE(maze.IsAllowed(top_middle, GridWorld::kRight));
  EXPECT_TRUE(maze.IsAllowed(top_middle, GridWorld::kDown));
  EXPECT_EQ(maze.AllowedActions(maze.StateAt(1, 1)), (std::vector<ActionId>{GridWorld::kRight}));
  Rng rng(1);
  EXPECT_THROW(maze.Step(top_middle, GridWorld::kUp, rng), InvalidArgument);
}

TEST(GridWorld, EnteringAGoalPaysOneAndIsAbsorbingByDefault) {
  const GridWorld maze = GridWorld::FromString("#.G\n...\n", "tiny");
  Rng rng(1);
  const StateId goal = maze.goals()[0];
  const Transition t = maze.Step(maze.StateAt(2, 2), GridWorld::kRight, rng);
  EXPECT_EQ(t.next, goal);
  EXPECT_EQ(t.reward, 1.0);
  EXPECT_TRUE(t.absorbing);
  EXPECT_TRUE(maze.AllowedActions(goal).empty());
  EXPECT_EQ(maze.Step(maze.StateAt(1, 1), GridWorld::kRight, rng).reward, 0.0);
}

TEST(GridWorld, ContinuingGoalsAreOrdinaryCells) {
  GridWorld::Options options;
  options.goal_convention = GoalConvention::kContinuing;
  const GridWorld maze = GridWorld::FromString("#.G\n...\n", "tiny", options);
  Rng rng(1);
  const Transition t = maze.Step(maze.StateAt(2, 2), GridWorld::kRight, rng);
  EXPECT_EQ(t.reward, 1.0);
  EXPECT_FALSE(t.absorbing);
  EXPECT_EQ(maze.AllowedActions(maze.goals()[0]),
            (std::vector<ActionId>{GridWorld::kDown, GridWorld::kLeft}));
}

TEST(GridWorld, TrueMdpMatchesStep) {
  for (auto convention : {GoalConvention::kAbsorbing, GoalConvention::kContinuing}) {
    GridWorld::Options options;
    options.goal_convention = convention;
    const GridWorld maze = GridWorld::FromFile(MazePath("sutton"), options);
    const Mdp mdp = maze.TrueMdp(0.9);
    Rng rng(1);
    for (StateId s = 0; s < maze.num_states(); ++s) {
      for (ActionId a = 0; a < 4; ++a) {
        ASSERT_EQ(mdp.is_allowed(s, a), maze.IsAllowed(s, a));
        if (!maze.IsAllowed(s, a)) continue;
        const Transition t = maze.Step(s, a, rng);
        EXPECT_EQ(mdp.transitions(a).coeff(s, t.next), 1.0);
        EXPECT_EQ(mdp.reward(s, a), t.reward);
      }
    }
  }
}

TEST(GridWorld, CommentsAndStartAreRead) {
  const GridWorld maze = GridWorld::FromString("; a comment\nS.G\r\n; another\n...\n\n", "tiny");
  EXPECT_EQ(maze.num_states(), 6);
  ASSERT_TRUE(maze.start().has_value());
  EXPECT_EQ(maze.x(*maze.start()), 1);
  EXPECT_EQ(maze.y(*maze.start()), 2);
  EXPECT_EQ(maze.ToText(), "S.G\n...\n");
  EXPECT_EQ(GridWorld::FromFile(MazePath("sutton")).ToText().size(), 6u * 10);
}

// Parses `text` and returns the ParseError; fails the test when none is thrown.
ParseError ParseFailure(const std::string& text) {
  try {
    GridWorld::FromString(text, "bad.txt");
  } catch (const ParseError& e) {
    return e;
  }
  ADD_FAILURE() << "no ParseError for:\n" << text;
  return ParseError("", 0, 0, "");
}

TEST(GridWorldParse, RaggedRowNamesLineAndColumn) {
  const ParseError e = ParseFailure("; c\n...G\n..\n....\n");
  EXPECT_EQ(e.file(), "bad.txt");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 3);
  EXPECT_THAT(e.what(), HasSubstr("bad.txt:3:3: row has 2 cells but the first row (line 2) has 4"));
}

TEST(GridWorldParse, UnknownCharacterNamesLineAndColumn) {
  const ParseError e = ParseFailure("..G\n.x.\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 2);
  EXPECT_THAT(e.what(), HasSubstr("unknown maze character 'x'"));
  EXPECT_THAT(ParseFailure("..G \n").what(),
              HasSubstr("bad.txt:1:4: unknown maze character ' ' (space)"));
}

TEST(GridWorldParse, MissingGoalIsAnError) {
  const ParseError e = ParseFailure("; header\n...\n...\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 1);
  EXPECT_THAT(e.what(), HasSubstr("no goal cell"));
}

TEST(GridWorldParse, NoFreeCellIsAnError) {
  const ParseError e = ParseFailure("###\n###\n");
  EXPECT_EQ(e.line(), 1);
  EXPECT_THAT(e.what(), HasSubstr("no free cell"));
}

TEST(GridWorldParse, EmptyMazeIsAnError) {
  for (const char* text : {"", "\n\n", "; only a comment\n"}) {
    const ParseError e = ParseFailure(text);
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.column(), 1);
    EXPECT_THAT(e.what(), HasSubstr("maze is empty"));
  }
}

TEST(GridWorldParse, SecondStartIsAnError) {
  const ParseError e = ParseFailure("S.G\n..S\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 3);
  EXPECT_THAT(e.what(), HasSubstr("second start cell"));
}

TEST(GridWorldParse, MissingFileNamesThePath) {
  try {
    GridWorld::FromFile("/nonexistent/maze.txt");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/maze.txt");
    EXPECT_EQ(e.line(), 0);
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/maze.txt: cannot open maze file"));
  }
}

}  // namespace
}  // namespace ggk
