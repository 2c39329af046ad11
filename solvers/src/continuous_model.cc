#include "ggk/solvers/continuous_model.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "ggk/bases/gaussian_kernel_basis.h"
#include "ggk/bases/peer_basis_spec.h"
#include "ggk/bases/state_box.h"
#include "ggk/core/atomic_file.h"
#include "ggk/core/error.h"
#include "ggk/core/input_file.h"
#include "ggk/core/json_value.h"
#include "ggk/solvers/continuous_lspi.h"

namespace ggk {
namespace {

constexpr std::string_view kFormat = "ggk-continuous-model";
constexpr std::size_t kMaxFileBytes = JsonValue::kMaxBytes;
constexpr int kMaxUnits = 10000000;
// Units, weights and distances: far beyond any real model, small enough that no sum of p
// products overflows to infinity.
constexpr double kMaxMagnitude = 1e100;

// A JSON string literal (names are checked printable ASCII on the way in).
std::string Quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

template <typename Range, typename Format>
std::string JoinList(const Range& items, const Format& format) {
  std::string out = "[";
  bool first = true;
  for (const auto& item : items) {
    if (!first) out += ", ";
    first = false;
    out += format(item);
  }
  return out + "]";
}

std::string Number(double v) { return std::isfinite(v) ? fmt::format("{}", v) : "null"; }

std::vector<std::string> ReadNames(const JsonField& f, std::size_t count) {
  const std::vector<JsonField> items = f.List(1);
  if (count > 0 && items.size() != count)
    f.Fail(fmt::format("has {} names, expected {}", items.size(), count));
  std::vector<std::string> names;
  for (const JsonField& item : items) {
    const std::string& name = item.String(64);
    if (name.empty()) item.Fail("must not be empty");
    for (char c : name) {
      if (c < 0x21 || c > 0x7e || c == '"' || c == '\\' || c == ',')
        item.Fail("must be printable ASCII without spaces, quotes, backslashes or commas");
    }
    names.push_back(name);
  }
  return names;
}

// A list of exactly `count` numbers; null reads as +infinity when `null_is_infinity`.
void ReadNumbers(const JsonField& f, std::size_t count, bool null_is_infinity, double* out) {
  const std::vector<JsonField> items = f.List(0);
  if (items.size() != count)
    f.Fail(fmt::format("has {} numbers, expected {}", items.size(), count));
  for (std::size_t i = 0; i < count; ++i) {
    if (null_is_infinity && items[i].value().kind() == JsonValue::Kind::kNull) {
      out[i] = std::numeric_limits<double>::infinity();
    } else {
      out[i] = items[i].Number(-kMaxMagnitude, kMaxMagnitude);
    }
  }
}

}  // namespace

ContinuousModel::ContinuousModel(std::shared_ptr<const ContinuousBasis> basis,
                                 Eigen::VectorXd weights, std::vector<std::string> action_names,
                                 std::vector<std::string> state_names, std::vector<Arc> edges,
                                 Discretization discretization, double gamma,
                                 Eigen::VectorXd state_scale)
    : basis_(std::move(basis)),
      weights_(std::move(weights)),
      action_names_(std::move(action_names)),
      state_names_(std::move(state_names)),
      edges_(std::move(edges)),
      discretization_(std::move(discretization)),
      gamma_(gamma),
      state_scale_(std::move(state_scale)) {
  GGK_CHECK(basis_ != nullptr);
  if (state_scale_.size() == 0) state_scale_ = Eigen::VectorXd::Ones(basis_->dimension());
  if (state_scale_.size() != basis_->dimension() || !(state_scale_.array() > 0.0).all() ||
      !state_scale_.allFinite()) {
    throw InvalidArgument(fmt::format(
        "ContinuousModel: the state scale needs {} positive finite numbers", basis_->dimension()));
  }
  if (action_names_.empty()) throw InvalidArgument("ContinuousModel: no action");
  if (weights_.size() != static_cast<Eigen::Index>(num_actions()) * basis_->num_features()) {
    throw InvalidArgument(fmt::format("ContinuousModel: {} weights for {} actions x {} features",
                                      weights_.size(), num_actions(), basis_->num_features()));
  }
  if (static_cast<int>(state_names_.size()) != basis_->dimension()) {
    throw InvalidArgument(fmt::format("ContinuousModel: {} state names for dimension {}",
                                      state_names_.size(), basis_->dimension()));
  }
}

Eigen::MatrixXd ContinuousModel::QValues(const ContinuousKernelBasis::PointMatrix& states,
                                         int num_threads) const {
  const auto q = [&](const ContinuousBasis::PointMatrix& x) {
    if (basis_->is_sparse()) {
      return ContinuousLspi::QValues(basis_->SparseFeatures(x, num_threads), weights_,
                                     num_actions());
    }
    return ContinuousLspi::QValues(basis_->Features(x, num_threads), weights_, num_actions());
  };
  if ((state_scale_.array() == 1.0).all()) return q(states);
  return q(states.array().rowwise() / state_scale_.transpose().array());
}

void ContinuousModel::WriteFile(const std::string& path) const {
  const ContinuousKernelBasis* kernels = kernel_basis();
  const StateBox* box = basis_->scaling_box();
  if (kernels == nullptr && box == nullptr) {
    throw InvalidArgument(fmt::format(
        "a model of the basis '{}' has no file form: only ggk, ogk, fourier, tiles, poly and "
        "rbf-grid models can be written",
        Printable(basis_->name())));
  }
  const int m = num_actions();
  const int p = basis_->num_features();
  WriteFileAtomically(path, [&](std::ostream& out) {
    const auto names = [](const std::vector<std::string>& list) {
      return JoinList(list, [](const std::string& s) { return Quoted(s); });
    };
    const auto weights = [&] {
      out << "  \"weights\": [";
      for (int a = 0; a < m; ++a) {
        std::vector<double> block(static_cast<std::size_t>(p));
        for (int j = 0; j < p; ++j) block[static_cast<std::size_t>(j)] = weights_[a + j * m];
        out << (a > 0 ? ",\n    " : "\n    ") << JoinList(block, Number);
      }
      out << "\n  ],\n";
    };
    out << "{\n  \"format\": \"" << kFormat << "\",\n  \"version\": 1,\n";
    out << fmt::format("  \"dimension\": {},\n", basis_->dimension());
    out << "  \"state_names\": " << names(state_names_) << ",\n";
    out << "  \"actions\": " << names(action_names_) << ",\n";
    if (kernels == nullptr) {
      const auto list = [](const Eigen::VectorXd& v) {
        return JoinList(std::vector<double>(v.data(), v.data() + v.size()), Number);
      };
      out << fmt::format("  \"basis\": \"{}\",\n  \"spec\": \"{}\",\n", basis_->name(),
                         basis_->Describe());
      out << "  \"low\": " << list(box->low) << ",\n  \"high\": " << list(box->high) << ",\n";
      out << "  \"extension\": \"copy\",\n";
    } else {
      const ContinuousKernelBasis& b = *kernels;
      const auto k = static_cast<int>(b.units().rows());
      const Discretization& z = discretization_;
      out << fmt::format(
          "  \"discretization\": {{\"method\": \"{}\", \"rows\": {}, \"columns\": {}, "
          "\"quantization_error\": {}, \"topographic_error\": {}}},\n",
          EnumToString(kDiscretizationMethodNames, z.method), z.rows, z.columns,
          Number(z.quantization_error), Number(z.topographic_error));
      out << "  \"units\": [";
      for (int u = 0; u < k; ++u) {
        out << (u > 0 ? ",\n    " : "\n    ");
        std::vector<double> row(b.units().row(u).data(), b.units().row(u).data() + b.dimension());
        out << JoinList(row, Number);
      }
      out << "\n  ],\n  \"edges\": [";
      for (std::size_t e = 0; e < edges_.size(); ++e) {
        out << (e > 0 ? ", " : "")
            << fmt::format("[{}, {}, {}]", edges_[e].tail, edges_[e].head,
                           Number(edges_[e].weight));
      }
      out << "],\n";
      out << fmt::format("  \"basis\": \"{}\",\n  \"extension\": \"copy\",\n  \"sigma\": {},\n",
                         ToString(b.type()), Number(b.sigma()));
      out << "  \"centers\": " << JoinList(b.centers(), [](int c) { return std::to_string(c); })
          << ",\n";
    }
    weights();
    if (kernels != nullptr && kernels->type() == BasisType::kGeodesicGaussian) {
      const ContinuousKernelBasis& b = *kernels;
      const auto k = static_cast<int>(b.units().rows());
      out << "  \"distances\": [";
      for (int j = 0; j < p; ++j) {
        std::vector<double> column(b.center_distances().col(j).data(),
                                   b.center_distances().col(j).data() + k);
        out << (j > 0 ? ",\n    " : "\n    ") << JoinList(column, Number);
      }
      out << "\n  ],\n";
    }
    out << fmt::format("  \"gamma\": {}", Number(gamma_));
    if (!(state_scale_.array() == 1.0).all()) {
      std::vector<double> scale(state_scale_.data(), state_scale_.data() + state_scale_.size());
      out << ",\n  \"state_scale\": " << JoinList(scale, Number);
    }
    out << "\n}\n";
  });
}

ContinuousModel ContinuousModel::FromFile(const std::string& path) {
  if (CheckInputFile(path, "model file") > kMaxFileBytes) {
    throw ParseError(
        path, 0, 0,
        fmt::format("is larger than the {} bytes a model file may have", kMaxFileBytes));
  }
  const JsonValue root = JsonValue::ParseFile(path);
  const JsonField f(root, path, "");
  f.RequireKeys({"format", "version", "dimension", "state_names", "actions", "discretization",
                 "units", "edges", "basis", "spec", "low", "high", "extension", "sigma", "centers",
                 "weights", "distances", "gamma", "state_scale"});
  const JsonField format = f.Required("format");
  if (format.String() != kFormat)
    format.Fail(fmt::format("= '{}' must be '{}'", Printable(format.String()), kFormat));
  f.Required("version").Integer(1, 1);
  const int d = static_cast<int>(f.Required("dimension").Integer(1, 1024));
  std::vector<std::string> state_names = ReadNames(f.Required("state_names"), d);
  std::vector<std::string> actions = ReadNames(f.Required("actions"), 0);
  if (actions.size() > 1024) f.Required("actions").Fail("has more than 1024 actions");
  const int m = static_cast<int>(actions.size());

  const JsonField basis_field = f.Required("basis");
  const std::string& basis_name = basis_field.String();
  const bool kernels = basis_name == "ggk" || basis_name == "ogk";
  if (!kernels && basis_name != "fourier" && basis_name != "tiles" && basis_name != "poly" &&
      basis_name != "rbf-grid") {
    basis_field.Fail(fmt::format("= '{}' must be ggk, ogk, fourier, tiles, poly or rbf-grid",
                                 Printable(basis_name)));
  }
  const BasisType type = BasisTypeFromString(basis_name);
  const JsonField extension = f.Required("extension");
  if (extension.String() != "copy")
    extension.Fail(fmt::format("= '{}': continuous models use the copy extension",
                               Printable(extension.String())));
  std::shared_ptr<const ContinuousBasis> basis;
  Discretization z;
  std::vector<Arc> edges;
  if (!kernels) {
    for (const char* key : {"discretization", "units", "edges", "sigma", "centers", "distances"}) {
      if (const std::optional<JsonField> extra = f.Get(key))
        extra->Fail(fmt::format("is only for ggk and ogk models, not {}", basis_name));
    }
    const JsonField spec_field = f.Required("spec");
    StateBox box;
    box.low.resize(d);
    box.high.resize(d);
    ReadNumbers(f.Required("low"), static_cast<std::size_t>(d), false, box.low.data());
    ReadNumbers(f.Required("high"), static_cast<std::size_t>(d), false, box.high.data());
    try {
      const PeerBasisSpec spec = PeerBasisSpec::Parse(spec_field.String(1 << 20));
      if (spec.type != type) spec_field.Fail(fmt::format("is not a {} basis", basis_name));
      basis = spec.Create(box);
    } catch (const InvalidArgument& e) {
      spec_field.Fail(e.what());
    }
  } else {
    for (const char* key : {"spec", "low", "high"}) {
      if (const std::optional<JsonField> extra = f.Get(key))
        extra->Fail(fmt::format("is only for peer-basis models, not {}", basis_name));
    }
    const JsonField zf = f.Required("discretization");
    zf.RequireKeys({"method", "rows", "columns", "quantization_error", "topographic_error"});
    z.method = EnumFromString(kDiscretizationMethodNames, zf.Required("method").String(),
                              "discretization method");
    z.rows = static_cast<int>(zf.Required("rows").Integer(1, kMaxUnits));
    z.columns = static_cast<int>(zf.Required("columns").Integer(1, kMaxUnits));
    z.quantization_error = zf.Required("quantization_error").Number(0.0, 1e300);
    const JsonField topographic = zf.Required("topographic_error");
    z.topographic_error = topographic.value().kind() == JsonValue::Kind::kNull
                              ? std::numeric_limits<double>::quiet_NaN()
                              : topographic.Number(0.0, 1.0);

    const JsonField units_field = f.Required("units");
    const std::vector<JsonField> unit_rows = units_field.List(1);
    const auto k = static_cast<int>(unit_rows.size());
    if (static_cast<std::int64_t>(z.rows) * z.columns != k) {
      zf.Fail(fmt::format("rows x columns = {} x {} does not match the {} units", z.rows, z.columns,
                          k));
    }
    ContinuousKernelBasis::PointMatrix units(k, d);
    for (int u = 0; u < k; ++u)
      ReadNumbers(unit_rows[u], static_cast<std::size_t>(d), false, units.row(u).data());

    for (const JsonField& e : f.Required("edges").List(0)) {
      const std::vector<JsonField> triple = e.List(3);
      if (triple.size() != 3) e.Fail("must be an edge [i, j, w]");
      Arc arc;
      arc.tail = static_cast<NodeId>(triple[0].Integer(0, k - 1));
      arc.head = static_cast<NodeId>(triple[1].Integer(0, k - 1));
      arc.weight = triple[2].Number(0.0, kMaxMagnitude);
      edges.push_back(arc);
    }

    const JsonField sigma_field = f.Required("sigma");
    const double sigma = sigma_field.Number(kMinKernelWidth, kMaxKernelWidth);
    std::vector<int> centers;
    for (const JsonField& c : f.Required("centers").List(1))
      centers.push_back(static_cast<int>(c.Integer(0, k - 1)));
    const auto p = static_cast<int>(centers.size());
    Eigen::MatrixXd distances;
    const std::optional<JsonField> distances_field = f.Get("distances");
    if (type == BasisType::kGeodesicGaussian) {
      if (!distances_field) f.Required("distances");
      const std::vector<JsonField> columns = distances_field->List(1);
      if (static_cast<int>(columns.size()) != p)
        distances_field->Fail(
            fmt::format("has {} lists, expected one per center ({})", columns.size(), p));
      distances.resize(k, p);
      for (int j = 0; j < p; ++j) {
        ReadNumbers(columns[j], static_cast<std::size_t>(k), true, distances.col(j).data());
        for (int u = 0; u < k; ++u) {
          if (distances(u, j) < 0.0)
            columns[j].Fail(fmt::format("distance {} is negative", distances(u, j)));
        }
      }
    } else if (distances_field) {
      distances_field->Fail("is only for ggk models");
    }
    basis = std::make_shared<const ContinuousKernelBasis>(
        type, std::move(units), std::move(centers), std::move(distances), sigma);
  }
  const int p = basis->num_features();
  const JsonField weights_field = f.Required("weights");
  const std::vector<JsonField> blocks = weights_field.List(1);
  if (static_cast<int>(blocks.size()) != m)
    weights_field.Fail(
        fmt::format("has {} blocks, expected one per action ({})", blocks.size(), m));
  Eigen::VectorXd weights(static_cast<Eigen::Index>(m) * p);
  std::vector<double> block(static_cast<std::size_t>(p));
  for (int a = 0; a < m; ++a) {
    ReadNumbers(blocks[a], static_cast<std::size_t>(p), false, block.data());
    for (int j = 0; j < p; ++j) weights[a + j * m] = block[static_cast<std::size_t>(j)];
  }

  const double gamma = f.Required("gamma").Number(0.0, 1.0, true);
  Eigen::VectorXd state_scale = Eigen::VectorXd::Ones(d);
  if (const std::optional<JsonField> scale = f.Get("state_scale")) {
    ReadNumbers(*scale, static_cast<std::size_t>(d), false, state_scale.data());
    for (int i = 0; i < d; ++i) {
      if (!(state_scale[i] > 0.0))
        scale->Fail(fmt::format("component {} is {}: a scale must be positive", i, state_scale[i]));
    }
  }
  return {std::move(basis),
          std::move(weights),
          std::move(actions),
          std::move(state_names),
          std::move(edges),
          std::move(z),
          gamma,
          std::move(state_scale)};
}

void WriteGreedyTable(std::ostream& out, const std::vector<std::string>& action_names,
                      const Eigen::MatrixXd& q) {
  GGK_CHECK(static_cast<Eigen::Index>(action_names.size()) == q.cols());
  const std::vector<ActionId> actions = ContinuousLspi::Greedy(q);
  out << "row,action";
  for (const std::string& name : action_names) out << ",q_" << name;
  out << '\n';
  fmt::memory_buffer buffer;
  for (Eigen::Index i = 0; i < q.rows(); ++i) {
    buffer.clear();
    auto it = std::back_inserter(buffer);
    fmt::format_to(it, "{},{}", i, action_names[static_cast<std::size_t>(actions[i])]);
    for (Eigen::Index a = 0; a < q.cols(); ++a) fmt::format_to(it, ",{}", q(i, a));
    buffer.push_back('\n');
    out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  }
}

}  // namespace ggk
