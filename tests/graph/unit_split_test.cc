// Splitting units that straddle a thin wall (issue 34): on the wall room, the unit graph's
// edges that cross the wall, counted geometrically, before and after; in an open room (no
// wall) nothing is split; the split units' nearest-unit rule follows the plane.

#include "ggk/graph/unit_split.h"

#include <gtest/gtest.h>

#include "ggk/core/random_walk_sampler.h"
#include "ggk/domains/wall_room.h"
#include "ggk/validation/continuous_trial.h"

namespace ggk {
namespace {

struct Counted {
  int units = 0;
  int splits = 0;
  int crossing_edges = 0;
};

// The unit graph of 20000 random-walk samples, naive or split, and its edges whose straight
// segment crosses the wall.
Counted CountCrossings(const WallRoom& room, const std::string& som, bool split) {
  RandomWalkSampler::Options protocol;
  protocol.num_walks = 1000;
  protocol.walk_length = 20;
  Rng rng(7);
  const ContinuousSampleSet samples = RandomWalkSampler(protocol).Sample(room, rng);
  const UnitGraph units = BuildUnitGraphOf(samples, DiscretizationFromString(som), split);
  Counted c;
  c.units = static_cast<int>(units.discretization.units.rows());
  c.splits = units.splits;
  for (const Arc& e : units.edges) {
    const Eigen::Vector2d a = units.discretization.units.row(e.tail).transpose();
    const Eigen::Vector2d b = units.discretization.units.row(e.head).transpose();
    // Crossing the wall a unit below its top: not a move through the door.
    if (!room.Crosses(a, b)) continue;
    const double f = (room.options().wall_x - a[0]) / (b[0] - a[0]);
    c.crossing_edges += a[1] + f * (b[1] - a[1]) < room.options().wall_top - 1.0 ? 1 : 0;
  }
  return c;
}

TEST(SplitStraddlingUnits, RemovesMostUnitGraphEdgesAcrossAThinWall) {
  const WallRoom room;
  for (const char* som : {"som:12x12", "som:20x20"}) {
    const Counted naive = CountCrossings(room, som, false);
    const Counted split = CountCrossings(room, som, true);
    EXPECT_GT(naive.crossing_edges, 5) << som;
    EXPECT_GT(split.splits, 0) << som;
    EXPECT_EQ(split.units, naive.units + split.splits) << som;
    // At least a third of them go (about half were measured: docs/robust-graphs.md).
    EXPECT_LE(3 * split.crossing_edges, 2 * naive.crossing_edges) << som;
  }
}

TEST(SplitStraddlingUnits, SplitsNothingInAnOpenRoom) {
  WallRoomOptions open;
  open.wall_top = 0.0;  // no wall
  const WallRoom room(open);
  for (const char* som : {"som:12x12", "som:20x20"}) {
    const Counted split = CountCrossings(room, som, true);
    EXPECT_EQ(split.splits, 0) << som;
  }
}

TEST(SplitStraddlingUnits, MirrorsASplitUnitAboutItsPlane) {
  // One unit at the origin; states on both sides of x = 0 that only ever move along y: the plane
  // x = 0 is crossed by none of the 40 moves near it.
  PointIndex::PointMatrix units(1, 2);
  units << 0.1, 0.0;
  const int t = 40;
  PointIndex::PointMatrix s(t, 2);
  PointIndex::PointMatrix s2(t, 2);
  for (int i = 0; i < t; ++i) {
    const double x = (i % 2 == 0 ? -1.0 : 1.0) * (0.01 + 0.004 * (i % 5));
    s.row(i) << x, 0.01 * i;
    // Moves along y, and across x within each side (so no plane but x = 0 is free of them).
    s2.row(i) << x + 0.005 * ((i / 2) % 3 - 1), 0.01 * i + 0.03;
  }
  const std::vector<int> zero(t, 0);
  const UnitSplit split = SplitStraddlingUnits(units, s, s2, zero, zero);
  ASSERT_EQ(split.splits, 1);
  ASSERT_EQ(split.units.rows(), 2);
  EXPECT_EQ(split.parent, (std::vector<int>{0, 0}));
  // Symmetric about a plane between the two columns of states (x in (-0.01, 0.01)).
  const double mid = 0.5 * (split.units(0, 0) + split.units(1, 0));
  EXPECT_GT(mid, -0.01);
  EXPECT_LT(mid, 0.01);
  EXPECT_NEAR(split.units(0, 1), split.units(1, 1), 1e-12);
  EXPECT_LT(split.units(0, 0) * split.units(1, 0), 0.0);
  // Moves that cross the plane: no split.
  for (int i = 0; i < t; ++i) s2(i, 0) = -s(i, 0);
  EXPECT_EQ(SplitStraddlingUnits(units, s, s2, zero, zero).splits, 0);
}

}  // namespace
}  // namespace ggk
