#include "ggk/bases/diffusion_wavelet_basis.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <vector>

#include "ggk/core/error.h"
#include "ggk/core/memory_budget.h"
#include "ggk/core/stopwatch.h"
#include "graph_operators.h"

namespace ggk {
namespace {

// Pivoted modified Gram-Schmidt on the columns of `a`: repeatedly take the column with the
// largest remaining residual norm, re-orthogonalise it against the vectors chosen so far (the
// second pass), normalise it, and remove its direction from every remaining column. Stops after
// `max_vectors`, or when the largest residual norm is below `threshold`. Norms are recomputed, not
// downdated: downdating squares would cancel catastrophically near a 1e-10 threshold.
Eigen::MatrixXd PivotedGramSchmidt(Eigen::MatrixXd a, double threshold, Eigen::Index max_vectors) {
  const Eigen::Index rows = a.rows();
  Eigen::MatrixXd q(rows, std::min(max_vectors, a.cols()));
  Eigen::Index chosen = 0;
  while (chosen < q.cols()) {
    Eigen::Index pivot = 0;
    const double largest = std::sqrt(a.colwise().squaredNorm().maxCoeff(&pivot));
    if (!(largest >= threshold) || largest == 0.0) break;
    Eigen::VectorXd v = a.col(pivot);
    if (chosen > 0) v -= q.leftCols(chosen) * (q.leftCols(chosen).transpose() * v);
    const double norm = v.norm();
    if (norm == 0.0) break;
    v /= norm;
    q.col(chosen++) = v;
    a.noalias() -= v * (v.transpose() * a);
    a.col(pivot).setZero();
  }
  return q.leftCols(chosen);
}

void DropSmall(Eigen::MatrixXd& m, double precision) {
  m = 0.5 * (m + m.transpose()).eval();
  m = (m.array().abs() < precision).select(0.0, m);
}

// t_j = 2^(j-1), the diffusion time of level j's operator (t_0 = 0: the delta functions).
double DiffusionTime(int level) { return level == 0 ? 0.0 : std::ldexp(1.0, level - 1); }

// Coefficients on V's columns of the projection of T^t onto span(V), for eigenvectors V of T
// with |lambda| = `magnitude` (|T|^t for odd t): the rows of V^T scaled by |lambda_i|^t; column s
// is the diffused delta at state s.
Eigen::MatrixXd DiffusedDeltas(const Eigen::MatrixXd& v, const Eigen::VectorXd& magnitude,
                               double t) {
  Eigen::MatrixXd g = v.transpose();
  for (Eigen::Index i = 0; i < g.rows(); ++i)
    g.row(i) *= t == 0.0 ? 1.0 : std::pow(magnitude[i], t);
  return g;
}

// The diagonal blocks of the symmetric `m`: the connected components of its off-diagonal
// pattern, each ascending. I - T^2 has two per component of a bipartite graph (the colour
// classes), so its eigenpairs come from problems of half the size without the repeated
// eigenvalues that the classes share.
std::vector<std::vector<Eigen::Index>> DiagonalBlocks(const Eigen::SparseMatrix<double>& m) {
  const Eigen::Index n = m.rows();
  std::vector<int> block(static_cast<std::size_t>(n), -1);
  std::vector<std::vector<Eigen::Index>> blocks;
  std::vector<Eigen::Index> stack;
  for (Eigen::Index root = 0; root < n; ++root) {
    if (block[static_cast<std::size_t>(root)] >= 0) continue;
    const int id = static_cast<int>(blocks.size());
    blocks.emplace_back();
    block[static_cast<std::size_t>(root)] = id;
    stack.assign(1, root);
    while (!stack.empty()) {
      const Eigen::Index v = stack.back();
      stack.pop_back();
      blocks.back().push_back(v);
      for (Eigen::SparseMatrix<double>::InnerIterator it(m, v); it; ++it) {
        if (it.value() == 0.0 || block[static_cast<std::size_t>(it.row())] >= 0) continue;
        block[static_cast<std::size_t>(it.row())] = id;
        stack.push_back(it.row());
      }
    }
    std::sort(blocks.back().begin(), blocks.back().end());
  }
  return blocks;
}

// The `count` eigenpairs of the symmetric positive semi-definite `l2` below `theta`, ascending,
// block by block (DiagonalBlocks): each block's own inertia count, then a dense eigensolver for
// blocks of at most `dense_threshold` nodes or that need more than a third of their spectrum,
// else shift-invert Lanczos (internal::SmallestEigenpairs). True when a block ran Lanczos.
bool LowestEigenpairsByBlock(const Eigen::SparseMatrix<double>& l2, double theta, int count,
                             int dense_threshold, int num_threads, Eigen::VectorXd* mu,
                             Eigen::MatrixXd* u) {
  bool lanczos = false;
  const Eigen::Index n = l2.rows();
  struct Pair {
    double value;
    int block;
    Eigen::Index column;
  };
  std::vector<Pair> pairs;
  const std::vector<std::vector<Eigen::Index>> blocks = DiagonalBlocks(l2);
  std::vector<Eigen::VectorXd> block_values(blocks.size());
  std::vector<Eigen::MatrixXd> block_vectors(blocks.size());
  std::vector<Eigen::Index> local(static_cast<std::size_t>(n));
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const std::vector<Eigen::Index>& nodes = blocks[b];
    const auto size = static_cast<Eigen::Index>(nodes.size());
    for (Eigen::Index i = 0; i < size; ++i) local[static_cast<std::size_t>(nodes[i])] = i;
    std::vector<Eigen::Triplet<double>> entries;
    for (const Eigen::Index v : nodes) {
      for (Eigen::SparseMatrix<double>::InnerIterator it(l2, v); it; ++it) {
        entries.emplace_back(local[static_cast<std::size_t>(it.row())],
                             local[static_cast<std::size_t>(v)], it.value());
      }
    }
    Eigen::SparseMatrix<double> sub(size, size);
    sub.setFromTriplets(entries.begin(), entries.end());
    int wanted = 0;
    if (size <= std::max(dense_threshold, 2)) {
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver{Eigen::MatrixXd(sub)};
      wanted = static_cast<int>((solver.eigenvalues().array() < theta).count());
      block_values[b] = solver.eigenvalues().head(wanted);
      block_vectors[b] = solver.eigenvectors().leftCols(wanted);
    } else {
      wanted = internal::EigenvaluesBelow(sub, theta);
      if (wanted < 0) {
        throw NumericalError(fmt::format(
            "DiffusionWaveletBasis: the inertia count of a {}-node block of I - T^2 below {} "
            "failed; use the qr-tree construction",
            size, theta));
      }
      if (wanted == 0) continue;
      if (3 * static_cast<Eigen::Index>(wanted) > size) {
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver{Eigen::MatrixXd(sub)};
        block_values[b] = solver.eigenvalues().head(wanted);
        block_vectors[b] = solver.eigenvectors().leftCols(wanted);
      } else {
        lanczos = true;
        std::string message;
        if (!internal::SmallestEigenpairs(sub, wanted, -1e-3, 1e-12, 2000, num_threads, false,
                                          &block_values[b], &block_vectors[b], &message)) {
          throw NumericalError("DiffusionWaveletBasis (spectral): " + message);
        }
      }
    }
    for (Eigen::Index c = 0; c < wanted; ++c)
      pairs.push_back({block_values[b][c], static_cast<int>(b), c});
  }
  if (static_cast<int>(pairs.size()) != count) {
    throw NumericalError(fmt::format(
        "DiffusionWaveletBasis: the blocks of I - T^2 hold {} eigenvalues below {}, the whole "
        "matrix's inertia {}; use the qr-tree construction",
        pairs.size(), theta, count));
  }
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const Pair& a, const Pair& b) { return a.value < b.value; });
  mu->resize(count);
  *u = Eigen::MatrixXd::Zero(n, count);
  for (int j = 0; j < count; ++j) {
    const Pair& pair = pairs[static_cast<std::size_t>(j)];
    (*mu)[j] = pair.value;
    const std::vector<Eigen::Index>& nodes = blocks[static_cast<std::size_t>(pair.block)];
    for (std::size_t i = 0; i < nodes.size(); ++i)
      (*u)(nodes[i], j) = block_vectors[static_cast<std::size_t>(pair.block)](
          static_cast<Eigen::Index>(i), pair.column);
  }
  return lanczos;
}

}  // namespace

std::string ToString(DiffusionWaveletOrder order) {
  return EnumToString(kDiffusionWaveletOrderNames, order);
}

DiffusionWaveletOrder DiffusionWaveletOrderFromString(std::string_view text) {
  return EnumFromString(kDiffusionWaveletOrderNames, text, "diffusion wavelet order");
}

void DiffusionWaveletBasis::Options::Validate() const {
  if (num_features < 1)
    throw InvalidArgument(
        fmt::format("DiffusionWaveletBasis: num_features = {} must be >= 1", num_features));
  kLevelsRule.Check(levels, "DiffusionWaveletBasis: levels");
  kPrecisionRule.Check(precision, "DiffusionWaveletBasis: precision");
}

std::string ToString(DiffusionWaveletConstruction construction) {
  return EnumToString(kDiffusionWaveletConstructionNames, construction);
}

DiffusionWaveletConstruction DiffusionWaveletConstructionFromString(std::string_view text) {
  return EnumFromString(kDiffusionWaveletConstructionNames, text, "diffusion wavelet construction");
}

DiffusionWaveletBasis::DiffusionWaveletBasis(const Graph& graph, const Options& options) {
  options.Validate();
  const auto n = static_cast<Eigen::Index>(graph.num_nodes());
  if (options.num_features > n) {
    throw InvalidArgument(fmt::format(
        "DiffusionWaveletBasis: p = {} functions exceed the {} states", options.num_features, n));
  }
  if (options.construction == DiffusionWaveletConstruction::kSpectral) {
    BuildSpectral(graph, options);
  } else {
    BuildQrTree(graph, options);
  }
  Select(options);
}

void DiffusionWaveletBasis::BuildQrTree(const Graph& graph, const Options& options) {
  const auto n = static_cast<Eigen::Index>(graph.num_nodes());
  const Stopwatch started;
  // M, ExtPhi, Q, R, the next M and a level's functions: about six dense n x n matrices.
  CheckMemory(fmt::format("the diffusion-wavelet QR tree of the {}-state graph", n),
              6ULL * static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(n) * 8ULL);
  Eigen::MatrixXd m = Eigen::MatrixXd(internal::NormalizedAdjacency(graph));
  Eigen::MatrixXd ext_phi = Eigen::MatrixXd::Identity(n, n);
  for (int j = 1; j <= options.levels && m.cols() > 1; ++j) {
    const Eigen::Index previous = m.cols();
    const Eigen::MatrixXd q = PivotedGramSchmidt(m, options.precision, previous);
    Level level;
    level.num_scaling = static_cast<int>(q.cols());
    level.num_wavelets = static_cast<int>(previous - q.cols());
    level.scaling = ext_phi * q;
    if (level.num_wavelets > 0) {
      const Eigen::MatrixXd complement =
          Eigen::MatrixXd::Identity(previous, previous) - q * q.transpose();
      const Eigen::MatrixXd w = PivotedGramSchmidt(complement, 0.0, level.num_wavelets);
      if (w.cols() != level.num_wavelets) {
        throw NumericalError(fmt::format("DiffusionWaveletBasis: level {} found {} of {} wavelets",
                                         j, w.cols(), level.num_wavelets));
      }
      level.wavelets = ext_phi * w;
    } else {
      level.wavelets.resize(n, 0);
    }
    Eigen::MatrixXd next = Eigen::MatrixXd::Zero(q.cols(), q.cols());
    if (q.cols() > 0) {
      const Eigen::MatrixXd r = q.transpose() * m;
      next.noalias() = r * r.transpose();
      DropSmall(next, options.precision);
    }
    if (options.keep_levels) {
      level.operator_matrix = m;
      level.q = q;
    }
    ext_phi = level.scaling;
    m = std::move(next);
    if (options.progress)
      options.progress(j, level.num_scaling, static_cast<int>(previous), started.ElapsedMs());
    levels_.push_back(std::move(level));
  }
  if (levels_.empty()) {
    // A one-node graph: the single delta function is the coarsest scaling function.
    Level level;
    level.num_scaling = static_cast<int>(n);
    level.scaling = ext_phi;
    level.wavelets.resize(n, 0);
    levels_.push_back(std::move(level));
  }
}

void DiffusionWaveletBasis::BuildSpectral(const Graph& graph, const Options& options) {
  if (options.order != DiffusionWaveletOrder::kGlobalFirst) {
    throw InvalidArgument(
        "DiffusionWaveletBasis: the spectral construction builds the coarse levels only, so it "
        "takes the order global-first (local-first needs the qr-tree construction)");
  }
  const auto n = static_cast<Eigen::Index>(graph.num_nodes());
  const Stopwatch started;
  const int p = options.num_features;
  const Eigen::SparseMatrix<double> t = internal::NormalizedAdjacency(graph);
  Eigen::SparseMatrix<double> identity(n, n);
  identity.setIdentity();
  const Eigen::SparseMatrix<double> l2 = (identity - t * t).pruned();
  bool dense = n <= options.dense_threshold;

  // |lambda| (descending) and the eigenvectors U of T found so far: all of them on the dense
  // path, the leading ones of I - T^2 (mu = 1 - lambda^2 ascending) on the sparse path.
  Eigen::VectorXd magnitude;
  Eigen::MatrixXd u;
  const auto dense_spectrum = [&] {
    CheckMemory(fmt::format("the dense eigensolver of the {}-state diffusion operator", n),
                4ULL * static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(n) * 8ULL);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver{Eigen::MatrixXd(t)};
    if (solver.info() != Eigen::Success)
      throw NumericalError("DiffusionWaveletBasis: the dense eigensolver of T failed");
    std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), Eigen::Index{0});
    const Eigen::VectorXd abs = solver.eigenvalues().cwiseAbs();
    std::stable_sort(order.begin(), order.end(),
                     [&](Eigen::Index a, Eigen::Index b) { return abs[a] > abs[b]; });
    magnitude.resize(n);
    u.resize(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      magnitude[i] = abs[order[static_cast<std::size_t>(i)]];
      u.col(i) = solver.eigenvectors().col(order[static_cast<std::size_t>(i)]);
    }
    solver_ = "dense";
  };
  if (dense) dense_spectrum();
  // K_j = #{|lambda|^(t_j) >= precision}: counted in the spectrum on the dense path; on the
  // sparse one by Sylvester's inertia of I - T^2 below 1 - precision^(2 / t_j), j >= 2.
  std::map<int, int> counts{{0, static_cast<int>(n)}};
  const auto inertia = [&](const Eigen::SparseMatrix<double>& matrix, double x, int level) {
    // An eigenvalue at x makes the pivots unreliable: move x by 1e-9 of it either way.
    for (const double y : {x, x - 1e-9 * std::abs(x), x + 1e-9 * std::abs(x)}) {
      const int below = internal::EigenvaluesBelow(matrix, y);
      if (below >= 0) return below;
    }
    throw NumericalError(fmt::format(
        "DiffusionWaveletBasis: the inertia count below {} at level {} failed; use the qr-tree "
        "construction",
        x, level));
  };
  const auto count = [&](int level) {
    if (auto it = counts.find(level); it != counts.end()) return it->second;
    const double log_precision = std::log(options.precision);
    int kept = 0;
    if (!dense && level == 1) {
      // Level 1's criterion |lambda| >= precision is lost in mu = 1 - lambda^2, and an LDL^T
      // of the indefinite T -+ precision I without pivoting is not to be trusted: the whole
      // spectrum (the selection then needs nearly all of it anyway).
      dense_spectrum();
      dense = true;
    }
    if (dense) {
      kept = static_cast<int>(
          (DiffusionTime(level) * magnitude.array().log() >= log_precision).count());
    } else {
      kept = inertia(l2, -std::expm1(2.0 * log_precision / DiffusionTime(level)), level);
    }
    counts.emplace(level, kept);
    return kept;
  };

  // The tree's top level J: as the QR tree, level j exists when level j - 1 kept more than one
  // function, and K_j does not grow with j.
  int top = options.levels;
  if (top > 1 && count(top - 1) <= 1) {
    top = 1;
    while (count(top) > 1) ++top;
  }
  // The levels the selection reaches: the top level's scaling functions, then wavelets of the
  // levels top, top - 1, ... until p functions are taken.
  std::map<int, int> take_wavelets;
  const int take_scaling = std::min(count(top), p);
  int remaining = p - take_scaling;
  int first = top;
  for (int j = top; j >= 1 && remaining > 0; --j) {
    const int taken = std::min(count(j - 1) - count(j), remaining);
    take_wavelets[j] = taken;
    remaining -= taken;
    first = j;
  }
  GGK_CHECK(remaining == 0);
  // The eigenspace V_{first - 1} (V_top when no wavelet is taken) holds every selected function.
  const int needed_level = take_wavelets.empty() ? top : first - 1;
  const int needed = count(needed_level);
  if (!dense) {
    if (needed_level == 0 || 3 * static_cast<Eigen::Index>(needed) > n) {
      dense_spectrum();
    } else {
      const double theta =
          -std::expm1(2.0 * std::log(options.precision) / DiffusionTime(needed_level));
      // U and the Lanczos vectors (about 2.5 per wanted pair).
      CheckMemory(fmt::format("{} eigenvectors of the {}-state diffusion operator", needed, n),
                  4ULL * static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(needed) * 8ULL);
      Eigen::VectorXd mu;
      const bool lanczos = LowestEigenpairsByBlock(l2, theta, needed, options.dense_threshold,
                                                   options.num_threads, &mu, &u);
      magnitude = (1.0 - mu.array()).max(0.0).sqrt().matrix();
      solver_ = lanczos ? "lanczos" : "dense";
    }
  }

  first_level_ = first;
  for (int j = first; j <= top; ++j) {
    Level level;
    level.num_scaling = count(j);
    level.num_wavelets = count(j - 1) - count(j);
    level.scaling.resize(n, 0);
    level.wavelets.resize(n, 0);
    if (j == top) {
      // Localised scaling functions: pivoted Gram-Schmidt on the diffused deltas in V_top.
      const Eigen::MatrixXd v = u.leftCols(level.num_scaling);
      const Eigen::MatrixXd q =
          PivotedGramSchmidt(DiffusedDeltas(v, magnitude.head(level.num_scaling), DiffusionTime(j)),
                             0.0, take_scaling);
      if (q.cols() != take_scaling) {
        throw NumericalError(
            fmt::format("DiffusionWaveletBasis: level {} found {} of {} scaling "
                        "functions",
                        j, q.cols(), take_scaling));
      }
      level.scaling = v * q;
    }
    if (const auto it = take_wavelets.find(j); it != take_wavelets.end() && it->second > 0) {
      // Wavelets: the same Gram-Schmidt on level j - 1's diffused deltas projected onto the
      // eigenvalue band V_{j-1} minus V_j.
      const Eigen::MatrixXd band = u.middleCols(level.num_scaling, level.num_wavelets);
      const Eigen::MatrixXd w = PivotedGramSchmidt(
          DiffusedDeltas(band, magnitude.segment(level.num_scaling, level.num_wavelets),
                         DiffusionTime(j - 1)),
          0.0, it->second);
      if (w.cols() != it->second) {
        throw NumericalError(fmt::format("DiffusionWaveletBasis: level {} found {} of {} wavelets",
                                         j, w.cols(), it->second));
      }
      level.wavelets = band * w;
    }
    if (options.progress) options.progress(j, count(j), count(j - 1), started.ElapsedMs());
    levels_.push_back(std::move(level));
  }
}

void DiffusionWaveletBasis::Select(const Options& options) {
  const auto n = static_cast<Eigen::Index>(levels_.front().scaling.rows());
  // Select p functions in the requested order.
  const int p = options.num_features;
  values_.resize(n, p);
  int filled = 0;
  const auto take = [&](const Eigen::MatrixXd& functions, int level, Kind kind) {
    for (Eigen::Index c = 0; c < functions.cols() && filled < p; ++c) {
      values_.col(filled++) = functions.col(c);
      selected_.push_back({level, kind});
    }
  };
  const int top = first_level_ + static_cast<int>(levels_.size()) - 1;
  const auto at = [&](int j) -> const Level& { return levels_[j - first_level_]; };
  if (options.order == DiffusionWaveletOrder::kGlobalFirst) {
    take(levels_.back().scaling, top, Kind::kScaling);
    for (int j = top; j >= first_level_; --j) take(at(j).wavelets, j, Kind::kWavelet);
  } else {
    for (int j = first_level_; j <= top; ++j) take(at(j).wavelets, j, Kind::kWavelet);
    take(levels_.back().scaling, top, Kind::kScaling);
  }
  GGK_CHECK(filled == p);
}

std::vector<int> DiffusionWaveletBasis::level_sizes() const {
  std::vector<int> sizes;
  for (const Level& level : levels_) sizes.push_back(level.num_scaling);
  return sizes;
}

int DiffusionWaveletBasis::dictionary_size() const {
  int total = 0;
  for (const Level& level : levels_) total += level.num_scaling + level.num_wavelets;
  return total;
}

}  // namespace ggk
