#include "ggk/domains/random_maze.h"

#include <fmt/format.h>

#include <vector>

#include "ggk/core/error.h"
#include "ggk/core/random.h"
#include "grid_components.h"

namespace ggk {

void RandomMazeOptions::Validate() const {
  if (width < 2 || height < 2) {
    throw InvalidArgument(fmt::format(
        "RandomMazeOptions: width = {}, height = {}; both must be >= 2", width, height));
  }
  if (static_cast<long long>(width) * height > 2'000'000'000LL) {
    throw InvalidArgument(fmt::format("RandomMazeOptions: width * height = {} exceeds 2e9 cells",
                                      static_cast<long long>(width) * height));
  }
  if (!(wall_probability >= 0.0 && wall_probability <= 0.9)) {
    throw InvalidArgument(fmt::format(
        "RandomMazeOptions: wall_probability = {} is outside [0, 0.9]", wall_probability));
  }
}

MemoryEstimate RandomMazeOptions::Memory() const {
  return MemoryEstimate().Add("the maze's cells and text",
                              static_cast<double>(width) * static_cast<double>(height), 7);
}

std::string GenerateRandomMaze(const RandomMazeOptions& options) {
  options.Validate();
  options.Memory().Check(
      fmt::format("a random maze of {} x {} cells", options.width, options.height));
  const int w = options.width;
  const int h = options.height;
  const std::size_t cells = static_cast<std::size_t>(w) * h;
  Rng rng = Rng::ForStream(options.seed, 0, StreamPurpose::kGeneration);
  std::vector<char> wall(cells);
  for (std::size_t i = 0; i < cells; ++i) wall[i] = rng.UniformDouble() < options.wall_probability;

  std::vector<std::size_t> size_of;
  std::vector<int> label = internal::LabelFreeComponents(wall, w, h, &size_of);
  if (size_of.empty()) {
    // Every cell became a wall: open the top-right corner so that the maze is valid.
    wall[static_cast<std::size_t>(w) - 1] = 0;
    label[static_cast<std::size_t>(w) - 1] = 0;
    size_of.push_back(1);
  }
  int largest = 0;
  for (int id = 1; id < static_cast<int>(size_of.size()); ++id) {
    if (size_of[id] > size_of[largest]) largest = id;
  }
  // Goal: the cell of the largest component nearest the top-right corner (Manhattan distance, ties
  // to the earlier cell in reading order).
  std::size_t goal = cells;
  long long best = -1;
  for (std::size_t i = 0; i < cells; ++i) {
    if (label[i] != largest) continue;
    const long long r = static_cast<long long>(i / w);
    const long long c = static_cast<long long>(i % w);
    const long long d = r + (w - 1 - c);
    if (best < 0 || d < best) {
      best = d;
      goal = i;
    }
  }
  std::string text;
  text.reserve(cells + h);
  for (std::size_t i = 0; i < cells; ++i) {
    text += i == goal ? 'G' : label[i] == largest ? '.' : '#';
    if ((i + 1) % w == 0) text += '\n';
  }
  return text;
}

}  // namespace ggk
