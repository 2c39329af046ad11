#pragma once
/// \file
/// Deterministic grid-world mazes read from text files (docs/notation.md, "Maze files").

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ggk/domains/deterministic_domain.h"

namespace ggk {

/// A maze of free cells and walls with four deterministic moves.
///
/// File format: one row per line, top row first; `.` free, `#` wall, `G` goal (free, one or more),
/// `S` optional start (free, at most one); all rows of equal length; lines whose first character is
/// `;` are comments. Coordinates: x = column (1-based, left to right), y = row counted from the
/// bottom (1-based). Outside the grid is wall.
///
/// States are the free cells numbered in reading order (top row first, left to right). Actions are
/// up (0), down (1), left (2), right (3); an action that would enter a wall or leave the grid is
/// disallowed. Entering a goal gives reward 1; under GoalConvention::kAbsorbing the step is
/// absorbing and goals have no allowed actions.
class GridWorld : public DeterministicDomain {
 public:
  static constexpr ActionId kUp = 0;
  static constexpr ActionId kDown = 1;
  static constexpr ActionId kLeft = 2;
  static constexpr ActionId kRight = 3;
  static constexpr int kNumActions = 4;

  /// Largest maze file read, in bytes (16 MB: a 4096 x 4096 maze).
  static constexpr std::uintmax_t kMaxFileBytes = 16u << 20;

  struct Options {
    /// How goals are modelled; kAbsorbing is the reconstruction that matches the paper (RECON).
    GoalConvention goal_convention = GoalConvention::kAbsorbing;
  };

  /// Reads a maze file.
  /// \throws ParseError naming file, line and column for: a missing or unreadable file (line 0),
  ///   an empty maze, ragged rows, an unknown character, more than one `S`, no free cell, no goal.
  static GridWorld FromFile(const std::string& path, const Options& options);
  static GridWorld FromFile(const std::string& path) { return FromFile(path, Options()); }
  /// Parses maze text; `source` names it in error messages.
  static GridWorld FromString(std::string_view text, const std::string& source,
                              const Options& options);
  static GridWorld FromString(std::string_view text, const std::string& source) {
    return FromString(text, source, Options());
  }

  // Domain interface (the model is DeterministicDomain's).
  std::string name() const override { return name_; }
  int coordinate_dimension() const override { return 2; }
  std::vector<std::string> CoordinateNames() const override { return {"x", "y"}; }
  Eigen::VectorXd Coordinates(StateId s) const override;

  /// Grid size in cells.
  int width() const { return width_; }
  int height() const { return height_; }
  /// Column x (1-based) and row-from-bottom y (1-based) of state s.
  int x(StateId s) const { return cell_x_[s]; }
  int y(StateId s) const { return cell_y_[s]; }
  /// The state at (x, y), or -1 for a wall or a position outside the grid.
  StateId StateAt(int x, int y) const;
  /// The `S` cell, if the file marks one.
  std::optional<StateId> start() const { return start_; }
  /// The maze in file format (without comments).
  std::string ToText() const;

 private:
  GridWorld() = default;
  void Finish(GoalConvention convention, std::vector<std::uint8_t> is_goal);

  std::string name_;
  int width_ = 0;
  int height_ = 0;
  std::vector<StateId> state_at_;  // (height - y) * width + (x - 1) -> state or -1
  std::vector<int> cell_x_;
  std::vector<int> cell_y_;
  std::optional<StateId> start_;
};

}  // namespace ggk
