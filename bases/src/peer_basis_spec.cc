#include "ggk/bases/peer_basis_spec.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <set>

#include "ggk/bases/gaussian_kernel_basis.h"
#include "ggk/bases/polynomial_basis.h"
#include "ggk/bases/rbf_grid.h"
#include "ggk/core/error.h"

namespace ggk {
namespace {

double ReadNumber(std::string_view key, std::string_view value) {
  double x = 0.0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), x);
  if (error != std::errc() || end != value.data() + value.size() || !std::isfinite(x)) {
    throw InvalidArgument(
        fmt::format("basis: {}={} is not a finite number", key, Printable(value)));
  }
  return x;
}

int ReadInteger(std::string_view key, std::string_view value, const NumberRule& rule) {
  const double x = ReadNumber(key, value);
  rule.Check(x, fmt::format("basis: {}", key));
  return static_cast<int>(x);
}

std::vector<int> ReadCounts(std::string_view key, std::string_view value, const NumberRule& rule) {
  std::vector<int> counts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t x = value.find('x', begin);
    counts.push_back(ReadInteger(key, value.substr(begin, x - begin), rule));
    if (x == std::string_view::npos) break;
    begin = x + 1;
  }
  return counts;
}

bool ReadBoolean(std::string_view key, std::string_view value) {
  if (value == "true") return true;
  if (value == "false") return false;
  throw InvalidArgument(fmt::format("basis: {}={} must be true or false", key, Printable(value)));
}

std::string JoinCounts(const std::vector<int>& counts) {
  std::string out;
  for (std::size_t k = 0; k < counts.size(); ++k)
    out += fmt::format("{}{}", k > 0 ? "x" : "", counts[k]);
  return out;
}

// One count per component: a single count repeats.
std::vector<int> PerComponent(const std::vector<int>& counts, int d, const char* what) {
  if (counts.size() == 1) return std::vector<int>(static_cast<std::size_t>(d), counts[0]);
  if (static_cast<int>(counts.size()) != d) {
    throw InvalidArgument(
        fmt::format("basis: {} has {} counts for {} state components", what, counts.size(), d));
  }
  return counts;
}

}  // namespace

bool PeerBasisSpec::IsPeer(BasisType type) {
  return type == BasisType::kFourier || type == BasisType::kPolynomial ||
         type == BasisType::kTileCoding || type == BasisType::kRbfGrid;
}

bool PeerBasisSpec::IsPeerSpec(std::string_view text) {
  const std::string_view name = text.substr(0, text.find(':'));
  return name == "fourier" || name == "poly" || name == "tiles" || name == "rbf-grid";
}

PeerBasisSpec PeerBasisSpec::Parse(std::string_view text) {
  const std::size_t colon = text.find(':');
  PeerBasisSpec spec;
  spec.type = BasisTypeFromString(text.substr(0, colon));
  if (!IsPeer(spec.type)) {
    throw InvalidArgument(fmt::format("basis: {} is not one of fourier, poly, tiles, rbf-grid",
                                      Printable(text.substr(0, colon))));
  }
  if (colon == std::string_view::npos) return spec;
  std::set<std::string, std::less<>> seen;
  std::string_view rest = text.substr(colon + 1);
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    const std::size_t equals = item.find('=');
    if (equals == std::string_view::npos || equals == 0) {
      throw InvalidArgument(
          fmt::format("basis: '{}' in '{}' must be KEY=VALUE", Printable(item), Printable(text)));
    }
    const std::string_view key = item.substr(0, equals);
    const std::string_view value = item.substr(equals + 1);
    if (!seen.emplace(key).second)
      throw InvalidArgument(fmt::format("basis: {} is given twice", Printable(key)));
    const auto unknown = [&](const char* known) {
      return InvalidArgument(fmt::format("basis: {} has no key '{}' (its keys: {})",
                                         ggk::ToString(spec.type), Printable(key), known));
    };
    switch (spec.type) {
      case BasisType::kFourier:
        if (key == "order") {
          spec.order = ReadInteger(key, value, FourierBasis::kOrderRule);
        } else if (key == "coupling") {
          spec.coupling = EnumFromString(kFourierCouplingNames, value, "fourier coupling");
        } else {
          throw unknown("order, coupling");
        }
        break;
      case BasisType::kPolynomial:
        if (key != "degree") throw unknown("degree");
        spec.degree = ReadInteger(key, value, PolynomialBasis::kDegreeRule);
        break;
      case BasisType::kTileCoding:
        if (key == "tilings") {
          spec.tilings = ReadInteger(key, value, TileCoding::kTilingsRule);
        } else if (key == "tiles") {
          spec.tiles = ReadCounts(key, value, TileCoding::kTilesRule);
        } else if (key == "offsets") {
          spec.offsets = EnumFromString(kTileOffsetsNames, value, "tile offsets");
        } else if (key == "hash_size") {
          const double h = ReadNumber(key, value);
          NumberRule{0, static_cast<double>(TileCoding::kMaxFeatures), false, false, true}.Check(
              h, "basis: hash_size");
          spec.hash_size = static_cast<std::int64_t>(h);
        } else {
          throw unknown("tilings, tiles, offsets, hash_size");
        }
        break;
      case BasisType::kRbfGrid:
        if (key == "grid") {
          spec.grid = ReadCounts(key, value, RbfGrid::kGridRule);
        } else if (key == "sigma") {
          spec.sigma = ReadNumber(key, value);
          kKernelWidthRule.Check(spec.sigma, "basis: sigma");
        } else if (key == "constant") {
          spec.constant = ReadBoolean(key, value);
        } else {
          throw unknown("grid, sigma, constant");
        }
        break;
      default:
        GGK_CHECK(false);
    }
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
  }
  return spec;
}

std::string PeerBasisSpec::ToString() const {
  switch (type) {
    case BasisType::kFourier:
      return fmt::format("fourier:order={},coupling={}", order,
                         EnumToString(kFourierCouplingNames, coupling));
    case BasisType::kPolynomial:
      return fmt::format("poly:degree={}", degree);
    case BasisType::kTileCoding:
      return fmt::format("tiles:tilings={},tiles={},offsets={},hash_size={}", tilings,
                         JoinCounts(tiles), EnumToString(kTileOffsetsNames, offsets), hash_size);
    case BasisType::kRbfGrid:
      return fmt::format("rbf-grid:grid={},sigma={},constant={}", JoinCounts(grid), sigma,
                         constant ? "true" : "false");
    default:
      GGK_CHECK(false);
  }
  return {};
}

std::unique_ptr<ContinuousBasis> PeerBasisSpec::Create(const StateBox& box) const {
  box.Validate("basis");
  const int d = box.dimension();
  switch (type) {
    case BasisType::kFourier:
      return std::make_unique<FourierBasis>(order, coupling, box);
    case BasisType::kPolynomial:
      return std::make_unique<PolynomialBasis>(degree, box);
    case BasisType::kTileCoding:
      return std::make_unique<TileCoding>(tilings, PerComponent(tiles, d, "tiles"), offsets,
                                          hash_size, box);
    case BasisType::kRbfGrid:
      return std::make_unique<RbfGrid>(PerComponent(grid, d, "grid"), sigma, constant, box);
    default:
      throw InvalidArgument(fmt::format("basis: {} is not a peer basis", ggk::ToString(type)));
  }
}

double PeerBasisSpec::NumFeatures(int d) const {
  const auto product = [&](const std::vector<int>& counts, int add) {
    double p = 1.0;
    for (int k = 0; k < d; ++k)
      p *= (counts.size() == 1 ? counts[0] : counts[static_cast<std::size_t>(k) % counts.size()]) +
           add;
    return p;
  };
  switch (type) {
    case BasisType::kFourier:
      return FourierBasis::Count(order, coupling, d);
    case BasisType::kPolynomial:
      return PolynomialBasis::Count(degree, d);
    case BasisType::kTileCoding:
      return hash_size != 0 ? static_cast<double>(hash_size) : tilings * product(tiles, 1);
    case BasisType::kRbfGrid:
      return product(grid, 0) + (constant ? 1 : 0);
    default:
      return 0.0;
  }
}

}  // namespace ggk
