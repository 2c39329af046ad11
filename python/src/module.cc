// The _ggk extension module: ggk's C++ library for Python (the package ggk wraps it;
// docs/python.md).

#include "bindings.h"

PYBIND11_MODULE(_ggk, m) {
  m.doc() =
      "ggk's C++ library: domains, exact solutions, samples, graphs, shortest paths, bases, LSPI, "
      "width tuning, experiments and the continuous pipeline. Import the package `ggk`, which "
      "wraps this module.";
  ggk::python::BindErrors(m);
  ggk::python::BindDomains(m);
  ggk::python::BindGraphs(m);
  ggk::python::BindBases(m);
  ggk::python::BindLearning(m);
  ggk::python::BindContinuousBases(m);
  ggk::python::BindContinuous(m);
  ggk::python::BindEnvironments(m);
}
