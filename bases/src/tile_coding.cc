#include "ggk/bases/tile_coding.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "ggk/core/error.h"
#include "ggk/core/parallel_for.h"
#include "ggk/core/random.h"

namespace ggk {

TileCoding::TileCoding(int tilings, std::vector<int> tiles, TileOffsets offsets,
                       std::int64_t hash_size, StateBox box)
    : tilings_(tilings),
      tiles_(std::move(tiles)),
      offsets_(offsets),
      hash_size_(hash_size),
      box_(std::move(box)) {
  kTilingsRule.Check(tilings, "tiles: tilings");
  box_.Validate("tiles");
  const int d = box_.dimension();
  if (static_cast<int>(tiles_.size()) != d)
    throw InvalidArgument(fmt::format("tiles: {} tile counts for dimension {}", tiles_.size(), d));
  double per_tiling = 1.0;
  for (int g : tiles_) {
    kTilesRule.Check(g, "tiles: tiles per component");
    per_tiling *= g + 1.0;
  }
  if (hash_size_ != 0) {
    if (hash_size_ < tilings_ || hash_size_ % tilings_ != 0 || hash_size_ > kMaxFeatures) {
      throw InvalidArgument(fmt::format(
          "tiles: hash size {} must be a multiple of the {} tilings, at most {} (0: no hashing)",
          hash_size_, tilings_, kMaxFeatures));
    }
    per_tiling_ = hash_size_ / tilings_;
  } else {
    if (per_tiling * tilings_ > static_cast<double>(kMaxFeatures)) {
      throw InvalidArgument(
          fmt::format("tiles: {} tilings of {} tiles are more than {} features: set a hash size",
                      tilings_, per_tiling, kMaxFeatures));
    }
    per_tiling_ = static_cast<std::int64_t>(per_tiling);
  }
  num_features_ = per_tiling_ * tilings_;
}

std::vector<int> TileCoding::Coordinates(const double* s, int tiling) const {
  const int d = dimension();
  std::vector<int> c(static_cast<std::size_t>(d));
  for (int k = 0; k < d; ++k) {
    const double x = std::clamp((s[k] - box_.low[k]) / (box_.high[k] - box_.low[k]), 0.0, 1.0);
    const auto g = static_cast<std::int64_t>(tiles_[static_cast<std::size_t>(k)]);
    const auto q = static_cast<std::int64_t>(std::floor(x * static_cast<double>(g * tilings_)));
    const std::int64_t o = offsets_ == TileOffsets::kAsymmetric
                               ? (static_cast<std::int64_t>(tiling) * (2 * k + 1)) % tilings_
                               : tiling;
    c[static_cast<std::size_t>(k)] = static_cast<int>((std::min(q, g * tilings_) + o) / tilings_);
  }
  return c;
}

void TileCoding::ActiveFeatures(const double* s, int* out) const {
  const int d = dimension();
  for (int t = 0; t < tilings_; ++t) {
    const std::vector<int> c = Coordinates(s, t);
    std::int64_t index = 0;
    if (hash_size_ == 0) {
      for (int k = 0; k < d; ++k)
        index = index * (tiles_[static_cast<std::size_t>(k)] + 1) + c[static_cast<std::size_t>(k)];
    } else {
      std::uint64_t h = SplitMix64(static_cast<std::uint64_t>(t));
      for (int k = 0; k < d; ++k)
        h = SplitMix64(h ^ static_cast<std::uint64_t>(c[static_cast<std::size_t>(k)]));
      index = static_cast<std::int64_t>(h % static_cast<std::uint64_t>(per_tiling_));
    }
    out[t] = static_cast<int>(t * per_tiling_ + index);
  }
}

SparseBasisValues TileCoding::SparseFeatures(const PointMatrix& states, int num_threads) const {
  CheckStates(states, "tiles");
  const Eigen::Index rows = states.rows();
  if (static_cast<double>(rows) * tilings_ > 2147483647.0) {
    throw InvalidArgument(
        fmt::format("tiles: {} states x {} tilings are more non-zeros than one sparse matrix holds",
                    rows, tilings_));
  }
  // Built directly in compressed form: row i holds columns index[i T .. i T + T), increasing.
  SparseBasisValues out(rows, static_cast<Eigen::Index>(num_features_));
  out.resizeNonZeros(rows * tilings_);
  int* outer = out.outerIndexPtr();
  for (Eigen::Index i = 0; i <= rows; ++i) outer[i] = static_cast<int>(i * tilings_);
  int* inner = out.innerIndexPtr();
  double* values = out.valuePtr();
  ParallelFor(static_cast<std::size_t>(rows), num_threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      ActiveFeatures(states.row(static_cast<Eigen::Index>(i)).data(),
                     inner + static_cast<std::ptrdiff_t>(i) * tilings_);
      std::fill_n(values + static_cast<std::ptrdiff_t>(i) * tilings_, tilings_, 1.0);
    }
  });
  return out;
}

Eigen::MatrixXd TileCoding::Features(const PointMatrix& states, int num_threads) const {
  return Eigen::MatrixXd(SparseFeatures(states, num_threads));
}

std::string TileCoding::Describe() const {
  std::string tiles;
  for (std::size_t k = 0; k < tiles_.size(); ++k)
    tiles += fmt::format("{}{}", k > 0 ? "x" : "", tiles_[k]);
  return fmt::format("tiles:tilings={},tiles={},offsets={},hash_size={}", tilings_, tiles,
                     EnumToString(kTileOffsetsNames, offsets_), hash_size_);
}

}  // namespace ggk
