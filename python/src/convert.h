// Conversions between wrenchcert's exact values and Python objects, and the
// mapping of wrenchcert's errors to Python exceptions (docs/python.md).
//
// Integers cross as their bytes (int.from_bytes / int.to_bytes), never as
// decimal text and never through a double: Python 3.11 refuses to convert
// integers of more than 4300 digits to and from text by default, and
// certificates may hold longer ones.
#pragma once

#include "wrenchcert/linalg.h"
#include "wrenchcert/rational.h"
#include "wrenchcert/stability.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

namespace wrenchcert::python {

namespace py = pybind11;

/// An exact integer as a Python int.
py::object to_py_int(const Integer& z);
/// A Python int (or anything with __index__) as an exact integer; TypeError otherwise.
Integer to_integer(py::handle h);

/// A rational as fractions.Fraction (`fraction` is the Fraction class, looked up once per call site).
py::object to_fraction(const Rational& q, py::handle fraction);
py::object to_fraction(const Rational& q);
/// A Python int or fractions.Fraction (anything with numerator/denominator
/// that are ints) as a Rational; TypeError for anything else (floats included:
/// the float rule is applied in Python, wrenchcert/_build.py).
Rational to_rational(py::handle h);

/// An exact vector as a list of Fractions.
py::list fraction_list(const RVec& v);
/// Rows of equal length as a numpy object array of Fractions (shape rows x n).
py::array fraction_array(const std::vector<const RVec*>& rows, std::size_t n);
/// A vector as a 1-D numpy object array of Fractions.
py::array fraction_vector(const RVec& v);
/// The same rows as float64 (each entry the double nearest to it), shape rows x n.
py::array_t<double> float_array(const std::vector<const RVec*>& rows, std::size_t n);
/// A vector as a 1-D float64 array.
py::array_t<double> float_vector(const RVec& v);

/// A SignedMeasure as wrenchcert.ExactReal (python/wrenchcert/_exact.py).
py::object to_exact_real(const SignedMeasure& m, const char* name);

/// Install the translator of wrenchcert's C++ errors (wrenchcert/error.h)
/// into the Python exceptions of wrenchcert/_errors.py.
void register_error_translator();

}  // namespace wrenchcert::python
