#include "wrenchcert/export.h"

#include "wrenchcert/case_io.h"

#include <sstream>

namespace wrenchcert {

namespace {

void comment_lines(std::ostringstream& os, const std::string& comment, const char* prefix) {
  std::istringstream in(comment);
  std::string line;
  while (std::getline(in, line)) os << prefix << line << "\n";
}

void row(std::ostringstream& os, const Rational& first, const RVec& rest, int rest_sign) {
  os << " " << to_string(first);
  for (const auto& x : rest) os << " " << to_string(rest_sign < 0 ? Rational(-x) : x);
  os << "\n";
}

void linearity(std::ostringstream& os, std::size_t first, std::size_t count) {
  if (count == 0) return;
  os << "linearity " << count;
  for (std::size_t i = 0; i < count; ++i) os << " " << first + i + 1;
  os << "\n";
}

}  // namespace

std::string to_cdd_ext(const Polyhedron& P, const std::string& comment) {
  std::ostringstream os;
  comment_lines(os, comment, "* ");
  os << "V-representation\n";
  std::size_t rows = P.empty ? 0 : P.generators.size() + P.lineality.size();
  if (!P.empty) linearity(os, P.generators.size(), P.lineality.size());
  os << "begin\n " << rows << " " << P.n + 1 << " rational\n";
  if (!P.empty) {
    for (const auto& g : P.generators) row(os, g.is_point ? 1 : 0, g.w, 1);
    for (const auto& l : P.lineality) row(os, 0, l, 1);
  }
  os << "end\n";
  return os.str();
}

std::string to_cdd_ine(const Polyhedron& P, const std::string& comment) {
  std::ostringstream os;
  comment_lines(os, comment, "* ");
  os << "H-representation\n";
  RVec zero(static_cast<std::size_t>(P.n));
  if (P.empty || P.whole_space()) {
    os << "begin\n 1 " << P.n + 1 << " rational\n";
    row(os, P.empty ? -1 : 1, zero, 1);
    os << "end\n";
    return os.str();
  }
  linearity(os, P.facets.size(), P.equations.size());
  os << "begin\n " << P.facets.size() + P.equations.size() << " " << P.n + 1 << " rational\n";
  for (const auto& f : P.facets) row(os, f.b, f.a, -1);
  for (const auto& e : P.equations) row(os, e.b, e.a, -1);
  os << "end\n";
  return os.str();
}

std::string to_off(const BoxedPolytope& B, int digits, const std::string& comment) {
  std::ostringstream os;
  os << "OFF\n";
  comment_lines(os, comment, "# ");
  os << B.vertices.size() << " " << B.faces.size() << " 0\n";
  for (const auto& v : B.vertices) os << to_decimal(v[0], digits) << " " << to_decimal(v[1], digits) << " " << to_decimal(v[2], digits) << "\n";
  for (const auto& f : B.faces) {
    os << f.vertices.size();
    for (int i : f.vertices) os << " " << i;
    os << "\n";
  }
  return os.str();
}

std::string export_polyhedron(const Model& model, const Analysis& a, ExportFormat format) {
  if (!a.polyhedron)
    throw InputError(model.source, "/matrix", "this case has no polyhedron P (matrix mode without \"W\")");
  const Polyhedron& P = *a.polyhedron;
  std::string comment = "wrenchcert " + std::string(version()) + ": polyhedron P of possible wrenches of \"" + model.name + "\"";
  comment += model.wrench_dim == 3 ? "\ncoordinates: fx fy m" : model.wrench_dim == 6 ? "\ncoordinates: fx fy fz mx my mz" : "";
  switch (format) {
    case ExportFormat::ext: return to_cdd_ext(P, comment);
    case ExportFormat::ine: return to_cdd_ine(P, comment);
    case ExportFormat::off: {
      if (P.n != 3) throw InputError(model.source, "/dimension", "OFF export needs a planar case (wrench space of dimension 3)");
      auto [lo, hi] = default_box(P);
      comment += "\ntruncated to the box [" + to_string(lo[0]) + ", " + to_string(hi[0]) + "] x [" + to_string(lo[1]) +
                 ", " + to_string(hi[1]) + "] x [" + to_string(lo[2]) + ", " + to_string(hi[2]) + "]";
      return to_off(truncate_to_box(P, lo, hi), 17, comment);
    }
  }
  return {};
}

}  // namespace wrenchcert
