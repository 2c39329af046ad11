#include "grid_components.h"

namespace ggk::internal {

std::vector<int> LabelFreeComponents(const std::vector<char>& wall, int w, int h,
                                     std::vector<std::size_t>* sizes) {
  const std::size_t cells = static_cast<std::size_t>(w) * h;
  std::vector<int> label(cells, -1);
  sizes->clear();
  std::vector<std::size_t> stack;
  for (std::size_t start = 0; start < cells; ++start) {
    if (wall[start] || label[start] >= 0) continue;
    const int id = static_cast<int>(sizes->size());
    sizes->push_back(0);
    label[start] = id;
    stack.push_back(start);
    while (!stack.empty()) {
      const std::size_t u = stack.back();
      stack.pop_back();
      ++(*sizes)[static_cast<std::size_t>(id)];
      const std::size_t r = u / w;
      const std::size_t c = u % w;
      const std::size_t nbrs[4] = {
          r > 0 ? u - w : cells, r + 1 < static_cast<std::size_t>(h) ? u + w : cells,
          c > 0 ? u - 1 : cells, c + 1 < static_cast<std::size_t>(w) ? u + 1 : cells};
      for (std::size_t v : nbrs) {
        if (v < cells && !wall[v] && label[v] < 0) {
          label[v] = id;
          stack.push_back(v);
        }
      }
    }
  }
  return label;
}

}  // namespace ggk::internal
