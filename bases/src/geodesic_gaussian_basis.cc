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
  distances().Validate();
}

GeodesicGaussianBasis::GeodesicGaussianBasis(const Graph& graph, std::vector<StateId> centers,
                                             const Options& options)
    : GaussianKernelBasis(BasisType::kGeodesicGaussian,
                          GeodesicDistances(graph, centers, Validated(options).distances()),
                          std::vector<double>(centers.size(), options.sigma), centers),
      engine_(options.distances().ChooseEngine(graph)) {}

}  // namespace ggk
