#include "ggk/domains/grid_graph.h"

#include <fmt/format.h>

#include "ggk/core/error.h"
#include "ggk/core/random.h"

namespace ggk {

Graph BuildGridGraph(const GridWorld& maze) {
  std::vector<Arc> edges;
  edges.reserve(2 * static_cast<std::size_t>(maze.num_states()));
  for (StateId s = 0; s < maze.num_states(); ++s) {
    // Right and down neighbours only: each undirected edge once.
    for (ActionId a : {GridWorld::kDown, GridWorld::kRight}) {
      const StateId t = maze.Successor(s, a);
      if (t >= 0) edges.push_back({static_cast<NodeId>(s), static_cast<NodeId>(t), 1.0});
    }
  }
  return Graph::Undirected(static_cast<NodeId>(maze.num_states()), std::move(edges), maze.name());
}

Graph GenerateRandomGridGraph(const RandomGridGraphOptions& options) {
  if (options.max_weight < 1) {
    throw InvalidArgument(
        fmt::format("RandomGridGraphOptions: max_weight = {} must be >= 1", options.max_weight));
  }
  // The text, then the maze's tables, then the graph (two arcs an edge, two edges a cell), all
  // checked before the first cell is drawn.
  const double cells = static_cast<double>(options.maze.width) * options.maze.height;
  MemoryEstimate memory = options.maze.Memory();
  memory.Add(DeterministicDomain::Memory(cells, GridWorld::kNumActions))
      .Add("the graph's arcs", 4 * cells, 2 * sizeof(Arc));
  memory.Check(fmt::format("--random-grid {}x{}", options.maze.width, options.maze.height));
  const GridWorld maze = GridWorld::FromString(GenerateRandomMaze(options.maze), "random maze");
  Graph unit = BuildGridGraph(maze);
  if (options.weights == GridWeights::kUnit) return unit;
  Rng rng = Rng::ForStream(options.maze.seed, 1, StreamPurpose::kGeneration);
  std::vector<Arc> edges;
  for (const Arc& arc : unit.arcs()) {
    if (arc.tail < arc.head) {
      edges.push_back(
          {arc.tail, arc.head, 1.0 + static_cast<double>(rng.UniformInt(options.max_weight))});
    }
  }
  return Graph::Undirected(unit.num_nodes(), std::move(edges), "random grid");
}

}  // namespace ggk
