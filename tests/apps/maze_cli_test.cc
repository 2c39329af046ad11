// ggk maze: the files it writes load as mazes (every state reaching a goal), one seed gives one
// file, and bad flags are refused with a one-line reason.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "ggk/domains/grid_world.h"
#include "testing/cli_runner.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

using testing::CommandResult;
using testing::Ggk;
using ::testing::HasSubstr;
using testing::ReadAll;
using testing::TemporaryFolder;

TEST(GgkMaze, WritesAMazeThatLoadsAndSolves) {
  TemporaryFolder folder;
  const std::string file = folder.File("rooms.txt");
  const CommandResult r =
      Ggk("maze --size 24x16 --rooms 4 --doors 2 --goals 3 --pillars 2 --seed 7 --out " + file);
  ASSERT_EQ(r.status, 0) << r.err;
  const GridWorld maze = GridWorld::FromFile(file);
  EXPECT_EQ(maze.width(), 24);
  EXPECT_EQ(maze.height(), 16);
  EXPECT_EQ(maze.goals().size(), 3u);
  for (int d : maze.DistanceToGoal()) EXPECT_GE(d, 0);
  const CommandResult solved = Ggk("solve --domain maze:" + file);
  EXPECT_EQ(solved.status, 0) << solved.err;
  // The same flags give the same file; standard output holds the same text.
  const CommandResult again =
      Ggk("maze --size 24x16 --rooms 4 --doors 2 --goals 3 --pillars 2 --seed 7");
  EXPECT_EQ(again.out, ReadAll(file));
  const CommandResult random =
      Ggk("maze --random --size 20x10 --wall-probability 0.3 --seed 2 --out " +
          folder.File("random.txt"));
  ASSERT_EQ(random.status, 0) << random.err;
  EXPECT_EQ(GridWorld::FromFile(folder.File("random.txt")).goals().size(), 1u);
}

TEST(GgkMaze, RefusesBadFlags) {
  TemporaryFolder folder;
  for (const std::string flags :
       {"--size 30", "--size 30x0", "--size 30x20x", "--size 2000x20", "--size 30x20 --rooms 0",
        "--size 6x6 --rooms 30", "--size 30x20 --doors 9", "--size 30x20 --seed -1"}) {
    SCOPED_TRACE(flags);
    const CommandResult r = Ggk("maze " + flags + " --out " + folder.File("x.txt"));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(folder.File("x.txt")));
  }
}

}  // namespace
}  // namespace ggk
