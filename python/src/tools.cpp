// Bindings of the checker and the tools layer: certificates, crosscheck,
// fixtures.  The GIL is released around each of them (module.cpp says how).
#include "bindings.h"
#include "convert.h"

#include "wrenchcert/certificate_check.h"
#include "wrenchcert/crosscheck.h"
#include "wrenchcert/exact_json.h"
#include "wrenchcert/fixtures.h"

#include <pybind11/stl.h>

#include <cmath>

namespace wrenchcert::python {

using namespace pybind11::literals;

namespace {

struct PyCrosscheck {
  CrosscheckResult r;
};

py::object optional_float(const std::optional<double>& d) { return d ? py::object(py::float_(*d)) : py::object(py::none()); }

py::object json_loads(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

void bind_check(py::module_& m) {
  py::class_<CertificateCheck>(m, "CheckResult", R"doc(The outcome of wrenchcert.check: true iff every claim of the certificate holds.

A certificate that does not hold is a value (ok False, failed_claim and
message say why), not an exception; a malformed one raises InputError.)doc")
      .def_readonly("ok", &CertificateCheck::ok)
      .def("__bool__", [](const CertificateCheck& c) { return c.ok; })
      .def_readonly("verified", &CertificateCheck::verified, "one line per verified claim")
      .def_readonly("failed_claim", &CertificateCheck::failed_claim, "JSON pointer of the first claim that fails ('' if ok)")
      .def_readonly("message", &CertificateCheck::message, "why it fails ('' if ok)")
      .def_property_readonly("case_binding", [](const CertificateCheck& c) {
        return c.case_binding == CaseBinding::case_file ? "case_file" : "embedded_only";
      }, "embedded_only, or case_file when checked against a case file too")
      .def_readonly("case_file", &CertificateCheck::case_file)
      .def_readonly("reference", &CertificateCheck::reference, "the document was a reference file (certify)")
      .def_readonly("z_exact", &CertificateCheck::z_exact, "ok and every stated measure is proven exactly")
      .def("__repr__", [](const CertificateCheck& c) {
        return c.ok ? std::string("<wrenchcert.CheckResult holds>")
                    : "<wrenchcert.CheckResult does NOT hold: " + c.failed_claim + ">";
      });

  m.def("_check_file", [](const std::string& path, const std::optional<std::string>& case_path, const InputLimits& limits) {
    py::gil_scoped_release released;
    return case_path ? check_certificate_file_against_case(path, *case_path, limits) : check_certificate_file(path, limits);
  }, "path"_a, "case_path"_a, "limits"_a);
  m.def("_check_text", [](const py::bytes& text, const std::string& source, const std::optional<py::bytes>& case_text,
                          const std::string& case_path, const InputLimits& limits) {
    const std::string cert_bytes = text;
    const std::optional<std::string> case_bytes = case_text ? std::optional<std::string>(std::string(*case_text)) : std::nullopt;
    py::gil_scoped_release released;
    const nlohmann::json cert = parse_json_exact(cert_bytes, source);
    return case_bytes ? check_certificate_against_case(cert, source, *case_bytes, case_path, limits)
                      : check_certificate(cert, source, limits);
  }, "text"_a, "source"_a, "case_text"_a, "case_path"_a, "limits"_a);
}

void bind_crosscheck(py::module_& m) {
  py::class_<PyCrosscheck>(m, "CrosscheckResult", R"doc(The exact analysis against the seed's floating-point LPs (GLPK), docs/crosscheck.md.

The exact side decides; the float side is judged.  agree is False when the
float z1 is outside the tolerance or a sign or verdict differs.)doc")
      .def_property_readonly("case", [](const PyCrosscheck& c) { return c.r.case_path; })
      .def_property_readonly("agree", [](const PyCrosscheck& c) { return c.r.agree(); })
      .def("__bool__", [](const PyCrosscheck& c) { return c.r.agree(); })
      .def_property_readonly("borderline", [](const PyCrosscheck& c) { return c.r.borderline(); })
      .def_property_readonly("wrong_sign_or_verdict", [](const PyCrosscheck& c) { return c.r.wrong_sign_or_verdict(); })
      .def_property_readonly("outside_tolerance", [](const PyCrosscheck& c) { return c.r.outside_tolerance(); })
      .def_property_readonly("reasons", [](const PyCrosscheck& c) { return c.r.reasons; })
      .def_property_readonly("verdict", [](const PyCrosscheck& c) -> py::object {
        if (!c.r.has_stability) return py::none();
        return py::str(to_string(c.r.exact_verdict));
      }, "the exact stability verdict (None in matrix mode without W)")
      .def_property_readonly("z1", [](const PyCrosscheck& c) -> py::object {
        if (!c.r.has_stability || c.r.exact_verdict == Verdict::infeasible) return py::none();
        SignedMeasure z1;
        z1.sign = c.r.exact_sign;
        z1.infinite = c.r.exact_infinite;
        z1.squared = c.r.exact_squared;
        z1.basis = MeasureBasis::not_computed;
        return to_exact_real(z1, "z1");
      }, "the exact z1 (ExactReal)")
      .def_property_readonly("float_z1", [](const PyCrosscheck& c) -> py::object {
        if (!c.r.has_stability || c.r.float_z1.status != FloatStatus::optimal) return py::none();
        return py::float_(c.r.float_z1.value);
      }, "GLPK's z1 (None unless its LP ended optimal)")
      .def_property_readonly("float_status", [](const PyCrosscheck& c) -> py::object {
        if (!c.r.has_stability) return py::none();
        return py::str(to_string(c.r.float_z1.status));
      }, "optimal, infeasible, unbounded or failed")
      .def_property_readonly("abs_error", [](const PyCrosscheck& c) { return optional_float(c.r.abs_error); })
      .def_property_readonly("rel_error", [](const PyCrosscheck& c) { return optional_float(c.r.rel_error); })
      .def_property_readonly("internal_force", [](const PyCrosscheck& c) { return to_string(c.r.exact_internal); })
      .def_property_readonly("float_internal_force", [](const PyCrosscheck& c) -> py::object {
        if (!c.r.float_internal_verdict) return py::none();
        return py::str(to_string(*c.r.float_internal_verdict));
      })
      .def_property_readonly("internal_margin", [](const PyCrosscheck& c) { return c.r.internal_margin; })
      .def("to_json", [](const PyCrosscheck& c) { return to_json(c.r).dump(2) + "\n"; },
           "This case's entry of `wrenchcert crosscheck --json` (one object, 2-space indented).")
      .def("as_dict", [](const PyCrosscheck& c) { return json_loads(to_json(c.r).dump()); })
      .def("to_text", [](const PyCrosscheck& c) { return to_text(c.r); })
      .def("__repr__", [](const PyCrosscheck& c) {
        return "<wrenchcert.CrosscheckResult " + std::string(c.r.agree() ? "agree" : "MISMATCH") +
               (c.r.borderline() ? " borderline" : "") + ">";
      });

  m.def("_crosscheck", [](const PyCase& c, double tolerance) {
    if (!std::isfinite(tolerance) || tolerance < 0)
      throw py::value_error("tolerance must be a finite number >= 0, got " + std::string(py::repr(py::float_(tolerance))));
    CrosscheckOptions options;
    options.tolerance = tolerance;
    PyCrosscheck out;
    {
      py::gil_scoped_release released;
      out.r = crosscheck(*c.model, analyze(*c.model), options);
    }
    return out;
  }, "case"_a, "tolerance"_a);
}

void bind_fixtures(py::module_& m) {
  py::class_<FixtureOutcome>(m, "FixtureOutcome", "One expected value of a fixtures file against the exact reference.")
      .def_property_readonly("where", [](const FixtureOutcome& o) { return o.fixture.where; },
                             "the fixture's place: a JSON pointer or 'line N'")
      .def_property_readonly("case", [](const FixtureOutcome& o) { return o.fixture.case_text; }, "the case as written")
      .def_property_readonly("case_path", [](const FixtureOutcome& o) { return o.fixture.case_path; })
      .def_property_readonly("quantity", [](const FixtureOutcome& o) { return to_string(o.fixture.quantity); })
      .def_property_readonly("expected", [](const FixtureOutcome& o) { return o.fixture.value_text; }, "the value as written")
      .def_property_readonly("tolerance", [](const FixtureOutcome& o) -> py::object {
        if (!o.fixture.tolerance) return py::none();
        return to_fraction(*o.fixture.tolerance);
      })
      .def_readonly("passed", &FixtureOutcome::pass)
      .def("__bool__", [](const FixtureOutcome& o) { return o.pass; })
      .def_readonly("reference", &FixtureOutcome::reference, "the exact reference ('4489/129200', '-sqrt(1/5)', 'stable', 'inf')")
      .def_readonly("reference_decimal", &FixtureOutcome::reference_decimal)
      .def_readonly("reason", &FixtureOutcome::reason)
      .def_readonly("bad_input", &FixtureOutcome::bad_input, "the case could not be read (reason: its InputError)")
      .def("as_dict", [](const FixtureOutcome& o) { return json_loads(to_json(o).dump()); },
           "the outcome's entry of `verify-fixtures --json`")
      .def("__repr__", [](const FixtureOutcome& o) {
        return std::string("<wrenchcert.FixtureOutcome ") + (o.bad_input ? "BAD" : o.pass ? "PASS" : "FAIL") + " " +
               o.fixture.where + " " + to_string(o.fixture.quantity) + ">";
      });

  m.def("_verify_fixtures", [](const std::string& path, const InputLimits& limits) {
    py::gil_scoped_release released;
    return verify_fixtures(load_fixtures(path), limits);
  }, "path"_a, "limits"_a);
  // One fixture (the JSON text of a fixtures document) against an analysis: wrenchcert.testing.assert_exact.
  m.def("_check_fixture", [](const PyAnalysis& a, const std::string& fixtures_text, const std::string& source) {
    py::gil_scoped_release released;
    std::vector<Fixture> f = parse_fixtures(fixtures_text, source);
    if (f.size() != 1) internal_error("_check_fixture", "one fixture expected");
    return check_fixture(f.front(), *a.model, *a.result);
  }, "analysis"_a, "fixtures_text"_a, "source"_a);
}

}  // namespace

void bind_tools(py::module_& m) {
  bind_check(m);
  bind_crosscheck(m);
  bind_fixtures(m);
}

}  // namespace wrenchcert::python
