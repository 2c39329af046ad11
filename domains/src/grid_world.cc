#include "ggk/domains/grid_world.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "ggk/core/error.h"
#include "ggk/core/input_file.h"

namespace ggk {
namespace {

constexpr int kDx[4] = {0, 0, -1, 1};  // up, down, left, right in (x, y-from-bottom)
constexpr int kDy[4] = {1, -1, 0, 0};

}  // namespace

GridWorld GridWorld::FromFile(const std::string& path, const Options& options) {
  if (CheckInputFile(path, "maze file") > kMaxFileBytes) {
    throw ParseError(
        path, 0, 0, fmt::format("is larger than the {} bytes a maze file may have", kMaxFileBytes));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 0, 0, "cannot open maze file (does it exist?)");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ParseError(path, 0, 0, "cannot read maze file");
  return FromString(text.str(), path, options);
}

GridWorld GridWorld::FromString(std::string_view text, const std::string& source,
                                const Options& options) {
  struct Row {
    std::string cells;
    int line;
  };
  std::vector<Row> rows;
  int line = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view content = text.substr(pos, end - pos);
    pos = end + 1;
    ++line;
    if (!content.empty() && content.back() == '\r') content.remove_suffix(1);
    if (!content.empty() && content.front() == ';') continue;
    rows.push_back({std::string(content), line});
  }
  // Blank lines at the end of the file are tolerated; anywhere else they are ragged rows.
  while (!rows.empty() && rows.back().cells.empty()) rows.pop_back();
  if (rows.empty()) {
    throw ParseError(source, 1, 1,
                     "maze is empty: expected rows of '.', '#', 'G' and 'S' (top row first)");
  }

  GridWorld world;
  world.name_ = source;
  world.height_ = static_cast<int>(rows.size());
  world.width_ = static_cast<int>(rows.front().cells.size());
  // The domain's tables, checked against the memory budget before any is filled: at most one
  // state per character of the text.
  const double cells = static_cast<double>(world.width_) * world.height_;
  MemoryEstimate memory = Memory(std::min<double>(cells, static_cast<double>(text.size())), 4);
  memory.Add("the cell index", cells, sizeof(StateId));
  memory.Check(fmt::format("{}: a maze of {} x {} cells", source, world.width_, world.height_));
  world.state_at_.assign(static_cast<std::size_t>(world.width_) * world.height_, -1);
  bool any_free = false;
  std::vector<std::uint8_t> is_goal;
  for (int r = 0; r < world.height_; ++r) {
    const Row& row = rows[r];
    if (static_cast<int>(row.cells.size()) != world.width_) {
      const int column = std::min<int>(static_cast<int>(row.cells.size()), world.width_) + 1;
      throw ParseError(source, row.line, column,
                       fmt::format("row has {} cells but the first row (line {}) has {}; all rows "
                                   "of a maze must have equal length",
                                   row.cells.size(), rows.front().line, world.width_));
    }
    for (int c = 0; c < world.width_; ++c) {
      const char ch = row.cells[c];
      if (ch == '#') continue;
      if (ch != '.' && ch != 'G' && ch != 'S') {
        const std::string shown = ch == ' '    ? "' ' (space)"
                                  : ch == '\t' ? "'\\t' (tab)"
                                               : fmt::format("'{}'", ch);
        throw ParseError(source, row.line, c + 1,
                         fmt::format("unknown maze character {}; allowed are '.' free, '#' wall, "
                                     "'G' goal, 'S' start",
                                     shown));
      }
      any_free = true;
      const StateId s = static_cast<StateId>(world.cell_x_.size());
      world.state_at_[static_cast<std::size_t>(r) * world.width_ + c] = s;
      world.cell_x_.push_back(c + 1);
      world.cell_y_.push_back(world.height_ - r);
      is_goal.push_back(ch == 'G' ? 1 : 0);
      if (ch == 'S') {
        if (world.start_) {
          throw ParseError(source, row.line, c + 1,
                           "second start cell 'S'; a maze marks at most one start");
        }
        world.start_ = s;
      }
    }
  }
  if (!any_free) {
    throw ParseError(source, rows.front().line, 1,
                     "maze has no free cell; mark free cells with '.' and at least one goal 'G'");
  }
  if (std::find(is_goal.begin(), is_goal.end(), 1) == is_goal.end()) {
    throw ParseError(source, rows.front().line, 1,
                     "maze has no goal cell; mark at least one free cell with 'G'");
  }
  world.Finish(options.goal_convention, std::move(is_goal));
  return world;
}

void GridWorld::Finish(GoalConvention convention, std::vector<std::uint8_t> is_goal) {
  const int n = static_cast<int>(cell_x_.size());
  std::vector<StateId> successor(4 * static_cast<std::size_t>(n), -1);
  for (StateId s = 0; s < n; ++s) {
    for (ActionId a = 0; a < 4; ++a) {
      successor[4 * static_cast<std::size_t>(s) + a] =
          StateAt(cell_x_[s] + kDx[a], cell_y_[s] + kDy[a]);
    }
  }
  DeterministicDomain::Finish(convention, {"up", "down", "left", "right"}, std::move(successor),
                              std::move(is_goal));
}

StateId GridWorld::StateAt(int x, int y) const {
  if (x < 1 || x > width_ || y < 1 || y > height_) return -1;
  return state_at_[static_cast<std::size_t>(height_ - y) * width_ + (x - 1)];
}

Eigen::VectorXd GridWorld::Coordinates(StateId s) const {
  Eigen::VectorXd c(2);
  c << cell_x_[s], cell_y_[s];
  return c;
}

std::string GridWorld::ToText() const {
  std::string text;
  text.reserve(static_cast<std::size_t>(width_ + 1) * height_);
  for (int y = height_; y >= 1; --y) {
    for (int x = 1; x <= width_; ++x) {
      const StateId s = StateAt(x, y);
      text += s < 0 ? '#' : IsGoal(s) ? 'G' : (start_ && *start_ == s) ? 'S' : '.';
    }
    text += '\n';
  }
  return text;
}

}  // namespace ggk
