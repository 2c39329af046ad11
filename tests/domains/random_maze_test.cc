#include "ggk/domains/random_maze.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ggk/core/error.h"
#include "ggk/domains/grid_world.h"

namespace ggk {
namespace {

TEST(GenerateRandomMaze, IsDeterministicPerSeed) {
  RandomMazeOptions options;
  options.width = 40;
  options.height = 30;
  options.seed = 5;
  const std::string first = GenerateRandomMaze(options);
  EXPECT_EQ(first, GenerateRandomMaze(options));
  options.seed = 6;
  EXPECT_NE(first, GenerateRandomMaze(options));
}

TEST(GenerateRandomMaze, KeepsOneConnectedComponentWithOneGoal) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    RandomMazeOptions options;
    options.width = 30;
    options.height = 20;
    options.wall_probability = 0.35;
    options.seed = seed;
    const GridWorld maze = GridWorld::FromString(GenerateRandomMaze(options), "random");
    ASSERT_EQ(maze.goals().size(), 1u);
    EXPECT_EQ(maze.width(), 30);
    EXPECT_EQ(maze.height(), 20);
    for (int d : maze.DistanceToGoal()) EXPECT_GE(d, 0) << "seed " << seed;
    // With 35% walls the largest component is still a sizeable part of the grid.
    EXPECT_GT(maze.num_states(), 30 * 20 / 4);
  }
}

TEST(GenerateRandomMaze, RejectsInvalidOptions) {
  RandomMazeOptions options;
  options.width = 1;
  EXPECT_THROW(GenerateRandomMaze(options), InvalidArgument);
  options.width = 10;
  options.wall_probability = 0.95;
  try {
    GenerateRandomMaze(options);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("wall_probability = 0.95"));
  }
}

}  // namespace
}  // namespace ggk
