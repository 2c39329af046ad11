#pragma once
/// \file
/// Grid graphs for tests and benchmarks.

#include <cstdint>

#include "ggk/domains/grid_world.h"
#include "ggk/domains/random_maze.h"
#include "ggk/graph/graph.h"

namespace ggk {

/// The full 4-neighbour graph of a maze's free cells (node = state id), unit weights,
/// undirected; goals are connected like any cell.
Graph BuildGridGraph(const GridWorld& maze);

/// Weights of generated grid graphs: all 1, or uniform integers in [1, max_weight] per edge.
enum class GridWeights { kUnit, kRandomInteger };

struct RandomGridGraphOptions {
  /// Size, wall probability and seed of the maze (GenerateRandomMaze).
  RandomMazeOptions maze;
  GridWeights weights = GridWeights::kUnit;
  /// Largest random weight, >= 1.
  int max_weight = 100;
};

/// The 4-neighbour graph of a random maze (largest component only): undirected, each edge with
/// the same weight both ways. Deterministic for a seed.
Graph GenerateRandomGridGraph(const RandomGridGraphOptions& options);

}  // namespace ggk
