#include "ggk/bases/state_basis_factory.h"

#include <fmt/format.h>

#include <cmath>

#include "ggk/bases/coordinate_basis.h"
#include "ggk/bases/ordinary_gaussian_basis.h"
#include "ggk/bases/tabular_basis.h"
#include "ggk/core/error.h"

namespace ggk {

double BasisOptions::FunctionCount(int dimension) const {
  return PeerBasisSpec::IsPeer(type) ? peer.NumFeatures(dimension) : num_features;
}

MemoryEstimate BasisOptions::Memory(double num_states, int dimension) const {
  if (type == BasisType::kTileCoding)
    return MemoryEstimate().Add("the tile-coding state basis", num_states * peer.tilings, 12);
  if (sparse()) return MemoryEstimate().Add("the sparse state basis", num_states, 16);
  return MemoryEstimate().Add("the state basis", num_states * FunctionCount(dimension),
                              sizeof(double));
}

void BasisOptions::Validate() const {
  if (PeerBasisSpec::IsPeer(type) && peer.type != type) {
    throw InvalidArgument(fmt::format("basis: the {} basis has the parameters of {}",
                                      ToString(type), ToString(peer.type)));
  }
  if (type == BasisType::kTabular || PeerBasisSpec::IsPeer(type)) {
    if (num_features < 1)
      throw InvalidArgument(
          fmt::format("basis: number of functions p = {} must be >= 1", num_features));
  } else {
    kKernelsRule.Check(num_features, "basis: number of functions p");
  }
  if (type == BasisType::kOrdinaryGaussian || type == BasisType::kGeodesicGaussian)
    kKernelWidthRule.Check(sigma, "basis: sigma");
  if (!(support > 0.0)) {
    throw InvalidArgument(fmt::format(
        "basis: support C = {} must be > 0 (kernels cut beyond C sigma; infinity for none)",
        support));
  }
  if (support != kFullSupport && type != BasisType::kOrdinaryGaussian &&
      type != BasisType::kGeodesicGaussian) {
    throw InvalidArgument(fmt::format(
        "basis: a compact support (C = {}) applies to the ogk and ggk kernels, not to {}", support,
        ToString(type)));
  }
}

std::unique_ptr<StateBasis> CreateStateBasis(const BasisOptions& options, const Domain& domain,
                                             const Graph& graph, Rng& rng) {
  options.Validate();
  switch (options.type) {
    case BasisType::kOrdinaryGaussian:
    case BasisType::kGeodesicGaussian: {
      CenterOptions centers = options.centers;
      centers.num_centers = options.num_features;
      std::vector<StateId> chosen = SelectCenters(centers, domain, graph, rng);
      if (options.type == BasisType::kOrdinaryGaussian) {
        return std::make_unique<OrdinaryGaussianBasis>(domain, std::move(chosen), options.sigma,
                                                       options.support);
      }
      GeodesicGaussianBasis::Options ggk = options.ggk;
      ggk.sigma = options.sigma;
      ggk.support = options.support;
      return std::make_unique<GeodesicGaussianBasis>(graph, std::move(chosen), ggk);
    }
    case BasisType::kLaplacianEigen: {
      LaplacianEigenBasis::Options gle = options.gle;
      gle.num_features = options.num_features;
      return std::make_unique<LaplacianEigenBasis>(graph, gle);
    }
    case BasisType::kTabular:
      return std::make_unique<TabularBasis>(domain.num_states());
    case BasisType::kDiffusionWavelet: {
      DiffusionWaveletBasis::Options dw = options.dw;
      dw.num_features = options.num_features;
      return std::make_unique<DiffusionWaveletBasis>(graph, dw);
    }
    case BasisType::kFourier:
    case BasisType::kTileCoding:
    case BasisType::kPolynomial:
    case BasisType::kRbfGrid:
      return std::make_unique<CoordinateBasis>(options.peer, domain);
  }
  GGK_CHECK(false);
  return nullptr;
}

}  // namespace ggk
