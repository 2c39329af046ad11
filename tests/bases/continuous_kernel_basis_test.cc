#include "ggk/bases/continuous_kernel_basis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ggk/core/continuous_sample_set.h"
#include "ggk/core/error.h"
#include "ggk/core/random.h"
#include "ggk/graph/discretization.h"
#include "testing/graph_oracles.h"

namespace ggk {
namespace {

using PointMatrix = ContinuousKernelBasis::PointMatrix;

struct UnitSetup {
  PointMatrix units;
  std::vector<int> from;
  std::vector<int> to;
  Graph graph;
  std::vector<Arc> edges;
};

// 40 units in 3-D, 60 random transitions between them (two components likely).
UnitSetup MakeSetup(std::uint64_t seed) {
  Rng rng(seed);
  UnitSetup s;
  s.units.resize(40, 3);
  for (Eigen::Index i = 0; i < s.units.size(); ++i) s.units.data()[i] = 10.0 * rng.UniformDouble();
  for (int i = 0; i < 60; ++i) {
    s.from.push_back(static_cast<int>(rng.UniformInt(30)));  // units 30..39 only as targets
    s.to.push_back(static_cast<int>(rng.UniformInt(i % 4 == 0 ? 40 : 30)));
  }
  s.graph = BuildUnitGraph(s.units, s.from, s.to);
  for (std::size_t i = 0; i < s.from.size(); ++i) {
    if (s.from[i] != s.to[i]) {
      s.edges.push_back({static_cast<NodeId>(s.from[i]), static_cast<NodeId>(s.to[i]),
                         (s.units.row(s.from[i]) - s.units.row(s.to[i])).norm()});
    }
  }
  return s;
}

TEST(ContinuousKernelBasis, Eq21MatchesNearestUnitPlusFloydWarshall) {
  const UnitSetup s = MakeSetup(1);
  const std::vector<double> fw = testing::FloydWarshall(40, s.edges, false);
  const std::vector<int> centers = {0, 5, 17, 33, 39};
  const double sigma = 4.0;
  const ContinuousKernelBasis basis =
      ContinuousKernelBasis::Geodesic(s.graph, s.units, centers, sigma);
  Rng rng(2);
  PointMatrix states(300, 3);
  for (Eigen::Index i = 0; i < states.size(); ++i) states.data()[i] = 10.0 * rng.UniformDouble();
  states.row(0) = s.units.row(17);  // on a unit: ED = 0
  const Eigen::MatrixXd f = basis.Features(states);
  ASSERT_EQ(f.rows(), 300);
  ASSERT_EQ(f.cols(), 5);
  int zeros = 0;
  for (Eigen::Index i = 0; i < states.rows(); ++i) {
    // The nearest unit by brute force.
    int nearest = 0;
    for (int u = 1; u < 40; ++u) {
      if ((states.row(i) - s.units.row(u)).norm() < (states.row(i) - s.units.row(nearest)).norm())
        nearest = u;
    }
    const double ed = (states.row(i) - s.units.row(nearest)).norm();
    for (std::size_t j = 0; j < centers.size(); ++j) {
      const double sp = fw[static_cast<std::size_t>(nearest) * 40 + centers[j]];
      const double expected =
          std::isinf(sp) ? 0.0 : std::exp(-(ed + sp) * (ed + sp) / (2 * sigma * sigma));
      EXPECT_NEAR(f(i, static_cast<Eigen::Index>(j)), expected, 1e-12) << i << " " << j;
      zeros += expected == 0.0 ? 1 : 0;
    }
  }
  EXPECT_EQ(f(0, 2), 1.0);  // the state is center 17 itself
  EXPECT_GT(zeros, 0);      // unreachable centers give exactly 0
  // Threads do not change a bit.
  EXPECT_EQ(basis.Features(states, 2), f);
}

TEST(ContinuousKernelBasis, OrdinaryKernelIsTheEuclideanGaussianOfTheCenterUnits) {
  const UnitSetup s = MakeSetup(3);
  const std::vector<int> centers = {2, 9, 30};
  const ContinuousKernelBasis basis = ContinuousKernelBasis::Ordinary(s.units, centers, 2.5);
  Rng rng(4);
  PointMatrix states(50, 3);
  for (Eigen::Index i = 0; i < states.size(); ++i) states.data()[i] = 10.0 * rng.UniformDouble();
  const Eigen::MatrixXd f = basis.Features(states);
  for (Eigen::Index i = 0; i < 50; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double d2 = (states.row(i) - s.units.row(centers[j])).squaredNorm();
      EXPECT_NEAR(f(i, j), std::exp(-d2 / (2 * 2.5 * 2.5)), 1e-13);
    }
  }
}

TEST(ContinuousKernelBasis, RejectsBadParts) {
  const UnitSetup s = MakeSetup(5);
  EXPECT_THROW(ContinuousKernelBasis::Ordinary(s.units, {40}, 1.0), InvalidArgument);
  EXPECT_THROW(ContinuousKernelBasis::Ordinary(s.units, {}, 1.0), InvalidArgument);
  EXPECT_THROW(ContinuousKernelBasis::Ordinary(s.units, {1}, 0.0), InvalidArgument);
  EXPECT_THROW(ContinuousKernelBasis(BasisType::kGeodesicGaussian, s.units, {1},
                                     Eigen::MatrixXd::Zero(39, 1), 1.0),
               InvalidArgument);
  EXPECT_THROW(
      ContinuousKernelBasis(BasisType::kLaplacianEigen, s.units, {1}, Eigen::MatrixXd(), 1.0),
      InvalidArgument);
  const ContinuousKernelBasis basis = ContinuousKernelBasis::Ordinary(s.units, {1}, 1.0);
  EXPECT_THROW(basis.Features(PointMatrix::Zero(2, 4)), InvalidArgument);
}

// Issue 31, items 1 and 3: beyond the coordinate bound squared distances overflow, and the nearest
// unit of a state 1e200 away was the previous row's, so its Q-hat depended on row order. Such
// states are refused; a state just inside the bound, far from every unit, has every feature 0
// (the value of exp(-D^2 / 2 sigma^2) at its exact distance) whatever rows surround it.
TEST(ContinuousKernelBasis, FarStatesAreZeroWithinTheBoundAndRefusedBeyondIt) {
  const UnitSetup s = MakeSetup(8);
  const std::vector<int> centers = {0, 7, 19};
  for (const ContinuousKernelBasis& basis :
       {ContinuousKernelBasis::Geodesic(s.graph, s.units, centers, 2.0),
        ContinuousKernelBasis::Ordinary(s.units, centers, 2.0)}) {
    PointMatrix rows(3, 3);
    rows.row(0) = s.units.row(3);
    rows.row(1).setConstant(0.5 * ContinuousSampleSet::kMaxCoordinate);
    rows.row(2) = s.units.row(11);
    const Eigen::MatrixXd together = basis.Features(rows);
    EXPECT_TRUE(together.allFinite());
    EXPECT_EQ(together.row(1).cwiseAbs().maxCoeff(), 0.0);
    for (int i : {0, 2}) {
      const PointMatrix alone = rows.row(i);
      EXPECT_EQ(basis.Features(alone), together.row(i)) << "row " << i;
    }
    const Eigen::MatrixXd d = basis.Distances(rows.middleRows(1, 1));
    EXPECT_TRUE(d.allFinite());
    EXPECT_GT(d.minCoeff(), 0.4 * ContinuousSampleSet::kMaxCoordinate);
    for (double bad : {2.0 * ContinuousSampleSet::kMaxCoordinate, -1e200, 1e308,
                       std::numeric_limits<double>::quiet_NaN()}) {
      PointMatrix far = rows;
      far(1, 2) = bad;
      EXPECT_THROW(basis.Features(far), InvalidArgument) << bad;
    }
  }
}

}  // namespace
}  // namespace ggk
