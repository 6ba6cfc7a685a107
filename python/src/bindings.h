// The objects the binding files share (python/src/*.cpp).
#pragma once

#include "wrenchcert/analyze.h"
#include "wrenchcert/model.h"

#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>

namespace wrenchcert::python {

namespace py = pybind11;

/// wrenchcert.Case: a parsed, validated, immutable model.
struct PyCase {
  std::shared_ptr<const Model> model;
};

/// wrenchcert.Analysis: the model, its analysis and (if asked for) its
/// certificate text; Python views of it are built on first use.
struct PyAnalysis {
  std::shared_ptr<const Model> model;
  std::shared_ptr<const Analysis> result;
  std::optional<std::string> certificate;
  py::object polyhedron_cache;
  py::object polyhedron();
};

/// analyze() with the GIL released (and make_certificate when asked).
std::shared_ptr<PyAnalysis> analyze_case(const PyCase& c, bool certificate, const std::string& hull,
                                         const InputLimits& limits, bool quality);

/// check, crosscheck, fixtures (tools.cpp).
void bind_tools(py::module_& m);

}  // namespace wrenchcert::python
