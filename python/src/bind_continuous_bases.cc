// Bases of continuous states from Python: the peer families (Fourier, tile coding, polynomial,
// RBF grid) by their spec, a user's own basis as a Python callable, and LSPI with any of them.

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <cmath>
#include <string>

#include "bindings.h"
#include "ggk/bases/continuous_kernel_basis.h"
#include "ggk/bases/peer_basis_spec.h"
#include "ggk/core/error.h"
#include "ggk/solvers/continuous_lspi.h"
#include "ggk/validation/continuous_trial.h"
#include "ggk/validation/experiment_config.h"
#include "ggk/validation/trial_table.h"

namespace ggk::python {
namespace {

using PointMatrix = ContinuousBasis::PointMatrix;
using RealArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

PointMatrix StatesOf(const RealArray& a, int dimension) {
  if (a.ndim() == 1 && a.shape(0) == dimension)
    return Eigen::Map<const PointMatrix>(a.data(), 1, dimension);
  if (a.ndim() != 2 || a.shape(1) != dimension) {
    throw InvalidArgument(
        fmt::format("states must be a t x {} array (one state per row)", dimension));
  }
  return Eigen::Map<const PointMatrix>(a.data(), a.shape(0), a.shape(1));
}

Eigen::VectorXd VectorOf(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// A user's basis written in Python: `features(states)` returns a t x p array or a scipy.sparse
// matrix. Every evaluation takes the GIL, so it runs on one thread whatever num_threads says.
class CallableBasis final : public ContinuousBasis {
 public:
  CallableBasis(py::object function, int dimension, int num_features, bool sparse, std::string name)
      : function_(std::move(function)),
        dimension_(dimension),
        num_features_(num_features),
        sparse_(sparse),
        name_(std::move(name)) {
    if (dimension < 1 || num_features < 1)
      throw InvalidArgument("a basis needs a dimension and a number of features of at least 1");
  }
  ~CallableBasis() override {
    py::gil_scoped_acquire gil;
    function_ = py::object();
  }
  std::string name() const override { return name_; }
  int dimension() const override { return dimension_; }
  int num_features() const override { return num_features_; }
  bool is_sparse() const override { return sparse_; }
  std::string Describe() const override { return name_; }

  Eigen::MatrixXd Features(const PointMatrix& states, int /*num_threads*/) const override {
    CheckStates(states, name_.c_str());
    py::gil_scoped_acquire gil;
    return Dense(Call(states), states.rows());
  }

  SparseBasisValues SparseFeatures(const PointMatrix& states, int num_threads) const override {
    if (!sparse_) return ContinuousBasis::SparseFeatures(states, num_threads);
    CheckStates(states, name_.c_str());
    py::gil_scoped_acquire gil;
    py::object out = Call(states);
    if (!py::hasattr(out, "tocsr")) return Dense(out, states.rows()).sparseView(0.0, 0.0);
    py::object csr = out.attr("tocsr")();
    csr.attr("sort_indices")();
    const py::tuple shape = csr.attr("shape");
    Check(shape[0].cast<py::ssize_t>(), shape[1].cast<py::ssize_t>(), states.rows());
    const auto indptr = py::array_t<std::int64_t, py::array::forcecast>(csr.attr("indptr"));
    const auto indices = py::array_t<std::int64_t, py::array::forcecast>(csr.attr("indices"));
    const auto data = py::array_t<double, py::array::forcecast>(csr.attr("data"));
    SparseBasisValues f(states.rows(), num_features_);
    f.reserve(static_cast<Eigen::Index>(data.size()));
    for (Eigen::Index i = 0; i < states.rows(); ++i) {
      f.startVec(i);
      for (std::int64_t e = indptr.at(i); e < indptr.at(i + 1); ++e) {
        if (!std::isfinite(data.at(e)))
          throw NumericalError(fmt::format("basis {}: a feature is not finite", name_));
        f.insertBack(i, static_cast<Eigen::Index>(indices.at(e))) = data.at(e);
      }
    }
    f.finalize();
    return f;
  }

 private:
  // A dense t x p matrix from what the function returned (an array, or anything with toarray).
  Eigen::MatrixXd Dense(py::object out, Eigen::Index t) const {
    if (py::hasattr(out, "toarray")) out = out.attr("toarray")();
    const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>(out);
    Check(array.ndim() == 2 ? array.shape(0) : -1, array.ndim() == 2 ? array.shape(1) : -1, t);
    Eigen::MatrixXd f =
        Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            array.data(), array.shape(0), array.shape(1));
    if (!f.allFinite())
      throw NumericalError(fmt::format("basis {}: a feature is not finite", name_));
    return f;
  }
  py::object Call(const PointMatrix& states) const {
    py::array_t<double> x({states.rows(), states.cols()});
    std::copy(states.data(), states.data() + states.size(), x.mutable_data());
    return function_(x);
  }
  void Check(py::ssize_t rows, py::ssize_t cols, Eigen::Index t) const {
    if (rows != t || cols != num_features_) {
      throw InvalidArgument(fmt::format(
          "basis {}: features(states) returned a {} x {} matrix for {} states, expected {} x {}",
          name_, rows, cols, t, t, num_features_));
    }
  }

  py::object function_;
  int dimension_;
  int num_features_;
  bool sparse_;
  std::string name_;
};

}  // namespace

void BindContinuousBases(py::module_& m) {
  py::class_<ContinuousBasis, std::shared_ptr<ContinuousBasis>>(
      m, "ContinuousBasis",
      "p functions of a continuous state: the kernels on units (ggk, ogk), a peer family "
      "(fourier, tiles, poly, rbf-grid) or a user's own.")
      .def_property_readonly("name", &ContinuousBasis::name, "The family's name.")
      .def_property_readonly("spec", &ContinuousBasis::Describe,
                             "The family with every parameter ('fourier:order=3,coupling=full').")
      .def_property_readonly("dimension", &ContinuousBasis::dimension, "d.")
      .def_property_readonly("num_features", &ContinuousBasis::num_features, "p.")
      .def_property_readonly("is_sparse", &ContinuousBasis::is_sparse,
                             "Whether LSPI takes the sparse path with it (tile coding).")
      .def(
          "_dense",
          [](const ContinuousBasis& b, const RealArray& states, int threads) {
            const PointMatrix x = StatesOf(states, b.dimension());
            py::gil_scoped_release release;
            return b.Features(x, threads);
          },
          py::arg("states"), py::arg("threads") = 1)
      .def(
          "_csr",
          [](const ContinuousBasis& b, const RealArray& states, int threads) {
            const PointMatrix x = StatesOf(states, b.dimension());
            SparseBasisValues f;
            {
              py::gil_scoped_release release;
              f = b.SparseFeatures(x, threads);
            }
            f.makeCompressed();
            const auto nnz = static_cast<std::size_t>(f.nonZeros());
            std::vector<double> data(f.valuePtr(), f.valuePtr() + nnz);
            std::vector<std::int32_t> indices(f.innerIndexPtr(), f.innerIndexPtr() + nnz);
            std::vector<std::int32_t> indptr(f.outerIndexPtr(), f.outerIndexPtr() + f.rows() + 1);
            return py::make_tuple(ToNumpy(std::move(data)), ToNumpy(std::move(indices)),
                                  ToNumpy(std::move(indptr)), py::make_tuple(f.rows(), f.cols()));
          },
          py::arg("states"), py::arg("threads") = 1);

  m.def(
      "_peer_basis",
      [](const std::string& spec, const std::vector<double>& low,
         const std::vector<double>& high) -> std::shared_ptr<ContinuousBasis> {
        StateBox box{VectorOf(low), VectorOf(high)};
        return std::shared_ptr<ContinuousBasis>(PeerBasisSpec::Parse(spec).Create(box));
      },
      py::arg("spec"), py::arg("low"), py::arg("high"));

  m.def(
      "_run_basis_trials",
      [](const std::string& config_path, const std::string& name, py::object factory, bool quick,
         double ridge, int max_iterations) {
        const ExperimentConfig config = ExperimentConfig::FromFile(config_path);
        Lspi::Options lspi;
        lspi.max_iterations = max_iterations;
        lspi.lstd.ridge = ridge;
        lspi.Validate();
        const auto make = [&factory](const ContinuousSampleSet& samples) {
          py::gil_scoped_acquire gil;
          return factory(samples).cast<std::shared_ptr<ContinuousBasis>>();
        };
        std::vector<TrialRecord> rows;
        {
          py::gil_scoped_release release;
          rows = RunBasisTrials(config, name, make, quick, lspi);
        }
        std::string csv = TrialHeader() + "\n";
        for (const TrialRecord& r : rows) csv += FormatTrialRecord(r);
        return csv;
      },
      py::arg("config"), py::arg("name"), py::arg("factory"), py::arg("quick"), py::arg("ridge"),
      py::arg("max_iterations"));

  m.def(
      "_callable_basis",
      [](py::object function, int dimension, int num_features, bool sparse,
         const std::string& name) -> std::shared_ptr<ContinuousBasis> {
        return std::make_shared<CallableBasis>(std::move(function), dimension, num_features, sparse,
                                               name);
      },
      py::arg("function"), py::arg("dimension"), py::arg("num_features"), py::arg("sparse"),
      py::arg("name"));
}

}  // namespace ggk::python
