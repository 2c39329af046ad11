// The peer bases (Fourier, polynomial, RBF grid, tile coding) against their formulas written out
// independently here, and tile coding against tiles3's own coordinate rule.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "ggk/bases/fourier_basis.h"
#include "ggk/bases/peer_basis_spec.h"
#include "ggk/bases/polynomial_basis.h"
#include "ggk/bases/rbf_grid.h"
#include "ggk/bases/tile_coding.h"
#include "ggk/core/error.h"
#include "ggk/core/random.h"

namespace ggk {
namespace {

using PointMatrix = ContinuousBasis::PointMatrix;

StateBox Box(std::vector<double> low, std::vector<double> high) {
  StateBox box;
  box.low = Eigen::Map<Eigen::VectorXd>(low.data(), static_cast<Eigen::Index>(low.size()));
  box.high = Eigen::Map<Eigen::VectorXd>(high.data(), static_cast<Eigen::Index>(high.size()));
  return box;
}

PointMatrix RandomStates(int t, const StateBox& box, std::uint64_t seed, double margin = 0.0) {
  Rng rng(seed);
  PointMatrix s(t, box.dimension());
  for (int i = 0; i < t; ++i) {
    for (int k = 0; k < box.dimension(); ++k) {
      const double w = box.high[k] - box.low[k];
      s(i, k) = box.low[k] - margin * w + (1.0 + 2.0 * margin) * w * rng.UniformDouble();
    }
  }
  return s;
}

TEST(FourierBasis, FullCouplingIsCosineOfEveryFrequencyVectorInProductOrder) {
  const StateBox box = Box({-1.2, -0.07}, {0.5, 0.07});
  const FourierBasis basis(3, FourierCoupling::kFull, box);
  ASSERT_EQ(basis.num_features(), 16);
  const PointMatrix s = RandomStates(50, box, 1);
  const Eigen::MatrixXd f = basis.Features(s, 2);
  for (int i = 0; i < 50; ++i) {
    const double x0 = (s(i, 0) + 1.2) / 1.7;
    const double x1 = (s(i, 1) + 0.07) / 0.14;
    int j = 0;
    for (int c0 = 0; c0 <= 3; ++c0) {
      for (int c1 = 0; c1 <= 3; ++c1, ++j) {
        EXPECT_NEAR(f(i, j), std::cos(std::numbers::pi * (c0 * x0 + c1 * x1)), 1e-12);
      }
    }
  }
}

TEST(FourierBasis, IndependentCouplingHasNoProductTerms) {
  const StateBox box = Box({0, 0, 0}, {1, 2, 4});
  const FourierBasis basis(4, FourierCoupling::kIndependent, box);
  ASSERT_EQ(basis.num_features(), 1 + 3 * 4);
  for (const std::vector<int>& c : basis.frequencies()) {
    int nonzero = 0;
    for (int v : c) nonzero += v != 0 ? 1 : 0;
    EXPECT_LE(nonzero, 1);
  }
  const PointMatrix s = RandomStates(20, box, 2);
  const Eigen::MatrixXd f = basis.Features(s);
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(f(i, 0), 1.0);
    // Component 2 (scaled by 4), frequency 3: feature 1 + 2 * 4 + 2.
    EXPECT_NEAR(f(i, 11), std::cos(std::numbers::pi * 3 * s(i, 2) / 4.0), 1e-12);
  }
}

TEST(FourierBasis, RefusesTooManyFunctionsAndBadBoxes) {
  EXPECT_THROW(
      FourierBasis(9, FourierCoupling::kFull, Box({0, 0, 0, 0, 0, 0, 0}, {1, 1, 1, 1, 1, 1, 1})),
      InvalidArgument);
  EXPECT_THROW(FourierBasis(3, FourierCoupling::kFull, Box({0, 1}, {1, 1})), InvalidArgument);
  EXPECT_THROW(FourierBasis(-1, FourierCoupling::kFull, Box({0}, {1})), InvalidArgument);
  const FourierBasis basis(2, FourierCoupling::kFull, Box({0, 0}, {1, 1}));
  PointMatrix wrong(1, 3);
  wrong.setZero();
  EXPECT_THROW(basis.Features(wrong), InvalidArgument);
  PointMatrix nan(1, 2);
  nan << 0.5, std::nan("");
  EXPECT_THROW(basis.Features(nan), InvalidArgument);
}

TEST(PolynomialBasis, MonomialsOfTotalDegreeAtMostNInProductOrder) {
  const StateBox box = Box({-2, 0}, {2, 10});
  const PolynomialBasis basis(3, box);
  ASSERT_EQ(basis.num_features(), 10);  // C(3 + 2, 2)
  const PointMatrix s = RandomStates(40, box, 3, 0.2);
  const Eigen::MatrixXd f = basis.Features(s);
  for (int i = 0; i < 40; ++i) {
    const double x = (s(i, 0) + 2.0) / 4.0;
    const double y = s(i, 1) / 10.0;
    int j = 0;
    for (int a = 0; a <= 3; ++a) {
      for (int b = 0; b <= 3; ++b) {
        if (a + b > 3) continue;
        EXPECT_NEAR(f(i, j), std::pow(x, a) * std::pow(y, b), 1e-12) << a << ' ' << b;
        ++j;
      }
    }
  }
  EXPECT_EQ(PolynomialBasis::Count(4, 8), 495.0);
  EXPECT_EQ(
      PolynomialBasis(4, Box({0, 0, 0, 0, 0, 0, 0, 0}, {1, 1, 1, 1, 1, 1, 1, 1})).num_features(),
      495);
}

TEST(RbfGrid, GaussiansOnTheGridWithAConstantFirst) {
  const StateBox box = Box({-1, -2}, {1, 2});
  const RbfGrid basis({3, 2}, 0.3, true, box);
  ASSERT_EQ(basis.num_features(), 7);
  const PointMatrix s = RandomStates(30, box, 4);
  const Eigen::MatrixXd f = basis.Features(s);
  const double cx[] = {0.0, 0.5, 1.0};
  const double cy[] = {0.0, 1.0};
  for (int i = 0; i < 30; ++i) {
    EXPECT_EQ(f(i, 0), 1.0);
    const double x = (s(i, 0) + 1.0) / 2.0;
    const double y = (s(i, 1) + 2.0) / 4.0;
    int j = 1;
    for (double a : cx) {
      for (double b : cy) {
        const double d2 = (x - a) * (x - a) + (y - b) * (y - b);
        EXPECT_NEAR(f(i, j++), std::exp(-d2 / (2 * 0.3 * 0.3)), 1e-12);
      }
    }
  }
  const RbfGrid single({1}, 0.5, false, Box({0}, {2}));
  EXPECT_EQ(single.centers()(0, 0), 0.5);
}

// tiles3.py (Sutton), for floats already scaled so that one unit is one tile:
//   qfloats = [floor(f * numtilings) for f in floats]; for tiling in range(numtilings):
//   coords = [tiling]; b = tiling; for q in qfloats: coords.append((q + b) // numtilings);
//   b += tiling * 2
std::vector<long> Tiles3Coordinates(const std::vector<double>& floats, int numtilings, int tiling) {
  std::vector<long> coords;
  long b = tiling;
  for (double f : floats) {
    const auto q = static_cast<long>(std::floor(f * numtilings));
    coords.push_back((q + b) / numtilings);  // q + b >= 0 here, so // is /
    b += tiling * 2;
  }
  return coords;
}

TEST(TileCoding, CoordinatesAreTiles3sUpToAWholeTileShift) {
  const StateBox box = Box({-1.2, -0.07, 0}, {0.5, 0.07, 3});
  const std::vector<int> tiles = {10, 6, 4};
  const int tilings = 8;
  const TileCoding coding(tilings, tiles, TileOffsets::kAsymmetric, 0, box);
  const PointMatrix s = RandomStates(200, box, 5);
  for (int i = 0; i < 200; ++i) {
    std::vector<double> floats;
    for (int k = 0; k < 3; ++k)
      floats.push_back((s(i, k) - box.low[k]) / (box.high[k] - box.low[k]) * tiles[k]);
    for (int t = 0; t < tilings; ++t) {
      const std::vector<int> ours = coding.Coordinates(s.row(i).data(), t);
      const std::vector<long> theirs = Tiles3Coordinates(floats, tilings, t);
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(ours[k] + (t * (2 * k + 1)) / tilings, theirs[k]) << i << ' ' << t << ' ' << k;
        EXPECT_GE(ours[k], 0);
        EXPECT_LE(ours[k], tiles[k]);
      }
    }
  }
}

TEST(TileCoding, EveryRowHasExactlyTDistinctUnitFeatures) {
  const StateBox box = Box({0, 0}, {1, 1});
  for (std::int64_t hash : {std::int64_t{0}, std::int64_t{64}}) {
    const TileCoding coding(4, {5, 5}, TileOffsets::kAsymmetric, hash, box);
    EXPECT_EQ(coding.num_features(), hash == 0 ? 4 * 36 : 64);
    const PointMatrix s = RandomStates(300, box, 6, 0.1);  // some outside: clamped
    const SparseBasisValues f = coding.SparseFeatures(s, 2);
    ASSERT_EQ(f.nonZeros(), 300 * 4);
    for (int i = 0; i < 300; ++i) {
      std::set<int> columns;
      int previous = -1;
      for (SparseBasisValues::InnerIterator it(f, i); it; ++it) {
        EXPECT_EQ(it.value(), 1.0);
        EXPECT_GT(it.col(), previous);
        previous = static_cast<int>(it.col());
        // Tiling t owns the columns [t p / T, (t + 1) p / T).
        columns.insert(static_cast<int>(it.col()) / (coding.num_features() / 4));
      }
      EXPECT_EQ(columns.size(), 4u);
    }
    EXPECT_EQ(Eigen::MatrixXd(f), coding.Features(s));
  }
}

TEST(TileCoding, NearbyStatesShareTilingsAndFarOnesDoNot) {
  const StateBox box = Box({0}, {1});
  const TileCoding coding(8, {10}, TileOffsets::kAsymmetric, 0, box);
  PointMatrix s(3, 1);
  s << 0.503, 0.5055, 0.9;  // 0.0025 apart (a fifth of 1/80), then far
  const Eigen::MatrixXd f = coding.Features(s);
  const double shared_near = f.row(0).dot(f.row(1));
  const double shared_far = f.row(0).dot(f.row(2));
  EXPECT_GE(shared_near, 7.0);  // at most one tiling boundary lies between them
  EXPECT_EQ(shared_far, 0.0);
}

TEST(TileCoding, RefusesBadSizes) {
  const StateBox box = Box({0, 0}, {1, 1});
  EXPECT_THROW(TileCoding(8, {5}, TileOffsets::kAsymmetric, 0, box), InvalidArgument);
  EXPECT_THROW(TileCoding(8, {5, 5}, TileOffsets::kAsymmetric, 60, box), InvalidArgument);
  EXPECT_THROW(TileCoding(0, {5, 5}, TileOffsets::kAsymmetric, 0, box), InvalidArgument);
  EXPECT_THROW(TileCoding(1024, {100000, 100000}, TileOffsets::kAsymmetric, 0, box),
               InvalidArgument);
}

TEST(PeerBasisSpec, ParsesWhatItWritesAndFillsDefaults) {
  for (const char* text : {"fourier", "fourier:order=5,coupling=independent", "poly:degree=4",
                           "tiles:tilings=16,tiles=10x7,offsets=uniform,hash_size=4096",
                           "rbf-grid:grid=3x4,sigma=0.25,constant=false", "tiles"}) {
    const PeerBasisSpec spec = PeerBasisSpec::Parse(text);
    const std::string canonical = spec.ToString();
    EXPECT_EQ(PeerBasisSpec::Parse(canonical).ToString(), canonical) << text;
  }
  EXPECT_EQ(PeerBasisSpec::Parse("fourier").ToString(), "fourier:order=3,coupling=full");
  EXPECT_EQ(PeerBasisSpec::Parse("tiles:tiles=4").ToString(),
            "tiles:tilings=8,tiles=4,offsets=asymmetric,hash_size=0");
  const StateBox box = Box({0, 0}, {1, 2});
  EXPECT_EQ(PeerBasisSpec::Parse("tiles:tiles=4").Create(box)->num_features(), 8 * 25);
  EXPECT_EQ(PeerBasisSpec::Parse("tiles:tiles=4").NumFeatures(2), 8 * 25);
  EXPECT_EQ(PeerBasisSpec::Parse("rbf-grid:grid=3x2").Create(box)->num_features(), 7);
  EXPECT_EQ(PeerBasisSpec::Parse("fourier:order=2").Create(box)->Describe(),
            "fourier:order=2,coupling=full");
}

TEST(PeerBasisSpec, RefusesWithTheKeyAndTheRule) {
  const auto message = [](const char* text) {
    try {
      PeerBasisSpec::Parse(text);
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("fourier:degree=3").find("no key 'degree'"), std::string::npos);
  EXPECT_NE(message("fourier:order=3,order=4").find("given twice"), std::string::npos);
  EXPECT_NE(message("fourier:order=2.5").find("order"), std::string::npos);
  EXPECT_NE(message("poly:degree=x").find("not a finite number"), std::string::npos);
  EXPECT_NE(message("tiles:tiles=4x0").find("tiles"), std::string::npos);
  EXPECT_NE(message("rbf-grid:sigma=0").find("sigma"), std::string::npos);
  EXPECT_NE(message("rbf-grid:constant=yes").find("true or false"), std::string::npos);
  EXPECT_NE(message("fourier:order").find("KEY=VALUE"), std::string::npos);
  EXPECT_NE(message("ggk").find("not one of"), std::string::npos);
  EXPECT_THROW(PeerBasisSpec::Parse("tiles:tiles=4x4x4").Create(Box({0, 0}, {1, 1})),
               InvalidArgument);
}

}  // namespace
}  // namespace ggk
