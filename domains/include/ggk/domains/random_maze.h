#pragma once
/// \file
/// Random grid mazes for benchmarks and property tests.

#include <cstdint>
#include <string>

#include "ggk/core/memory_estimate.h"

namespace ggk {

/// Options of GenerateRandomMaze().
struct RandomMazeOptions {
  /// Grid width and height in cells, each >= 2.
  int width = 100;
  int height = 100;
  /// Probability that a cell is a wall, in [0, 0.9].
  double wall_probability = 0.25;
  /// Seed of the generator; one seed gives one maze on every platform.
  std::uint64_t seed = 1;
  /// Validates the fields; throws InvalidArgument naming the field, value and rule.
  void Validate() const;
  /// What GenerateRandomMaze allocates: per cell a wall flag, a component label, a byte of text,
  /// and the text's copy handed back (7 bytes a cell).
  MemoryEstimate Memory() const;
};

/// Draws each cell as a wall with the given probability, keeps only the largest 4-connected
/// component of free cells (the others become walls, so every state can reach the goal), and marks
/// as goal `G` the free cell of that component nearest the top-right corner. Returns the maze in
/// the text format of GridWorld::FromString. Complexity O(width * height). Checks Memory() first.
/// \throws ResourceExhausted above the memory budget.
std::string GenerateRandomMaze(const RandomMazeOptions& options);

}  // namespace ggk
