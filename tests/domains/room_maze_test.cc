#include "ggk/domains/room_maze.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "ggk/core/error.h"
#include "ggk/domains/grid_world.h"

namespace ggk {
namespace {

using ::testing::HasSubstr;

// The maze rows without the comment line.
std::vector<std::string> Rows(const std::string& text) {
  std::vector<std::string> rows;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != ';') rows.push_back(line);
  }
  return rows;
}

// Free cells reachable from the first free cell, by flood fill on the text (independent of the
// generator), against all free cells.
std::pair<int, int> ReachedAndFree(const std::vector<std::string>& rows) {
  const int h = static_cast<int>(rows.size());
  const int w = static_cast<int>(rows[0].size());
  std::vector<std::vector<char>> seen(h, std::vector<char>(w, 0));
  std::vector<std::pair<int, int>> stack;
  int free = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (rows[y][x] == '#') continue;
      if (free++ == 0) {
        seen[y][x] = 1;
        stack.emplace_back(x, y);
      }
    }
  }
  int reached = 0;
  while (!stack.empty()) {
    const auto [x, y] = stack.back();
    stack.pop_back();
    ++reached;
    const int dx[4] = {1, -1, 0, 0};
    const int dy[4] = {0, 0, 1, -1};
    for (int d = 0; d < 4; ++d) {
      const int nx = x + dx[d];
      const int ny = y + dy[d];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h || rows[ny][nx] == '#' || seen[ny][nx]) continue;
      seen[ny][nx] = 1;
      stack.emplace_back(nx, ny);
    }
  }
  return {reached, free};
}

TEST(GenerateRoomMaze, IsConnectedWithTheAskedGoalsForManySeedsAndShapes) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    RoomMazeOptions options;
    options.width = 8 + static_cast<int>(seed % 5) * 6;
    options.height = 7 + static_cast<int>(seed % 4) * 5;
    options.rooms = 1 + static_cast<int>(seed % 6);
    options.doors = 1 + static_cast<int>(seed % 3);
    options.goals = 1 + static_cast<int>(seed % 3);
    options.pillars = static_cast<int>(seed % 4) * 3;
    options.seed = seed;
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    const std::string text = GenerateRoomMaze(options);
    const std::vector<std::string> rows = Rows(text);
    ASSERT_EQ(static_cast<int>(rows.size()), options.height);
    const auto [reached, free] = ReachedAndFree(rows);
    EXPECT_EQ(reached, free);
    const GridWorld maze = GridWorld::FromString(text, "rooms");
    EXPECT_EQ(static_cast<int>(maze.goals().size()), options.goals);
    EXPECT_EQ(maze.num_states(), free);
    for (int d : maze.DistanceToGoal()) EXPECT_GE(d, 0);
  }
}

TEST(GenerateRoomMaze, OneRoomHasNoWallsAndRoomsAddWalls) {
  RoomMazeOptions options;
  options.width = 12;
  options.height = 9;
  options.rooms = 1;
  const std::string open = GenerateRoomMaze(options);
  const auto open_rows = Rows(open);
  for (const std::string& row : open_rows) EXPECT_EQ(row.find('#'), std::string::npos);
  // A second room: one wall of the room's shorter side (9 cells), less one door.
  options.rooms = 2;
  int walls = 0;
  for (const std::string& row : Rows(GenerateRoomMaze(options)))
    walls += static_cast<int>(std::count(row.begin(), row.end(), '#'));
  EXPECT_EQ(walls, 9 - 1);
}

TEST(GenerateRoomMaze, IsDeterministicPerSeed) {
  RoomMazeOptions options;
  options.width = 30;
  options.height = 30;
  options.rooms = 5;
  options.pillars = 4;
  options.seed = 9;
  const std::string first = GenerateRoomMaze(options);
  EXPECT_EQ(first, GenerateRoomMaze(options));
  options.seed = 10;
  EXPECT_NE(first, GenerateRoomMaze(options));
}

TEST(GenerateRoomMaze, RefusesWhatTheGridCannotHold) {
  RoomMazeOptions options;
  options.width = 6;
  options.height = 6;
  options.rooms = 10;
  try {
    GenerateRoomMaze(options);
    ADD_FAILURE() << "no error";
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr("holds at most"));
  }
  options.rooms = 2;
  options.width = 2000;
  EXPECT_THROW(GenerateRoomMaze(options), InvalidArgument);
  options.width = 10;
  options.doors = 0;
  EXPECT_THROW(GenerateRoomMaze(options), InvalidArgument);
}

}  // namespace
}  // namespace ggk
