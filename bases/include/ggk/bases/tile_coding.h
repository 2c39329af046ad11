#pragma once
/// \file
/// Tile coding (Sutton and Barto 2018, section 9.5.4; Sutton's tiles3): T tilings of the scaled
/// box, each a grid of g_k tiles per component offset from the others, one binary feature per
/// tile; every state has exactly T non-zero features, each 1. The features are sparse and LSPI
/// takes the sparse LSTD-Q path with them.
///
/// With x~ = (s - low) / (high - low) clamped to [0, 1] and q_k = floor(x~_k g_k T), tiling t
/// puts s in tile coordinate c_k = floor((q_k + o_k(t)) / T) with the offsets of tiles3:
/// asymmetric o_k(t) = t (2k + 1) mod T (the displacement vector 1, 3, 5, ...), uniform
/// o_k(t) = t. tiles3 displaces by t (2k + 1) without the modulus, which shifts a whole number
/// of tiles and gives the same partition: its coordinate is c_k + floor(t (2k + 1) / T).
/// Coordinates run over 0..g_k, so a tiling has prod_k (g_k + 1) tiles and the feature of tile c
/// in tiling t is t prod_k (g_k + 1) + sum_k c_k stride_k (the last component fastest). With a
/// hash size H (a multiple of T) each tiling owns H / T slots instead, and the tile's feature is
/// t H / T + SplitMix64 hash of (t, c) mod H / T, so a row still has T distinct non-zeros.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ggk/bases/continuous_basis.h"
#include "ggk/bases/state_box.h"
#include "ggk/core/enum_names.h"
#include "ggk/core/number_rule.h"

namespace ggk {

enum class TileOffsets { kAsymmetric, kUniform };
inline constexpr std::array<EnumName<TileOffsets>, 2> kTileOffsetsNames = {{
    {TileOffsets::kAsymmetric, "asymmetric"},
    {TileOffsets::kUniform, "uniform"},
}};

class TileCoding final : public ContinuousBasis {
 public:
  static constexpr NumberRule kTilingsRule{1, 1024, false, false, true};
  static constexpr NumberRule kTilesRule{1, 100000, false, false, true};
  /// Largest number of features, unhashed or hashed.
  static constexpr std::int64_t kMaxFeatures = 100000000;

  /// \param tiles g_k, one per component of the box.
  /// \param hash_size 0 for none, else a multiple of `tilings` up to kMaxFeatures.
  /// \throws InvalidArgument for counts outside their rules or of the wrong size, a bad box, a
  ///   hash size that is not a multiple of the tilings, or more than kMaxFeatures features.
  TileCoding(int tilings, std::vector<int> tiles, TileOffsets offsets, std::int64_t hash_size,
             StateBox box);

  std::string name() const override { return "tiles"; }
  int dimension() const override { return box_.dimension(); }
  int num_features() const override { return static_cast<int>(num_features_); }
  bool is_sparse() const override { return true; }
  /// Dense t x p; for tests and small bases (SparseFeatures is what LSPI uses).
  Eigen::MatrixXd Features(const PointMatrix& states, int num_threads = 1) const override;
  /// Row-major t x p with exactly T entries of 1 per row, in increasing column order.
  SparseBasisValues SparseFeatures(const PointMatrix& states, int num_threads = 1) const override;
  std::string Describe() const override;
  const StateBox* scaling_box() const override { return &box_; }

  int tilings() const { return tilings_; }
  const std::vector<int>& tiles() const { return tiles_; }
  TileOffsets offsets() const { return offsets_; }
  std::int64_t hash_size() const { return hash_size_; }
  const StateBox& box() const { return box_; }
  /// The tile coordinates c of state `s` (d numbers) in tiling t, as the file comment defines.
  std::vector<int> Coordinates(const double* s, int tiling) const;
  /// The T feature indices of state `s`, one per tiling, increasing.
  void ActiveFeatures(const double* s, int* out) const;

 private:
  int tilings_;
  std::vector<int> tiles_;
  TileOffsets offsets_;
  std::int64_t hash_size_;
  StateBox box_;
  std::int64_t per_tiling_ = 0;  // features of one tiling: prod (g_k + 1), or H / T
  std::int64_t num_features_ = 0;
};

}  // namespace ggk
