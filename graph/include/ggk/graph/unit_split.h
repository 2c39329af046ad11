#pragma once
/// \file
/// Splitting the units of a discretisation that straddle a thin obstacle (issue 34, the paper's
/// section 7): new, ggk's own construction. A unit straddles a wall when a hyperplane through it
/// has many of its states on both sides, many transitions close to it, and none crossing it: in
/// open space a quarter or more of the transitions near any such plane cross it, behind a wall
/// none do. Such a unit is replaced by two units mirrored about the plane, so that the
/// nearest-unit rule (Eq. 21's u(s)) follows the wall there, and the unit graph built afterwards
/// has no edge across it.

#include <vector>

#include "ggk/graph/point_index.h"

namespace ggk {

struct UnitSplitOptions {
  /// Plane orientations tried in each coordinate plane (angles pi k / orientations); the
  /// coordinate axes always. Data of more than three components try the axes only.
  int orientations = 16;
  /// Offsets tried per orientation: between every two consecutive states along it (a wall's
  /// plane must fall in the one gap between its two sides), or at most this many evenly spaced
  /// ranks.
  int offsets = 256;
  /// Each side keeps at least this many of the unit's states and this share of them.
  int min_side_points = 3;
  double min_side_share = 0.05;
  /// Transitions with an end within one median step of the plane needed before "none crosses"
  /// counts as evidence (in open space a quarter to a half of them cross: 0 of 20 happens by
  /// chance about once in 10^3 to 10^6), and the share of them allowed to cross.
  int min_near = 30;
  double max_crossing_share = 0.0;
  /// A part may split again, this many times in all (a wall's corner inside one unit).
  int rounds = 2;
};

/// One split: the unit (a row of the input, or a part made by an earlier split of it, named by
/// its original unit), the plane normal . x = offset, the transitions near it (none crossing),
/// and how many of the unit's states lie below and above it.
struct SplitRecord {
  int unit = 0;
  Eigen::VectorXd normal;
  double offset = 0.0;
  int near = 0;
  int below = 0;
  int above = 0;
};

/// What SplitStraddlingUnits did.
struct UnitSplit {
  /// The units after splitting (k' x d): the untouched ones first, in their order, then the
  /// parts of the split ones.
  PointIndex::PointMatrix units;
  /// The original unit of each row of `units`.
  std::vector<int> parent;
  /// How many units were split, and each split (in the order they were made).
  int splits = 0;
  std::vector<SplitRecord> records;
};

/// Splits the straddling units of `units` (k x d), given every sample's state and next state
/// (t x d each) and the unit of each (`from`, `to`: nearest units). Each split replaces unit u
/// by its foot on the plane moved by +- the mean distance of its states to the plane, along the
/// plane's normal. Deterministic.
UnitSplit SplitStraddlingUnits(const PointIndex::PointMatrix& units,
                               const PointIndex::PointMatrix& states,
                               const PointIndex::PointMatrix& next_states,
                               const std::vector<int>& from, const std::vector<int>& to,
                               const UnitSplitOptions& options = UnitSplitOptions());

}  // namespace ggk
