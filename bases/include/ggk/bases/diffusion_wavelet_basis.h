#pragma once
/// \file
/// Diffusion wavelets (Coifman & Maggioni 2006; paper section 4.4; docs/notation.md, "Bases").

#include <Eigen/Core>
#include <array>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "ggk/bases/state_basis.h"
#include "ggk/core/enum_names.h"
#include "ggk/core/number_rule.h"
#include "ggk/graph/graph.h"

namespace ggk {

/// Order in which the dictionary's functions are taken into the basis.
/// kGlobalFirst (default, RECON reading of "the most global p"): the coarsest scaling functions
/// Phi_J, then wavelets Psi_J, Psi_{J-1}, ..., Psi_1. kLocalFirst: Psi_1, Psi_2, ..., Psi_J, Phi_J.
enum class DiffusionWaveletOrder { kGlobalFirst, kLocalFirst };
/// The names of DiffusionWaveletOrder, in the order the command line lists them.
inline constexpr std::array<EnumName<DiffusionWaveletOrder>, 2> kDiffusionWaveletOrderNames = {{
    {DiffusionWaveletOrder::kGlobalFirst, "global-first"},
    {DiffusionWaveletOrder::kLocalFirst, "local-first"},
}};
std::string ToString(DiffusionWaveletOrder order);
/// "global-first" or "local-first".
DiffusionWaveletOrder DiffusionWaveletOrderFromString(std::string_view text);

/// How the tree is computed (docs/notation.md, "Bases").
/// kQrTree (default): the multiscale QR tree of the authors' code, as docs/notation.md
/// reconstructs it; dense, O(J n^3) time and O(n^2) memory.
/// kSpectral (ggk's own, not the paper's algorithm): Coifman & Maggioni's spectral definition of
/// the same spaces, V_j = span{eigenvectors of T with |lambda|^(2^(j-1)) >= precision}, from the
/// sparse matrix I - T^2 (Sylvester inertia counts and shift-invert Lanczos), with orthonormal
/// bases localised by the same pivoted Gram-Schmidt applied to the projected columns of the
/// diffusion. It builds only the coarse levels the selection takes its functions from, and
/// computes only the functions it selects. Level sizes equal the QR tree's up to the columns
/// near the threshold; the spaces agree up to the precision, the individual functions do not.
enum class DiffusionWaveletConstruction { kQrTree, kSpectral };
/// The names of DiffusionWaveletConstruction, in the order the command line lists them.
inline constexpr std::array<EnumName<DiffusionWaveletConstruction>, 2>
    kDiffusionWaveletConstructionNames = {{
        {DiffusionWaveletConstruction::kQrTree, "qr-tree"},
        {DiffusionWaveletConstruction::kSpectral, "spectral"},
    }};
std::string ToString(DiffusionWaveletConstruction construction);
/// "qr-tree" or "spectral".
DiffusionWaveletConstruction DiffusionWaveletConstructionFromString(std::string_view text);

/// The diffusion wavelet tree of T = D^-1/2 W D^-1/2 (W symmetrised as in LaplacianEigenBasis).
/// With M_1 = T on the delta basis, each level j = 1..J: pivoted modified Gram-Schmidt (two
/// passes, largest remaining residual first, stop below the absolute precision) on M_j's columns
/// gives Q_j (orthonormal, K_{j-1} x K_j); the scaling functions on the states are
/// ExtPhi_j = ExtPhi_{j-1} Q_j; the next operator is M_{j+1} = R_j R_j^T with R_j = Q_j^T M_j,
/// symmetrised, entries below the precision dropped; the wavelets are the same Gram-Schmidt on
/// I - Q_j Q_j^T taking exactly K_{j-1} - K_j vectors, mapped by ExtPhi_{j-1}. The tree stops
/// early when a level keeps at most one function. {Psi_1 .. Psi_J, Phi_J} is an orthonormal basis
/// of R^n. Dense linear algebra: about O(J n^3) time and O(n^2) memory. The spectral
/// construction (DiffusionWaveletConstruction) replaces the QR tree for large graphs.
class DiffusionWaveletBasis final : public StateBasis {
 public:
  /// The rules of levels and precision, read by Options::Validate, the config and the flags.
  static constexpr NumberRule kLevelsRule{1, 64, false, false, true};
  static constexpr NumberRule kPrecisionRule{0.0, 1.0, true, true};

  struct Options {
    /// Number of functions p taken from the dictionary, in [1, n].
    int num_features = 20;
    /// Levels J, 1 to 64 (kLevelsRule; the paper ran the authors' code with 10).
    int levels = 10;
    /// Absolute Gram-Schmidt and sparsification threshold, in (0, 1) (kPrecisionRule; the paper:
    /// 1e-10).
    double precision = 1e-10;
    DiffusionWaveletOrder order = DiffusionWaveletOrder::kGlobalFirst;
    DiffusionWaveletConstruction construction = DiffusionWaveletConstruction::kQrTree;
    /// Spectral construction: the eigenpairs of T by a dense eigensolver up to this many states
    /// (and whenever the selection needs level 1 or more than a third of the spectrum); above
    /// it those of I - T^2 block by block, each block of at most this many states dense, larger
    /// ones by shift-invert Lanczos. Only kGlobalFirst: the fine levels need the whole spectrum.
    int dense_threshold = 200;
    /// Spectral construction: Lanczos reorthogonalisation threads (0: all); the result is the
    /// same for any count.
    int num_threads = 0;
    /// QR tree: keep each level's operator M_j and Q_j (for tests and studies; O(J n^2) memory).
    bool keep_levels = false;
    /// Called after each level is built with the level j, K_j, K_{j-1} and the milliseconds since
    /// the construction started (the command line prints progress from it); empty: not called.
    std::function<void(int level, int kept, int previous, double elapsed_ms)> progress;
    void Validate() const;
  };

  /// One level of the tree. With the spectral construction, `scaling` and `wavelets` hold only
  /// the functions the selection takes (the first columns of the level's pivoted Gram-Schmidt),
  /// and only the levels from first_level() up are built.
  struct Level {
    /// K_j: scaling functions of this level.
    int num_scaling = 0;
    /// K_{j-1} - K_j: wavelets of this level.
    int num_wavelets = 0;
    /// Scaling functions and wavelets on the states (n x K_j and n x (K_{j-1} - K_j)).
    Eigen::MatrixXd scaling;
    Eigen::MatrixXd wavelets;
    /// Only with keep_levels: M_j (K_{j-1} x K_{j-1}) and Q_j (K_{j-1} x K_j).
    Eigen::MatrixXd operator_matrix;
    Eigen::MatrixXd q;
  };

  /// Kind of a dictionary function.
  enum class Kind { kScaling, kWavelet };
  struct FunctionInfo {
    int level;  // 1-based
    Kind kind;
  };

  DiffusionWaveletBasis(const Graph& graph, const Options& options);
  BasisType type() const override { return BasisType::kDiffusionWavelet; }

  /// The built levels, first_level() .. J.
  const std::vector<Level>& levels() const { return levels_; }
  /// The tree level of levels()[0]: 1 for the QR tree, the finest level the selection takes
  /// functions from for the spectral construction.
  int first_level() const { return first_level_; }
  /// K_j of the built levels, first_level() .. J.
  std::vector<int> level_sizes() const;
  /// Size of the dictionary of the built levels: the sum over them of K_{j-1} (K_j scaling
  /// functions and K_{j-1} - K_j wavelets each).
  int dictionary_size() const;
  /// "qr-tree", or for the spectral construction the eigensolver: "dense" or "lanczos".
  const std::string& solver() const { return solver_; }
  /// Level and kind of each selected function, in feature order.
  const std::vector<FunctionInfo>& selected() const { return selected_; }

 private:
  void BuildQrTree(const Graph& graph, const Options& options);
  void BuildSpectral(const Graph& graph, const Options& options);
  void Select(const Options& options);

  std::vector<Level> levels_;
  int first_level_ = 1;
  std::string solver_ = "qr-tree";
  std::vector<FunctionInfo> selected_;
};

}  // namespace ggk
