#include "ggk/domains/room_maze.h"

#include <fmt/format.h>

#include <algorithm>
#include <span>
#include <vector>

#include "ggk/core/error.h"
#include "ggk/core/random.h"
#include "grid_components.h"

namespace ggk {
namespace {

struct Room {
  int x0, y0, x1, y1;  // cells [x0, x1) x [y0, y1)
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
};

class Grid {
 public:
  Grid(int w, int h) : w_(w), h_(h), wall_(static_cast<std::size_t>(w) * h, 0) {}
  bool wall(int x, int y) const { return wall_[Index(x, y)] != 0; }
  void set(int x, int y, bool v) { wall_[Index(x, y)] = v ? 1 : 0; }
  // Whether every free cell is reachable from every other (4-neighbourhood).
  bool Connected() const {
    std::vector<std::size_t> sizes;
    internal::LabelFreeComponents(wall_, w_, h_, &sizes);
    return sizes.size() <= 1;
  }

 private:
  std::size_t Index(int x, int y) const { return static_cast<std::size_t>(y) * w_ + x; }
  int w_, h_;
  std::vector<char> wall_;
};

void CheckRange(const char* field, long long value, long long low, long long high) {
  if (value < low || value > high) {
    throw InvalidArgument(
        fmt::format("RoomMazeOptions: {} = {} is outside {} to {}", field, value, low, high));
  }
}

}  // namespace

void RoomMazeOptions::Validate() const {
  CheckRange("width", width, 4, 1000);
  CheckRange("height", height, 4, 1000);
  CheckRange("rooms", rooms, 1, 64);
  CheckRange("doors", doors, 1, 8);
  CheckRange("goals", goals, 1, 16);
  CheckRange("pillars", pillars, 0, 1000);
}

std::string GenerateRoomMaze(const RoomMazeOptions& options) {
  options.Validate();
  Rng rng = Rng::ForStream(options.seed, 0, StreamPurpose::kGeneration);
  Grid grid(options.width, options.height);
  std::vector<Room> rooms = {{0, 0, options.width, options.height}};
  std::vector<std::pair<int, int>> doors;  // door cells of the walls placed so far
  const auto is_door = [&](int x, int y) {
    return std::find(doors.begin(), doors.end(), std::make_pair(x, y)) != doors.end();
  };
  // A wall at column x (vertical) or row y (horizontal) of `room` must not run into a door of
  // the walls around the room.
  const auto allowed = [&](const Room& r, bool vertical, int at) {
    if (vertical) return !is_door(at, r.y0 - 1) && !is_door(at, r.y1);
    return !is_door(r.x0 - 1, at) && !is_door(r.x1, at);
  };
  while (static_cast<int>(rooms.size()) < options.rooms) {
    // The largest room with a legal split, along its longer side first.
    std::vector<std::size_t> order(rooms.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return rooms[a].width() * rooms[a].height() > rooms[b].width() * rooms[b].height();
    });
    bool split = false;
    for (const std::size_t i : order) {
      const Room r = rooms[i];
      for (const bool vertical : {r.width() >= r.height(), r.width() < r.height()}) {
        const int lo = (vertical ? r.x0 : r.y0) + 2;
        const int hi = (vertical ? r.x1 : r.y1) - 3;  // both sides keep at least 2 cells
        std::vector<int> positions;
        for (int at = lo; at <= hi; ++at) {
          if (allowed(r, vertical, at)) positions.push_back(at);
        }
        if (positions.empty()) continue;
        const int at = positions[rng.UniformInt(positions.size())];
        const int length = vertical ? r.height() : r.width();
        std::vector<int> cells(static_cast<std::size_t>(length));
        for (int k = 0; k < length; ++k) cells[static_cast<std::size_t>(k)] = k;
        rng.Shuffle(std::span<int>(cells));
        const int gaps = std::min(options.doors, length);
        for (int k = 0; k < length; ++k) {
          const int x = vertical ? at : r.x0 + k;
          const int y = vertical ? r.y0 + k : at;
          grid.set(x, y, true);
        }
        for (int g = 0; g < gaps; ++g) {
          const int k = cells[static_cast<std::size_t>(g)];
          const int x = vertical ? at : r.x0 + k;
          const int y = vertical ? r.y0 + k : at;
          grid.set(x, y, false);
          doors.emplace_back(x, y);
        }
        if (vertical) {
          rooms[i] = {r.x0, r.y0, at, r.y1};
          rooms.push_back({at + 1, r.y0, r.x1, r.y1});
        } else {
          rooms[i] = {r.x0, r.y0, r.x1, at};
          rooms.push_back({r.x0, at + 1, r.x1, r.y1});
        }
        split = true;
        break;
      }
      if (split) break;
    }
    if (!split) {
      throw InvalidArgument(fmt::format(
          "RoomMazeOptions: a {} x {} grid holds at most {} rooms here (asked for {}); use a "
          "larger grid or fewer rooms",
          options.width, options.height, rooms.size(), options.rooms));
    }
  }
  GGK_CHECK(grid.Connected());
  // Pillars: random free cells inside rooms, kept when the maze stays connected; tries are
  // bounded so that a crowded maze ends with fewer pillars rather than never.
  int placed = 0;
  for (int tries = 0; placed < options.pillars && tries < 20 * options.pillars + 100; ++tries) {
    const Room& r = rooms[rng.UniformInt(rooms.size())];
    const int x = r.x0 + static_cast<int>(rng.UniformInt(static_cast<std::uint64_t>(r.width())));
    const int y = r.y0 + static_cast<int>(rng.UniformInt(static_cast<std::uint64_t>(r.height())));
    if (grid.wall(x, y)) continue;
    grid.set(x, y, true);
    if (grid.Connected()) {
      ++placed;
    } else {
      grid.set(x, y, false);
    }
  }
  std::vector<std::pair<int, int>> free;
  for (int y = 0; y < options.height; ++y) {
    for (int x = 0; x < options.width; ++x) {
      if (!grid.wall(x, y)) free.emplace_back(x, y);
    }
  }
  if (static_cast<int>(free.size()) < options.goals + 1) {
    throw InvalidArgument(fmt::format("RoomMazeOptions: {} free cells cannot hold {} goals",
                                      free.size(), options.goals));
  }
  rng.Shuffle(std::span<std::pair<int, int>>(free));
  std::vector<std::pair<int, int>> goals(free.begin(), free.begin() + options.goals);
  std::string text = fmt::format(
      "; room maze: {} x {}, {} rooms, {} door(s) per wall, {} pillar(s), {} goal(s), seed {} "
      "(ggk maze --rooms)\n",
      options.width, options.height, options.rooms, options.doors, placed, options.goals,
      options.seed);
  for (int y = 0; y < options.height; ++y) {
    for (int x = 0; x < options.width; ++x) {
      const bool goal = std::find(goals.begin(), goals.end(), std::make_pair(x, y)) != goals.end();
      text += goal ? 'G' : grid.wall(x, y) ? '#' : '.';
    }
    text += '\n';
  }
  return text;
}

}  // namespace ggk
