// wrenchcert._wrenchcert: the compiled half of the Python module
// (docs/python.md).  Bindings only: every computation is a call of the public
// C++ API (include/wrenchcert/); the Pythonic front (argument forms, the float
// rule, ExactReal, wrenchcert.testing) is in python/wrenchcert/*.py.
//
// The GIL is released around every call into the library that may take
// time (reading and parsing, analyze, certificates, checks, crosscheck,
// fixtures, JSON and text reports).  Inside those regions only C++ values
// are touched: Python arguments are converted before, results after.
#include "bindings.h"
#include "convert.h"

#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/certificate.h"
#include "wrenchcert/report.h"
#include "wrenchcert/version.h"

#include <pybind11/stl.h>

#include <cstdlib>

namespace wrenchcert::python {

using namespace pybind11::literals;

namespace {

HullMethod hull_method(const std::string& name) {
  if (name == "automatic") return HullMethod::automatic;
  if (name == "cgal") return HullMethod::cgal;
  if (name == "triangulation_dd") return HullMethod::triangulation_dd;
  throw py::value_error("hull must be \"automatic\", \"cgal\" or \"triangulation_dd\", got \"" + name + "\"");
}

// The CLI's --digits range (cmd_analyze.cpp).
ReportOptions report_options(int digits) {
  if (digits < 15 || digits > 1000) throw py::value_error("digits must be an integer in [15, 1000], got " + std::to_string(digits));
  ReportOptions ro;
  ro.digits = digits;
  return ro;
}

std::string contact_name(const Model& m, int c) {
  return c >= 0 && static_cast<std::size_t>(c) < m.contacts.size() ? m.contacts[static_cast<std::size_t>(c)].name : std::string("matrix");
}

py::object read_only(py::array a) {
  a.attr("setflags")("write"_a = false);
  return std::move(a);
}

// A view built on first use and kept (read-only, so the kept one cannot change).
template <class Make>
py::object cached(py::object& slot, Make make) {
  if (!slot) slot = read_only(make());
  return slot;
}

// Facet or equation rows of P as row pointers (for the array builders).
template <class Row>
std::vector<const RVec*> normals(const std::vector<Row>& rows) {
  std::vector<const RVec*> out;
  for (const auto& r : rows) out.push_back(&r.a);
  return out;
}
template <class Row>
RVec offsets(const std::vector<Row>& rows) {
  RVec out;
  for (const auto& r : rows) out.push_back(r.b);
  return out;
}

}  // namespace

// P of one analysis, with its arrays built on first use and kept.
struct PyPolyhedron {
  std::shared_ptr<const Analysis> analysis;
  std::shared_ptr<const Model> model;
  py::object A, b, A_exact, b_exact, A_eq, b_eq, A_eq_exact, b_eq_exact;
  const Polyhedron& P() const { return *analysis->polyhedron; }
  std::size_t n() const { return static_cast<std::size_t>(P().n); }
};

py::object PyAnalysis::polyhedron() {
  if (!result->polyhedron) return py::none();
  if (!polyhedron_cache) {
    PyPolyhedron p;
    p.analysis = result;
    p.model = model;
    polyhedron_cache = py::cast(std::move(p));
  }
  return polyhedron_cache;
}

std::shared_ptr<PyAnalysis> analyze_case(const PyCase& c, bool certificate, const std::string& hull,
                                         const InputLimits& limits, bool quality) {
  AnalyzeOptions options = analyze_options(limits);  // as the CLI: --max-generators, --max-facets
  options.hull.method = hull_method(hull);
  options.quality = quality;
  auto out = std::make_shared<PyAnalysis>();
  out->model = c.model;
  {
    py::gil_scoped_release released;
    auto a = std::make_shared<Analysis>(analyze(*c.model, options));
    if (certificate) out->certificate = make_certificate(*c.model, *a).dump(2) + "\n";
    out->result = std::move(a);
  }
  return out;
}

namespace {

void bind_case(py::module_& m) {
  py::class_<InputLimits>(m, "Limits", R"doc(Bounds on the input (docs/robustness.md#input-limits), as the CLI's --max-* options.

Defaults are the CLI's: max_file_bytes=16 MiB, max_number_digits=1000,
max_contacts=256, max_edges=64, max_generators=1024, max_joints=16, max_facets=20000,
max_number_work=100000000.)doc")
      .def(py::init([](std::size_t max_file_bytes, std::size_t max_number_digits, std::size_t max_contacts, int max_edges,
                       std::size_t max_generators, std::size_t max_joints, std::size_t max_facets,
                       std::size_t max_number_work) {
             return InputLimits{max_file_bytes, max_number_digits, max_contacts, max_edges, max_generators, max_joints,
                                max_facets, max_number_work};
           }),
           py::kw_only(), "max_file_bytes"_a = InputLimits{}.max_file_bytes,
           "max_number_digits"_a = InputLimits{}.max_number_digits, "max_contacts"_a = InputLimits{}.max_contacts,
           "max_edges"_a = InputLimits{}.max_edges, "max_generators"_a = InputLimits{}.max_generators,
           "max_joints"_a = InputLimits{}.max_joints, "max_facets"_a = InputLimits{}.max_facets,
           "max_number_work"_a = InputLimits{}.max_number_work)
      .def_readwrite("max_file_bytes", &InputLimits::max_file_bytes)
      .def_readwrite("max_number_digits", &InputLimits::max_number_digits)
      .def_readwrite("max_contacts", &InputLimits::max_contacts)
      .def_readwrite("max_edges", &InputLimits::max_edges)
      .def_readwrite("max_generators", &InputLimits::max_generators)
      .def_readwrite("max_joints", &InputLimits::max_joints)
      .def_readwrite("max_facets", &InputLimits::max_facets)
      .def_readwrite("max_number_work", &InputLimits::max_number_work)
      .def("__repr__", [](const InputLimits& l) {
        return "Limits(max_file_bytes=" + std::to_string(l.max_file_bytes) + ", max_number_digits=" +
               std::to_string(l.max_number_digits) + ", max_contacts=" + std::to_string(l.max_contacts) +
               ", max_edges=" + std::to_string(l.max_edges) + ", max_generators=" + std::to_string(l.max_generators) +
               ", max_joints=" + std::to_string(l.max_joints) + ", max_facets=" + std::to_string(l.max_facets) +
               ", max_number_work=" + std::to_string(l.max_number_work) + ")";
      });

  py::class_<PyCase>(m, "Case", R"doc(A parsed and validated case (docs/case-format.md); immutable.

Made by wrenchcert.load_case, contacts_case or matrix_case, which all go
through the C++ case reader: a case built in Python and the same case read
from a file are one model.)doc")
      .def_property_readonly("name", [](const PyCase& c) { return c.model->name; }, "the case's name (default: its source)")
      .def_property_readonly("source", [](const PyCase& c) { return c.model->source; },
                             "where it was read from: the file path, or a <...> name for cases made in Python")
      .def_property_readonly("text", [](const PyCase& c) { return py::str(c.model->source_text); },
                             "the JSON text it was parsed from (write it to a file to keep the case)")
      .def_property_readonly("mode", [](const PyCase& c) { return c.model->matrix_mode ? "matrix" : "geometry"; })
      .def_property_readonly("dimension", [](const PyCase& c) { return c.model->dimension; },
                             "2 (planar), 3 (spatial) or 0 (matrix mode)")
      .def_property_readonly("wrench_dimension", [](const PyCase& c) { return c.model->wrench_dim; })
      .def_property_readonly("contacts", [](const PyCase& c) {
        std::vector<std::string> names;
        for (const auto& k : c.model->contacts) names.push_back(k.name);
        return names;
      }, "the contact names, in order")
      .def("__repr__", [](const PyCase& c) {
        return "<wrenchcert.Case " + std::string(py::repr(py::str(c.model->name))) + " from " +
               std::string(py::repr(py::str(c.model->source))) + ">";
      });

  m.def("_load_case_file", [](const std::string& path, const InputLimits& limits) {
    std::shared_ptr<const Model> model;
    {
      py::gil_scoped_release released;
      model = std::make_shared<const Model>(load_case(path, limits));
    }
    return PyCase{model};
  }, "path"_a, "limits"_a);
  m.def("_parse_case", [](const py::bytes& text, const std::string& source, const InputLimits& limits) {
    std::string bytes = text;
    std::shared_ptr<const Model> model;
    {
      py::gil_scoped_release released;
      model = std::make_shared<const Model>(parse_case(bytes, source, limits));
    }
    return PyCase{model};
  }, "text"_a, "source"_a, "limits"_a);
}

void bind_analysis(py::module_& m) {
  py::class_<PyPolyhedron>(m, "Polyhedron", R"doc(The polyhedron P of possible wrenches (docs/theory.md §2), exactly.

Facets are a.w <= b with a primitive integer normal a; A and b are float64
views (each entry the double nearest the exact value, read-only), A_exact and
b_exact the exact values as numpy object arrays of fractions.Fraction.  The
equations a.w = b of P's affine hull (empty when P is full-dimensional) are
A_eq, b_eq (and _exact).)doc")
      .def_property_readonly("empty", [](const PyPolyhedron& p) { return p.P().empty; })
      .def_property_readonly("empty_contact", [](const PyPolyhedron& p) -> py::object {
        if (!p.P().empty) return py::none();
        return py::str(contact_name(*p.model, p.P().empty_contact));
      }, "the contact whose torque no force in its pyramid realises (P empty), else None")
      .def_property_readonly("n", [](const PyPolyhedron& p) { return p.P().n; }, "wrench-space dimension")
      .def_property_readonly("dimension", [](const PyPolyhedron& p) { return p.P().dimension; },
                             "affine dimension of P (-1 if empty)")
      .def_property_readonly("bounded", [](const PyPolyhedron& p) { return p.P().bounded; })
      .def_property_readonly("whole_space", [](const PyPolyhedron& p) { return p.P().whole_space(); })
      .def_property_readonly("facet_count", [](const PyPolyhedron& p) { return p.P().facets.size(); })
      .def("__len__", [](const PyPolyhedron& p) { return p.P().facets.size(); })
      .def_property_readonly("generator_count", [](const PyPolyhedron& p) { return p.P().generators.size(); })
      .def_property_readonly("vertex_count", [](const PyPolyhedron& p) { return p.P().vertices.size(); })
      .def_property_readonly("lineality", [](const PyPolyhedron& p) {
        py::list out;
        for (const auto& l : p.P().lineality) out.append(fraction_list(l));
        return out;
      }, "a basis of the lineality space (lists of Fractions)")
      .def_property_readonly("construction", [](const PyPolyhedron& p) { return construction_text(p.P().construction); },
                             "the route that computed the facets (as in the JSON report)")
      .def_property_readonly("A", [](PyPolyhedron& p) {
        return cached(p.A, [&] { return float_array(normals(p.P().facets), p.n()); });
      }, "facet normals, float64, shape (facets, n)")
      .def_property_readonly("b", [](PyPolyhedron& p) {
        return cached(p.b, [&] { return float_vector(offsets(p.P().facets)); });
      }, "facet offsets, float64, shape (facets,)")
      .def_property_readonly("A_exact", [](PyPolyhedron& p) {
        return cached(p.A_exact, [&] { return fraction_array(normals(p.P().facets), p.n()); });
      }, "facet normals, exact (object array of Fractions)")
      .def_property_readonly("b_exact", [](PyPolyhedron& p) {
        return cached(p.b_exact, [&] { return fraction_vector(offsets(p.P().facets)); });
      }, "facet offsets, exact (object array of Fractions)")
      .def_property_readonly("A_eq", [](PyPolyhedron& p) {
        return cached(p.A_eq, [&] { return float_array(normals(p.P().equations), p.n()); });
      }, "affine-hull equation normals, float64, shape (equations, n)")
      .def_property_readonly("b_eq", [](PyPolyhedron& p) {
        return cached(p.b_eq, [&] { return float_vector(offsets(p.P().equations)); });
      })
      .def_property_readonly("A_eq_exact", [](PyPolyhedron& p) {
        return cached(p.A_eq_exact, [&] { return fraction_array(normals(p.P().equations), p.n()); });
      })
      .def_property_readonly("b_eq_exact", [](PyPolyhedron& p) {
        return cached(p.b_eq_exact, [&] { return fraction_vector(offsets(p.P().equations)); });
      })
      .def("__repr__", [](const PyPolyhedron& p) {
        const Polyhedron& P = p.P();
        if (P.empty) return std::string("<wrenchcert.Polyhedron empty>");
        return "<wrenchcert.Polyhedron n=" + std::to_string(P.n) + " dimension=" + std::to_string(P.dimension) + " facets=" +
               std::to_string(P.facets.size()) + (P.bounded ? " bounded" : " unbounded") + ">";
      });

  py::class_<PyAnalysis, std::shared_ptr<PyAnalysis>>(m, "Analysis", R"doc(The exact analysis of a case (wrenchcert.analyze).

Verdicts are the JSON report's strings; z and z1 are ExactReal values;
to_json() is byte for byte what `wrenchcert analyze --json` prints.)doc")
      .def_property_readonly("case", [](const PyAnalysis& a) { return PyCase{a.model}; })
      .def_property_readonly("verdict", [](const PyAnalysis& a) -> py::object {
        if (!a.result->stability) return py::none();
        return py::str(to_string(a.result->stability->verdict));
      }, "stable, unstable_equilibrium, non_equilibrium or infeasible; None in matrix mode without W")
      .def_property_readonly("infeasible_contact", [](const PyAnalysis& a) -> py::object {
        const auto& s = a.result->stability;
        if (!s || s->verdict != Verdict::infeasible) return py::none();
        return py::str(contact_name(*a.model, s->infeasible_contact));
      })
      .def_property_readonly("z", [](const PyAnalysis& a) -> py::object {
        const auto& s = a.result->stability;
        if (!s || s->verdict == Verdict::infeasible) return py::none();
        return to_exact_real(s->z, "z");
      }, "the stability measure z (ExactReal); None when P is empty or absent")
      .def_property_readonly("z1", [](const PyAnalysis& a) -> py::object {
        const auto& s = a.result->stability;
        if (!s || s->verdict == Verdict::infeasible) return py::none();
        return to_exact_real(s->z1, "z1");
      }, "the LP measure z1 (ExactReal); None when P is empty or absent")
      .def_property_readonly("internal_force", [](const PyAnalysis& a) { return to_string(a.result->internal_force.verdict); },
                             "never or may (excessive internal force)")
      .def_property_readonly("polyhedron", &PyAnalysis::polyhedron, "P (Polyhedron); None in matrix mode without W")
      .def_property_readonly("nearest_facet", [](const PyAnalysis& a) -> py::object {
        const auto& s = a.result->stability;
        if (!s || s->nearest_facet < 0) return py::none();
        return py::int_(s->nearest_facet);
      }, "index of the facet that gives z, or None")
      .def_property_readonly("weakest_direction", [](const PyAnalysis& a) -> py::object {
        const auto& s = a.result->stability;
        if (!s) return py::none();
        std::vector<double> d;
        // Unit-vector components: strtod rounds each decimal to its nearest double.
        for (const auto& t : weakest_direction_decimals(*a.model, *s, 17)) d.push_back(std::strtod(t.c_str(), nullptr));
        py::array_t<double> out(d.size(), d.data());
        return read_only(out);
      }, "the weakest twist as a unit vector in the inertia metric (float64), as in the JSON report")
      .def_property_readonly("weakest_direction_exact", [](const PyAnalysis& a) -> py::object {
        const auto& s = a.result->stability;
        if (!s) return py::none();
        return fraction_list(s->weakest_direction);
      }, "the weakest twist, exact but not normalised (Fractions)")
      .def_property_readonly("contact_motion", [](const PyAnalysis& a) {
        py::dict out;
        const auto& s = a.result->stability;
        if (s && s->nearest_facet >= 0)
          for (std::size_t c = 0; c < s->contact_motion.size(); ++c)
            out[py::str(a.model->contacts[c].name)] = to_string(s->contact_motion[c]);
        return out;
      }, "what each contact does along the weakest direction: keeps_contact, slides, separates, force_controlled")
      .def_property_readonly("certificate", [](const PyAnalysis& a) -> py::object {
        if (!a.certificate) return py::none();
        return py::str(*a.certificate);
      }, "the certificate's JSON text (as `analyze --certificate` writes it), if analyze(..., certificate=True)")
      .def("to_json", [](const PyAnalysis& a, int digits) {
        ReportOptions ro = report_options(digits);
        std::string out;
        {
          py::gil_scoped_release released;
          out = to_json(*a.model, *a.result, ro).dump(2) + "\n";
        }
        return py::str(out);
      }, "digits"_a = 17, "The JSON report, byte for byte `wrenchcert analyze --json [--digits D]` (ending in a newline).")
      .def("to_text", [](const PyAnalysis& a, int digits) {
        ReportOptions ro = report_options(digits);
        std::string out;
        {
          py::gil_scoped_release released;
          out = to_text(*a.model, *a.result, ro);
        }
        return py::str(out);
      }, "digits"_a = 17, "The readable report, as `wrenchcert analyze` prints it.")
      .def("__repr__", [](const PyAnalysis& a) {
        std::string s = "<wrenchcert.Analysis of " + std::string(py::repr(py::str(a.model->name)));
        if (a.result->stability) s += ": " + std::string(to_string(a.result->stability->verdict));
        return s + ", internal force " + to_string(a.result->internal_force.verdict) + ">";
      });

  m.def("_analyze", &analyze_case, "case"_a, "certificate"_a, "hull"_a, "limits"_a, "quality"_a);
  m.def("_signed_sqrt_decimal", [](int sign, py::handle squared, int digits) {
    if (digits < 1 || digits > 1000) throw py::value_error("digits must be an integer in [1, 1000], got " + std::to_string(digits));
    return sqrt_to_decimal(to_rational(squared), sign, digits);
  }, "sign"_a, "squared"_a, "digits"_a);
}

}  // namespace
}  // namespace wrenchcert::python

PYBIND11_MODULE(_wrenchcert, m) {
  using namespace wrenchcert::python;
  m.doc() = "wrenchcert's compiled bindings; use the package wrenchcert (docs/python.md)";
  m.attr("__version__") = wrenchcert::version();
  register_error_translator();
  bind_case(m);
  bind_analysis(m);
  bind_tools(m);
}
