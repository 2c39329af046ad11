// ggk maze: generate a maze file (room mazes for the width-selection benchmark, random mazes).

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <string>

#include "command.h"
#include "flag_checks.h"
#include "ggk/core/atomic_file.h"
#include "ggk/core/error.h"
#include "ggk/domains/random_maze.h"
#include "ggk/domains/room_maze.h"

namespace ggk::cli {
namespace {

struct MazeFlags {
  std::string size;
  int rooms = 4;
  int doors = 1;
  int goals = 1;
  int pillars = 0;
  bool random = false;
  double wall_probability = 0.25;
  std::uint64_t seed = 1;
  std::string out;
};

void Run(const MazeFlags& flags) {
  const auto [w, h] = ParseWidthByHeight("--size", flags.size, 2, 1000);
  std::string text;
  if (flags.random) {
    RandomMazeOptions options;
    options.width = w;
    options.height = h;
    options.wall_probability = flags.wall_probability;
    options.seed = flags.seed;
    text = GenerateRandomMaze(options);
  } else {
    RoomMazeOptions options;
    options.width = w;
    options.height = h;
    options.rooms = flags.rooms;
    options.doors = flags.doors;
    options.goals = flags.goals;
    options.pillars = flags.pillars;
    options.seed = flags.seed;
    text = GenerateRoomMaze(options);
  }
  if (flags.out.empty() || flags.out == "-") {
    std::cout << text;
    return;
  }
  WriteFileAtomically(flags.out, [&](std::ostream& o) { o << text; });
}

}  // namespace

void AddMazeCommand(CLI::App& app) {
  auto flags = std::make_shared<MazeFlags>();
  CLI::App* command = app.add_subcommand(
      "maze", "Generate a maze file: rooms split by walls with doors, or random walls");
  command->add_option("--size", flags->size, "WIDTHxHEIGHT in cells, e.g. 30x20")->required();
  command->add_option("--rooms", flags->rooms, "Rooms (room mazes)")
      ->capture_default_str()
      ->check(IntegerIn(1, 64));
  command->add_option("--doors", flags->doors, "Doors in each inner wall (room mazes)")
      ->capture_default_str()
      ->check(IntegerIn(1, 8));
  command
      ->add_option("--goals", flags->goals, "Goal cells, drawn among the free cells (room mazes)")
      ->capture_default_str()
      ->check(IntegerIn(1, 16));
  command
      ->add_option("--pillars", flags->pillars,
                   "Single wall cells inside the rooms, never cutting the maze (room mazes)")
      ->capture_default_str()
      ->check(IntegerIn(0, 1000));
  command->add_flag("--random", flags->random,
                    "Random walls instead of rooms: the largest connected part, one goal");
  command
      ->add_option("--wall-probability", flags->wall_probability,
                   "With --random: probability that a cell is a wall")
      ->capture_default_str()
      ->check(Between(0.0, 0.9));
  AddSeedOption(command, flags->seed, "Seed; one seed gives one maze on every platform");
  command->add_option("--out", flags->out, "Maze file to write (default: standard output)");
  command->callback([flags] { Run(*flags); });
}

}  // namespace ggk::cli
