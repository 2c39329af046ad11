#pragma once
/// \file
/// Room mazes for the width-selection benchmark (docs/tuning.md): rectangles split by walls with
/// doors, optional pillars and several goals.

#include <cstdint>
#include <string>

namespace ggk {

/// Options of GenerateRoomMaze().
struct RoomMazeOptions {
  /// Grid width and height in cells, each 4 to 1000.
  int width = 20;
  int height = 20;
  /// Number of rooms, 1 to 64; each split needs a side of at least 5 cells.
  int rooms = 4;
  /// Doors (one-cell gaps) in each inner wall, 1 to 8 (fewer when the wall is shorter).
  int doors = 1;
  /// Goal cells, 1 to 16, drawn among the free cells.
  int goals = 1;
  /// Single wall cells dropped inside the rooms, 0 to 1000; one that would cut the maze in two is
  /// not placed.
  int pillars = 0;
  /// Seed; one seed gives one maze on every platform.
  std::uint64_t seed = 1;
  /// Validates the fields; throws InvalidArgument naming the field, value and rule.
  void Validate() const;
};

/// Splits the grid into `rooms` rectangles: each split divides the largest room that can be
/// split along its longer side by a one-cell wall with `doors` gaps, never in line with a door of
/// the room's own walls, so every room stays reachable. Then drops the pillars (each kept only
/// when all free cells stay connected) and marks `goals` distinct free cells `G`. Returns the
/// maze in the text format of GridWorld::FromString, preceded by one `;` comment line naming the
/// options. \throws InvalidArgument when the grid cannot hold that many rooms (naming how many
/// it could) or the free cells are fewer than the goals.
std::string GenerateRoomMaze(const RoomMazeOptions& options);

}  // namespace ggk
