#pragma once
/// \file
/// The bases researchers compare geodesic kernels with, named by one spec string that the command
/// line (`--basis fourier:order=5`), experiment configs ("basis": "tiles:tilings=8,tiles=10"),
/// result tables and model files share: NAME[:KEY=VALUE,...] with
/// - fourier: order (3), coupling (full | independent);
/// - poly: degree (2);
/// - tiles: tilings (8), tiles (8, or one count per component as 10x10), offsets
///   (asymmetric | uniform), hash_size (0: none);
/// - rbf-grid: grid (5, or AxB...), sigma (0.2, in the unit cube), constant (true | false).
/// Values in parentheses are the defaults. Every family scales states into a box first
/// (StateBox): a domain's own box, else the samples' range.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ggk/bases/continuous_basis.h"
#include "ggk/bases/fourier_basis.h"
#include "ggk/bases/state_basis.h"
#include "ggk/bases/state_box.h"
#include "ggk/bases/tile_coding.h"

namespace ggk {

struct PeerBasisSpec {
  /// kFourier, kPolynomial, kTileCoding or kRbfGrid.
  BasisType type = BasisType::kFourier;
  int order = 3;
  FourierCoupling coupling = FourierCoupling::kFull;
  int degree = 2;
  int tilings = 8;
  /// One count for every component, or one per component.
  std::vector<int> tiles = {8};
  TileOffsets offsets = TileOffsets::kAsymmetric;
  std::int64_t hash_size = 0;
  std::vector<int> grid = {5};
  double sigma = 0.2;
  bool constant = true;

  /// Whether `type` is one of the four families here.
  static bool IsPeer(BasisType type);
  /// Whether `text` names a peer family (the name before any ':' is fourier, poly, tiles or
  /// rbf-grid), so that Parse applies.
  static bool IsPeerSpec(std::string_view text);
  /// \throws InvalidArgument naming the key or value and the rule it broke: an unknown family or
  ///   key, a key given twice, a value that is not a number or outside its rule.
  static PeerBasisSpec Parse(std::string_view text);
  /// Every parameter of the family, in the order above: what Parse reads back to an equal spec.
  std::string ToString() const;
  /// The basis on `box` (its dimension decides how counts repeat).
  /// \throws InvalidArgument for a count list of another length than the box, or a size rule the
  ///   family's constructor enforces.
  std::unique_ptr<ContinuousBasis> Create(const StateBox& box) const;
  /// The number of functions in dimension d, without building the basis (memory estimates).
  double NumFeatures(int d) const;
};

}  // namespace ggk
