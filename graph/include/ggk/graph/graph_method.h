#pragma once
/// \file
/// How a sample graph is built from transitions (issue 34, the paper's section 7): today's naive
/// graph, or one of the constructions that keep rare transitions (teleports, slips across a
/// wall) from becoming short-cuts. docs/robust-graphs.md explains and measures each.

#include <string>
#include <string_view>

namespace ggk {

/// One construction with its parameter. The text forms are the contract of `--graph-method` and
/// the configs' `graph` key:
///
///   naive              an edge for every observed s -> s' (s != s'), as the paper builds it
///   min-count:K        an edge needs at least K transitions, both directions pooled (default 2)
///   min-share:Q        an edge needs a share of at least Q of the outgoing transitions of one of
///                      its ends (count(u -> v) / out(u), the larger of the two directions;
///                      default 0.1)
///   neg-log-p          every observed edge, weighted -log p-hat (p-hat the larger of the two
///                      directions' empirical transition probabilities) divided by the median
///                      edge's -log p-hat, so rare transitions are long and a typical move keeps
///                      weight 1 (kernel widths stay in moves); times the Euclidean length with
///                      Euclidean weights
///   inverse-count      every observed edge, its weight times median count / count (the median
///                      edge's transitions over this edge's): a move seen as often as most keeps
///                      its weight, a teleport seen once becomes as long as the median edge's
///                      count of moves
///   prune:R[:K]        the naive graph without the edges supported by fewer than K transitions
///                      (default 3) whose ends are more than R times the edge's weight apart
///                      (default 3: the way around a square of a 4-neighbour grid, so that a
///                      rare move inside a room stays) in the graph of the edges with at least K
///                      transitions
///                      (EdgeSupport::supported_score): a rare move beside well-travelled ones
///                      stays, a rare jump between far-apart places goes
///   split              continuous states only: the unit graph after splitting every unit that
///                      straddles a thin obstacle (SplitStraddlingUnits, unit_split.h; new)
///
/// On finite domains every construction but neg-log-p and inverse-count gives a subgraph of the
/// naive graph with its weights; those two give the naive graph's edges with other weights.
/// Continuous states take naive and split.
struct GraphMethod {
  enum class Kind { kNaive, kMinCount, kMinShare, kNegLogP, kInverseCount, kPrune, kSplit };
  Kind kind = Kind::kNaive;
  /// min-count's K.
  int min_count = 2;
  /// min-share's Q, in (0, 1].
  double min_share = 0.1;
  /// prune's R (> 1; 3 measured best of 3 and 4 on the three-room design maze) and K (>= 1).
  double max_shortcut = 3.0;
  int prune_below = 3;

  /// Parses the text forms above.
  /// \throws InvalidArgument naming the text and the rule it broke.
  static GraphMethod Parse(std::string_view text);
  /// The canonical text form ("min-count:2", "prune:4:3"); Parse(ToString()) gives it back.
  std::string ToString() const;
  /// The forms, for messages and --help.
  static constexpr std::string_view kForms =
      "naive, min-count:K, min-share:Q, neg-log-p, inverse-count, prune:R[:K] or split";

  friend bool operator==(const GraphMethod&, const GraphMethod&) = default;
};

}  // namespace ggk
