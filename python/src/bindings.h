#pragma once
// Shared declarations of the _ggk extension module: one Bind function per area, and the helpers
// that hand C++ buffers to numpy without copies.

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <utility>
#include <vector>

#include "ggk/core/error.h"

namespace ggk::python {

namespace py = pybind11;

void BindErrors(py::module_& m);
void BindDomains(py::module_& m);
void BindGraphs(py::module_& m);
void BindBases(py::module_& m);
void BindLearning(py::module_& m);
void BindContinuousBases(py::module_& m);
void BindContinuous(py::module_& m);
void BindEnvironments(py::module_& m);

// The discount factor every learning call takes: gamma in [0, 1).
inline void CheckGamma(double gamma) {
  if (!(gamma >= 0.0 && gamma < 1.0))
    throw InvalidArgument(fmt::format("gamma = {} must be in [0, 1)", gamma));
}

// A numpy array over `values` (row-major `shape`), which it takes over: the capsule owns the
// vector, so the array stays valid after every C++ object is gone, and nothing is copied.
template <typename T>
py::array_t<T> ToNumpy(std::vector<T>&& values, std::vector<py::ssize_t> shape) {
  auto* owned = new std::vector<T>(std::move(values));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(std::move(shape), owned->data(), owner);
}

template <typename T>
py::array_t<T> ToNumpy(std::vector<T>&& values) {
  const auto n = static_cast<py::ssize_t>(values.size());
  return ToNumpy(std::move(values), {n});
}

}  // namespace ggk::python
