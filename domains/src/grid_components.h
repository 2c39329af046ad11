#pragma once
// The 4-connected components of a grid's free cells: the one flood fill of the maze generators.

#include <cstddef>
#include <vector>

namespace ggk::internal {

/// For a w x h grid in reading order (wall[i] != 0 for a wall): each free cell's component label
/// (0, 1, ... in order of the first cell met), -1 for walls; `sizes` receives each component's
/// cell count. Iterative (explicit stack), O(w h).
std::vector<int> LabelFreeComponents(const std::vector<char>& wall, int w, int h,
                                     std::vector<std::size_t>* sizes);

}  // namespace ggk::internal
