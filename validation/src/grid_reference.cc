#include "ggk/validation/grid_reference.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <utility>

#include "ggk/core/atomic_file.h"
#include "ggk/core/csv_reader.h"
#include "ggk/core/error.h"
#include "ggk/core/input_file.h"
#include "ggk/core/parallel_for.h"
#include "ggk/core/stopwatch.h"

namespace ggk {
namespace {

constexpr int kMaxDimension = 6;
constexpr int kMaxNodesPerComponent = 65535;
constexpr std::string_view kMagic = "ggk-grid-reference";
constexpr int kFormatVersion = 1;

// The grid's geometry: node coordinates and the cell a state falls in.
struct Grid {
  std::vector<int> n;
  std::vector<std::size_t> stride;
  Eigen::VectorXd lower, spacing;
  std::vector<bool> periodic;
  std::size_t nodes = 1;

  Grid(const std::vector<int>& resolution, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
       const std::vector<bool>& wraps)
      : n(resolution), lower(lo), spacing(lo.size()), periodic(wraps) {
    for (std::size_t k = 0; k < n.size(); ++k) {
      stride.push_back(nodes);
      nodes *= static_cast<std::size_t>(n[k]);
      const double cells = periodic[k] ? n[k] : n[k] - 1;
      spacing[static_cast<Eigen::Index>(k)] =
          (hi[static_cast<Eigen::Index>(k)] - lo[static_cast<Eigen::Index>(k)]) / cells;
    }
  }
  int dimension() const { return static_cast<int>(n.size()); }

  Eigen::VectorXd Node(std::size_t index) const {
    Eigen::VectorXd x(dimension());
    for (int k = 0; k < dimension(); ++k) {
      const auto i = static_cast<double>((index / stride[k]) % static_cast<std::size_t>(n[k]));
      x[k] = lower[k] + spacing[k] * i;
    }
    return x;
  }

  // The lower corner's per-component indices and the fractions towards the upper corner.
  void Locate(const Eigen::VectorXd& s, int* index, float* fraction) const {
    for (int k = 0; k < dimension(); ++k) {
      double t = (s[k] - lower[k]) / spacing[k];
      if (periodic[k]) {
        t = std::fmod(t, static_cast<double>(n[k]));
        if (t < 0.0) t += n[k];
        int i = static_cast<int>(std::floor(t));
        if (i >= n[k]) i = n[k] - 1;
        index[k] = i;
        fraction[k] = static_cast<float>(std::clamp(t - i, 0.0, 1.0));
      } else {
        t = std::clamp(t, 0.0, static_cast<double>(n[k] - 1));
        const int i = std::min(static_cast<int>(std::floor(t)), n[k] - 2);
        index[k] = i;
        fraction[k] = static_cast<float>(t - i);
      }
    }
  }

  // Multilinear interpolation of `values` at the cell (index, fraction).
  template <typename Fraction>
  double Interpolate(const Eigen::VectorXd& values, const int* index,
                     const Fraction* fraction) const {
    const int d = dimension();
    double sum = 0.0;
    for (int corner = 0; corner < (1 << d); ++corner) {
      double w = 1.0;
      std::size_t flat = 0;
      for (int k = 0; k < d; ++k) {
        const bool up = (corner >> k) & 1;
        w *= up ? static_cast<double>(fraction[k]) : 1.0 - static_cast<double>(fraction[k]);
        int i = index[k] + (up ? 1 : 0);
        if (i >= n[k]) i = periodic[k] ? 0 : n[k] - 1;
        flat += static_cast<std::size_t>(i) * stride[k];
      }
      if (w != 0.0) sum += w * values[static_cast<Eigen::Index>(flat)];
    }
    return sum;
  }
};

std::vector<bool> PeriodicOf(const StateSpaceDomain& domain) {
  std::vector<bool> out;
  for (int k = 0; k < domain.dimension(); ++k) out.push_back(domain.periodic(k));
  return out;
}

void CheckResolution(const StateSpaceDomain& domain, const std::vector<int>& resolution) {
  if (static_cast<int>(resolution.size()) != domain.dimension()) {
    throw InvalidArgument(fmt::format("{} has {} state components; the resolution gives {}",
                                      domain.name(), domain.dimension(), resolution.size()));
  }
  if (domain.dimension() > kMaxDimension) {
    throw InvalidArgument(
        fmt::format("a grid reference takes at most {} state components", kMaxDimension));
  }
  for (int r : resolution) {
    if (r < 2 || r > kMaxNodesPerComponent) {
      throw InvalidArgument(fmt::format(
          "a resolution of {} nodes must be from 2 to {} per component", r, kMaxNodesPerComponent));
    }
  }
}

}  // namespace

MemoryEstimate GridReference::Memory(const StateSpaceDomain& domain,
                                     const std::vector<int>& resolution) {
  CheckResolution(domain, resolution);
  double nodes = 1.0;
  for (int r : resolution) nodes *= r;
  // The outcomes of one step from the box's centre: the quadrature's size, the same everywhere.
  const Eigen::VectorXd centre = (domain.lower() + domain.upper()) / 2.0;
  double outcomes = 0.0;
  for (ActionId a = 0; a < domain.num_actions(); ++a) {
    outcomes += static_cast<double>(domain.Outcomes(centre, a).size());
  }
  const double d = domain.dimension();
  MemoryEstimate m;
  m.Add("grid values", 2.0 * nodes, sizeof(double));
  m.Add("expected rewards", nodes * domain.num_actions(), sizeof(double) + sizeof(std::size_t));
  // Twice: the chunks' arrays are joined into one before they are freed.
  m.Add("outcome cells", 2.0 * nodes * outcomes,
        d * (sizeof(int) + sizeof(float)) + sizeof(double));
  return m;
}

GridReference GridReference::Compute(const StateSpaceDomain& domain, const Options& options) {
  const Stopwatch watch;
  CheckResolution(domain, options.resolution);
  if (!(options.gamma >= 0.0 && options.gamma < 1.0))
    throw InvalidArgument(fmt::format("gamma = {} must be in [0, 1)", options.gamma));
  if (!(options.tolerance > 0.0 && std::isfinite(options.tolerance)))
    throw InvalidArgument(fmt::format("tolerance = {} must be positive", options.tolerance));
  if (options.max_sweeps < 1)
    throw InvalidArgument(fmt::format("max_sweeps = {} must be at least 1", options.max_sweeps));
  Memory(domain, options.resolution).Check(fmt::format("a grid reference of {}", domain.name()));

  GridReference ref;
  ref.domain_name_ = domain.name();
  ref.settings_ = domain.settings();
  ref.resolution_ = options.resolution;
  ref.lower_ = domain.lower();
  ref.upper_ = domain.upper();
  ref.periodic_ = PeriodicOf(domain);
  ref.gamma_ = options.gamma;
  const Grid grid(ref.resolution_, ref.lower_, ref.upper_, ref.periodic_);
  const int d = grid.dimension();
  const int m = domain.num_actions();
  const std::size_t nodes = grid.nodes;

  // The model on the grid: per (node, action) its expected reward and its non-terminal
  // outcomes' cells (flat arrays, outcomes [offset[pair], offset[pair + 1])); terminal outcomes
  // contribute their reward only. Disallowed pairs get -inf. Each chunk of nodes fills its own
  // arrays, joined in node order, so the model does not depend on the thread count.
  const std::size_t pairs = nodes * static_cast<std::size_t>(m);
  ref.terminal_.assign(nodes, 0);
  std::vector<double> reward(pairs, 0.0);
  std::vector<std::size_t> offset(pairs + 1, 0);
  struct Chunk {
    std::vector<int> index;
    std::vector<float> fraction;
    std::vector<double> weight;
  };
  std::vector<std::pair<std::size_t, Chunk>> chunks;
  std::mutex chunks_mutex;
  ParallelFor(nodes, options.num_threads, [&](std::size_t first, std::size_t end) {
    Chunk chunk;
    std::vector<int> cell(static_cast<std::size_t>(d));
    std::vector<float> frac(static_cast<std::size_t>(d));
    for (std::size_t node = first; node < end; ++node) {
      const Eigen::VectorXd x = grid.Node(node);
      ref.terminal_[node] = domain.IsTerminal(x) ? 1 : 0;
      for (ActionId a = 0; a < m; ++a) {
        const std::size_t pair = node * static_cast<std::size_t>(m) + static_cast<std::size_t>(a);
        if (ref.terminal_[node]) continue;
        if (!domain.IsAllowed(x, a)) {
          reward[pair] = -std::numeric_limits<double>::infinity();
          continue;
        }
        double r = 0.0;
        for (const WeightedTransition& o : domain.Outcomes(x, a)) {
          r += o.weight * o.transition.reward;
          if (o.transition.terminal) continue;
          grid.Locate(o.transition.next, cell.data(), frac.data());
          chunk.index.insert(chunk.index.end(), cell.begin(), cell.end());
          chunk.fraction.insert(chunk.fraction.end(), frac.begin(), frac.end());
          chunk.weight.push_back(o.weight);
          ++offset[pair + 1];
        }
        reward[pair] = r;
      }
    }
    const std::lock_guard<std::mutex> lock(chunks_mutex);
    chunks.emplace_back(first, std::move(chunk));
  });
  std::sort(chunks.begin(), chunks.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  for (std::size_t pair = 0; pair < pairs; ++pair) offset[pair + 1] += offset[pair];
  std::vector<int> index;
  std::vector<float> fraction;
  std::vector<double> weight;
  index.reserve(offset[pairs] * static_cast<std::size_t>(d));
  fraction.reserve(offset[pairs] * static_cast<std::size_t>(d));
  weight.reserve(offset[pairs]);
  for (auto& [first, chunk] : chunks) {
    index.insert(index.end(), chunk.index.begin(), chunk.index.end());
    fraction.insert(fraction.end(), chunk.fraction.begin(), chunk.fraction.end());
    weight.insert(weight.end(), chunk.weight.begin(), chunk.weight.end());
    chunk = Chunk();
  }

  Eigen::VectorXd values = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(nodes));
  Eigen::VectorXd next = values;
  const double gamma = options.gamma;
  for (ref.sweeps_ = 0; ref.sweeps_ < options.max_sweeps;) {
    ParallelFor(nodes, options.num_threads, [&](std::size_t first, std::size_t end) {
      for (std::size_t node = first; node < end; ++node) {
        if (ref.terminal_[node]) {
          next[static_cast<Eigen::Index>(node)] = 0.0;
          continue;
        }
        double best = -std::numeric_limits<double>::infinity();
        for (int a = 0; a < m; ++a) {
          const std::size_t pair = node * static_cast<std::size_t>(m) + static_cast<std::size_t>(a);
          if (reward[pair] == -std::numeric_limits<double>::infinity()) continue;
          double q = reward[pair];
          for (std::size_t o = offset[pair]; o < offset[pair + 1]; ++o) {
            q += gamma * weight[o] *
                 grid.Interpolate(values, &index[o * static_cast<std::size_t>(d)],
                                  &fraction[o * static_cast<std::size_t>(d)]);
          }
          best = std::max(best, q);
        }
        // A node without an allowed action is worth 0, like a terminal state.
        next[static_cast<Eigen::Index>(node)] = std::isfinite(best) ? best : 0.0;
      }
    });
    ++ref.sweeps_;
    ref.residual_ = (next - values).cwiseAbs().maxCoeff();
    values.swap(next);
    if (!std::isfinite(ref.residual_)) {
      throw NumericalError(fmt::format("value iteration on {} diverged after {} sweeps",
                                       domain.name(), ref.sweeps_));
    }
    if (ref.residual_ <= options.tolerance) {
      ref.converged_ = true;
      break;
    }
  }
  ref.values_ = std::move(values);
  ref.compute_ms_ = watch.ElapsedMs();
  return ref;
}

double GridReference::Value(const Eigen::VectorXd& s) const {
  const Grid grid(resolution_, lower_, upper_, periodic_);
  const int d = grid.dimension();
  if (s.size() != d) {
    throw InvalidArgument(
        fmt::format("a state of {} components for a reference of {}", s.size(), d));
  }
  int index[kMaxDimension];
  float fraction[kMaxDimension];
  grid.Locate(s, index, fraction);
  return grid.Interpolate(values_, index, fraction);
}

Eigen::VectorXd GridReference::NodeState(Eigen::Index index) const {
  GGK_CHECK(index >= 0 && index < values_.size());
  return Grid(resolution_, lower_, upper_, periodic_).Node(static_cast<std::size_t>(index));
}

Eigen::VectorXd GridReference::QValues(const StateSpaceDomain& domain,
                                       const Eigen::VectorXd& s) const {
  Eigen::VectorXd q(domain.num_actions());
  for (ActionId a = 0; a < domain.num_actions(); ++a) {
    if (!domain.IsAllowed(s, a)) {
      q[a] = -std::numeric_limits<double>::infinity();
      continue;
    }
    double sum = 0.0;
    for (const WeightedTransition& o : domain.Outcomes(s, a)) {
      sum += o.weight * (o.transition.reward +
                         (o.transition.terminal ? 0.0 : gamma_ * Value(o.transition.next)));
    }
    q[a] = sum;
  }
  return q;
}

ActionId GridReference::GreedyAction(const StateSpaceDomain& domain,
                                     const Eigen::VectorXd& s) const {
  const Eigen::VectorXd q = QValues(domain, s);
  Eigen::Index best = 0;
  q.maxCoeff(&best);
  return static_cast<ActionId>(best);
}

void GridReference::WriteFile(const std::string& path) const {
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << fmt::format("{},{}\n", kMagic, kFormatVersion);
    out << fmt::format("domain,{}\n", domain_name_);
    out << fmt::format("settings,{}\n", settings_);
    out << fmt::format("gamma,{}\n", gamma_);
    out << fmt::format("resolution,{}\n", fmt::join(resolution_, ","));
    out << fmt::format("lower,{}\n", fmt::join(lower_, ","));
    out << fmt::format("upper,{}\n", fmt::join(upper_, ","));
    out << fmt::format("sweeps,{}\n", sweeps_);
    out << fmt::format("residual,{}\n", residual_);
    out << fmt::format("converged,{}\n", converged_ ? 1 : 0);
    out << fmt::format("values,{}\n", values_.size());
    for (double v : values_) out << fmt::format("{}\n", v);
  });
}

GridReference GridReference::ReadFile(const std::string& path, const StateSpaceDomain& domain) {
  CheckInputFile(path, "grid reference");
  CsvReader csv(path);
  const auto row = [&](std::string_view key, int fields) {
    if (!csv.NextRow())
      throw ParseError(path, csv.line() + 1, 1, fmt::format("the line '{},...' is missing", key));
    if (csv.field(0) != key) {
      csv.Fail(0, fmt::format("expected '{}' here, not '{}'", key, Printable(csv.field(0))));
    }
    if (fields > 0 && csv.num_fields() != fields + 1) {
      csv.Fail(0, fmt::format("'{}' takes {} value(s), this line has {}", key, fields,
                              csv.num_fields() - 1));
    }
  };
  const auto text_matches = [&](std::string_view key, const std::string& expected) {
    row(key, 0);
    // The text is everything after "key,", commas included (pinball's settings hold some).
    std::string value;
    for (int i = 1; i < csv.num_fields(); ++i) {
      if (i > 1) value += ',';
      value += std::string(csv.field(i));
    }
    if (value != expected) {
      csv.Fail(1, fmt::format("this reference was computed for {} '{}', not '{}' (compute one "
                              "with ggk reference)",
                              key, Printable(value, 200), Printable(expected, 200)));
    }
  };
  row(kMagic, 1);
  if (csv.Int(1, "format version") != kFormatVersion)
    csv.Fail(1, fmt::format("format version must be {}", kFormatVersion));
  GridReference ref;
  ref.domain_name_ = domain.name();
  ref.settings_ = domain.settings();
  text_matches("domain", ref.domain_name_);
  text_matches("settings", ref.settings_);
  row("gamma", 1);
  ref.gamma_ = csv.Double(1, "gamma");
  if (!(ref.gamma_ >= 0.0 && ref.gamma_ < 1.0)) csv.Fail(1, "gamma must be in [0, 1)");
  const int d = domain.dimension();
  row("resolution", d);
  for (int k = 0; k < d; ++k) {
    const std::int64_t r = csv.Int(k + 1, "resolution");
    if (r < 2 || r > kMaxNodesPerComponent)
      csv.Fail(k + 1, fmt::format("a resolution must be from 2 to {}", kMaxNodesPerComponent));
    ref.resolution_.push_back(static_cast<int>(r));
  }
  ref.lower_ = domain.lower();
  ref.upper_ = domain.upper();
  for (const auto& [key, box] :
       {std::pair{"lower", &ref.lower_}, std::pair{"upper", &ref.upper_}}) {
    row(key, d);
    for (int k = 0; k < d; ++k) {
      if (csv.Double(k + 1, key) != (*box)[k]) {
        csv.Fail(k + 1, fmt::format("the domain's box has {} here: the file was written for "
                                    "another box",
                                    (*box)[k]));
      }
    }
  }
  ref.periodic_ = PeriodicOf(domain);
  row("sweeps", 1);
  const std::int64_t sweeps = csv.Int(1, "sweeps");
  if (sweeps < 0 || sweeps > std::numeric_limits<int>::max()) csv.Fail(1, "sweeps out of range");
  ref.sweeps_ = static_cast<int>(sweeps);
  row("residual", 1);
  ref.residual_ = csv.Double(1, "residual");
  if (ref.residual_ < 0.0) csv.Fail(1, "the residual must be non-negative");
  row("converged", 1);
  const std::int64_t converged = csv.Int(1, "converged");
  if (converged != 0 && converged != 1) csv.Fail(1, "converged must be 0 or 1");
  ref.converged_ = converged == 1;
  row("values", 1);
  const Grid grid(ref.resolution_, ref.lower_, ref.upper_, ref.periodic_);
  if (csv.Int(1, "values") != static_cast<std::int64_t>(grid.nodes)) {
    csv.Fail(1, fmt::format("a grid of this resolution has {} nodes", grid.nodes));
  }
  Memory(domain, ref.resolution_).Check(fmt::format("reading {}", path));
  ref.values_.resize(static_cast<Eigen::Index>(grid.nodes));
  ref.terminal_.assign(grid.nodes, 0);
  for (std::size_t node = 0; node < grid.nodes; ++node) {
    if (!csv.NextRow()) {
      throw ParseError(path, csv.line() + 1, 1,
                       fmt::format("the file ends after {} of {} values", node, grid.nodes));
    }
    if (csv.num_fields() != 1) csv.Fail(1, "a value line holds one number");
    ref.values_[static_cast<Eigen::Index>(node)] = csv.Double(0, "value");
    ref.terminal_[node] = domain.IsTerminal(grid.Node(node)) ? 1 : 0;
  }
  if (csv.NextRow()) csv.Fail(0, fmt::format("more than the {} values announced", grid.nodes));
  return ref;
}

RefinementError CompareReferences(const GridReference& a, const GridReference& b,
                                  const std::vector<Eigen::VectorXd>& states) {
  RefinementError e;
  if (states.empty()) return e;
  double sum = 0.0;
  for (const Eigen::VectorXd& s : states) {
    const double diff = std::abs(a.Value(s) - b.Value(s));
    e.max_abs = std::max(e.max_abs, diff);
    sum += diff * diff;
  }
  e.rms = std::sqrt(sum / static_cast<double>(states.size()));
  return e;
}

}  // namespace ggk
