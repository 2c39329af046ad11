// Fuzz harness: maze text. A maze that parses has consistent states, moves and goal distances;
// anything else must be a ggk::Error, never a crash.

#include <cstdint>
#include <string_view>

#include "fuzz_target.h"
#include "ggk/core/error.h"
#include "ggk/domains/grid_world.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const ggk::GridWorld maze = ggk::GridWorld::FromString(text, "fuzz.txt");
    const int n = maze.num_states();
    FUZZ_CHECK(n >= 1);
    for (ggk::StateId g : maze.goals()) FUZZ_CHECK(maze.IsGoal(g) && maze.DistanceToGoal()[g] == 0);
    ggk::Rng rng(1);
    for (ggk::StateId s = 0; s < n; ++s) {
      FUZZ_CHECK(maze.StateAt(maze.x(s), maze.y(s)) == s);
      for (ggk::ActionId a = 0; a < maze.num_actions(); ++a) {
        if (!maze.IsAllowed(s, a)) continue;
        const ggk::Transition t = maze.Step(s, a, rng);
        FUZZ_CHECK(t.next >= 0 && t.next < n);
        FUZZ_CHECK(maze.CanProduce(s, a, t));
        const int d = maze.DistanceToGoal()[s];
        const int dn = maze.DistanceToGoal()[t.next];
        // One move changes the distance to the goal by at most one.
        if (d > 0 && dn >= 0) FUZZ_CHECK(dn >= d - 1);
      }
    }
  } catch (const ggk::Error&) {
  }
  return 0;
}
