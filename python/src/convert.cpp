#include "convert.h"

#include "wrenchcert/error.h"
#include "wrenchcert/report.h"


namespace wrenchcert::python {

using namespace pybind11::literals;

py::object to_py_int(const Integer& z) {
  if (z.fits_slong_p()) return py::reinterpret_steal<py::object>(PyLong_FromLong(z.get_si()));
  const std::size_t bytes = (mpz_sizeinbase(z.get_mpz_t(), 2) + 7) / 8;
  std::string buf(bytes, '\0');
  std::size_t written = 0;
  mpz_export(buf.data(), &written, 1, 1, 1, 0, z.get_mpz_t());  // magnitude, big-endian
  py::object magnitude = py::module_::import("builtins").attr("int").attr("from_bytes")(py::bytes(buf.data(), written), "big");
  return sgn(z) < 0 ? py::reinterpret_steal<py::object>(PyNumber_Negative(magnitude.ptr())) : magnitude;
}

Integer to_integer(py::handle h) {
  py::object i = py::reinterpret_steal<py::object>(PyNumber_Index(h.ptr()));
  if (!i) throw py::error_already_set();
  int overflow = 0;
  const long v = PyLong_AsLongAndOverflow(i.ptr(), &overflow);
  if (!overflow) {
    if (v == -1 && PyErr_Occurred()) throw py::error_already_set();
    return Integer(v);
  }
  const bool negative = overflow < 0;
  py::object magnitude = negative ? py::reinterpret_steal<py::object>(PyNumber_Negative(i.ptr())) : i;
  const std::size_t bits = magnitude.attr("bit_length")().cast<std::size_t>();
  py::bytes b = magnitude.attr("to_bytes")((bits + 7) / 8, "big");
  const std::string s = b;
  Integer z;
  mpz_import(z.get_mpz_t(), s.size(), 1, 1, 1, 0, s.data());
  return negative ? Integer(-z) : z;
}

py::object to_fraction(const Rational& q, py::handle fraction) {
  return fraction(to_py_int(q.get_num()), to_py_int(q.get_den()));
}

py::object to_fraction(const Rational& q) { return to_fraction(q, py::module_::import("fractions").attr("Fraction")); }

Rational to_rational(py::handle h) {
  if (PyBool_Check(h.ptr())) throw py::type_error("expected an exact number (int or fractions.Fraction), got a bool");
  if (PyLong_Check(h.ptr())) return Rational(to_integer(h));
  if (PyFloat_Check(h.ptr()) || !py::hasattr(h, "numerator") || !py::hasattr(h, "denominator"))
    throw py::type_error("expected an exact number (int or fractions.Fraction), got " +
                         std::string(py::str(py::type::handle_of(h).attr("__name__"))));
  Rational q(to_integer(h.attr("numerator")), to_integer(h.attr("denominator")));
  if (q.get_den() == 0) throw py::value_error("a zero denominator");
  q.canonicalize();
  return q;
}

py::list fraction_list(const RVec& v) {
  py::object fraction = py::module_::import("fractions").attr("Fraction");
  py::list out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = to_fraction(v[i], fraction);
  return out;
}

py::array fraction_array(const std::vector<const RVec*>& rows, std::size_t n) {
  py::object fraction = py::module_::import("fractions").attr("Fraction");
  py::list nested(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    py::list row(n);
    for (std::size_t c = 0; c < n; ++c) row[c] = to_fraction((*rows[r])[c], fraction);
    nested[r] = row;
  }
  py::object np = py::module_::import("numpy");
  py::object shape = py::make_tuple(rows.size(), n);
  // Fill an object array of the right shape (np.array would turn ragged or
  // empty input into another shape).
  py::array out = np.attr("empty")(shape, "dtype"_a = "object");
  for (std::size_t r = 0; r < rows.size(); ++r) out.attr("__setitem__")(r, nested[r]);
  return out;
}

py::array fraction_vector(const RVec& v) {
  py::object fraction = py::module_::import("fractions").attr("Fraction");
  py::array out = py::module_::import("numpy").attr("empty")(v.size(), "dtype"_a = "object");
  for (std::size_t i = 0; i < v.size(); ++i) out.attr("__setitem__")(i, to_fraction(v[i], fraction));
  return out;
}

py::array_t<double> float_array(const std::vector<const RVec*>& rows, std::size_t n) {
  py::array_t<double> out({rows.size(), n});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < n; ++c) a(static_cast<py::ssize_t>(r), static_cast<py::ssize_t>(c)) = to_double((*rows[r])[c]);
  return out;
}

py::array_t<double> float_vector(const RVec& v) {
  py::array_t<double> out(v.size());
  auto a = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < v.size(); ++i) a(static_cast<py::ssize_t>(i)) = to_double(v[i]);
  return out;
}

py::object to_exact_real(const SignedMeasure& m, const char* name) {
  py::object cls = py::module_::import("wrenchcert._exact").attr("ExactReal");
  py::object fraction = py::module_::import("fractions").attr("Fraction");
  py::object squared = m.squared ? to_fraction(*m.squared, fraction) : py::none();
  return cls.attr("_from_measure")(m.sign, m.infinite, squared, measure_note(m.basis), name);
}

namespace {

// Raise wrenchcert._errors.<kind>(*args) as the current Python error.
void raise(const char* kind, py::tuple args) {
  py::object cls = py::module_::import("wrenchcert._errors").attr(kind);
  py::object instance = cls(*args);
  PyErr_SetObject(cls.ptr(), instance.ptr());
}

}  // namespace

void register_error_translator() {
  py::register_exception_translator([](std::exception_ptr p) {
    if (!p) return;
    try {
      std::rethrow_exception(p);
    } catch (const InputError& e) {
      // message: e.what(), the text the CLI prints after "wrenchcert: error: ".
      raise("InputError", py::make_tuple(std::string(e.what()), e.file(), e.json_path(), e.expected()));
    } catch (const UsageError& e) {
      raise("UsageError", py::make_tuple(std::string(e.what()), e.subject()));
    } catch (const OutputError& e) {
      raise("OutputError", py::make_tuple(std::string(e.what()), e.path(), e.reason()));
    } catch (const InternalError& e) {
      raise("InternalError", py::make_tuple(std::string(e.what()), e.where()));
    }
    // Anything else (std::bad_alloc -> MemoryError, other std::exceptions ->
    // RuntimeError) is left to pybind11's own translators.
  });
}

}  // namespace wrenchcert::python
