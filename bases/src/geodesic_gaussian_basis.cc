#include "ggk/bases/geodesic_gaussian_basis.h"

#include <fmt/format.h>

#include "ggk/core/error.h"

namespace ggk {
namespace {
const GeodesicGaussianBasis::Options& Validated(const GeodesicGaussianBasis::Options& options) {
  options.Validate();
  return options;
}
}  // namespace

void GeodesicGaussianBasis::Options::Validate() const {
  CheckKernelWidth(sigma, "GeodesicGaussianBasis");
  CheckKernelSupport(support, "GeodesicGaussianBasis");
  distances().Validate();
}

GeodesicGaussianBasis::GeodesicGaussianBasis(const Graph& graph, std::vector<StateId> centers,
                                             const Options& options)
    : GaussianKernelBasis(
          BasisType::kGeodesicGaussian,
          Validated(options).support == kFullSupport
              ? GeodesicDistances(graph, centers, options.distances())
              : Eigen::MatrixXd(),
          options.support == kFullSupport
              ? KernelNeighbourhoods()
              : GeodesicDistancesWithin(
                    graph, centers,
                    std::vector<double>(centers.size(), options.support * options.sigma),
                    options.distances()),
          std::vector<double>(centers.size(), options.sigma), centers, options.support),
      engine_(options.support == kFullSupport ? options.distances().ChooseEngine(graph, centers)
                                              : ShortestPathAlgorithm::kBinaryHeap) {}

}  // namespace ggk
