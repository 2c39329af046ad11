#include "ggk/bases/diffusion_wavelet_basis.h"

#include <fmt/format.h>

#include <cmath>

#include "ggk/core/error.h"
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
  if (levels < 1)
    throw InvalidArgument(fmt::format("DiffusionWaveletBasis: levels = {} must be >= 1", levels));
  if (!(precision > 0.0) || !std::isfinite(precision)) {
    throw InvalidArgument(
        fmt::format("DiffusionWaveletBasis: precision = {} must be finite and > 0", precision));
  }
}

DiffusionWaveletBasis::DiffusionWaveletBasis(const Graph& graph, const Options& options) {
  options.Validate();
  const auto n = static_cast<Eigen::Index>(graph.num_nodes());
  if (options.num_features > n) {
    throw InvalidArgument(fmt::format(
        "DiffusionWaveletBasis: p = {} functions exceed the {} states", options.num_features, n));
  }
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
  const int top = static_cast<int>(levels_.size());
  if (options.order == DiffusionWaveletOrder::kGlobalFirst) {
    take(levels_.back().scaling, top, Kind::kScaling);
    for (int j = top; j >= 1; --j) take(levels_[j - 1].wavelets, j, Kind::kWavelet);
  } else {
    for (int j = 1; j <= top; ++j) take(levels_[j - 1].wavelets, j, Kind::kWavelet);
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
