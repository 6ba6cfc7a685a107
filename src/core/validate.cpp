#include "wrenchcert/validate.h"

#include <set>
#include <string>

namespace wrenchcert {

namespace {

std::string count(std::size_t n, const char* what) { return std::to_string(n) + " " + what; }

// Reports as case reading does (src/core/case_io.cpp): file, pointer, expectation.
class Checker {
 public:
  explicit Checker(const Model& m) : file_(m.source.empty() ? "<model>" : m.source) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& expected) const {
    throw InputError(file_, pointer, expected);
  }

  // "expected <meaning> of <len> numbers, got <k> entries (<hint>)".
  void vector(const std::string& pointer, const RVec& v, std::size_t len, const std::string& meaning,
              const std::string& hint) const {
    if (v.size() != len)
      fail(pointer, "expected " + meaning + " of " + count(len, "numbers") + ", got " + count(v.size(), "entries") +
                        " (" + hint + ")");
  }

  // rows x cols (cols == 0: any positive count); also the storage, which an
  // RMat built by hand may get wrong.
  void matrix(const std::string& pointer, const RMat& m, std::size_t rows, std::size_t cols, const std::string& meaning,
              const std::string& hint) const {
    if (m.data.size() != m.rows * m.cols)
      fail(pointer, "expected " + std::to_string(m.rows) + " x " + std::to_string(m.cols) + " = " +
                        std::to_string(m.rows * m.cols) + " stored entries, got " + std::to_string(m.data.size()) +
                        " (build the matrix with RMat(rows, cols))");
    if (m.rows != rows || (cols != 0 && m.cols != cols) || m.cols == 0)
      fail(pointer, "expected " + meaning + " of " + std::to_string(rows) + " x " +
                        (cols == 0 ? std::string("k (k >= 1)") : std::to_string(cols)) + ", got " +
                        std::to_string(m.rows) + " x " + std::to_string(m.cols) + " (" + hint + ")");
  }

 private:
  std::string file_;
};

// Exact test of positive definiteness for symmetric M: every pivot of
// M = L D L^T is > 0 (linalg.h).  The first failing pivot's index, or -1.
long first_nonpositive_pivot(const RMat& M) {
  // A diagonal M (the common case) is its own D in M = L D L^T (L = I).
  bool diagonal = true;
  for (std::size_t i = 0; i < M.rows && diagonal; ++i)
    for (std::size_t j = 0; j < M.cols && diagonal; ++j) diagonal = i == j || sgn(M(i, j)) == 0;
  if (diagonal && M.rows == M.cols) {
    for (std::size_t i = 0; i < M.rows; ++i)
      if (sgn(M(i, i)) <= 0) return static_cast<long>(i);
    return -1;
  }
  const std::size_t ok = ldlt_positive_pivots(M).positive_pivots;
  return ok == M.rows ? -1 : static_cast<long>(ok);
}

void check_inertia(const Checker& c, const Model& m, std::size_t n) {
  c.matrix("/inertia", m.inertia, n, n, "an inertia matrix M", "n = wrench_dim; RMat::identity(n) when no metric is intended");
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (m.inertia(i, j) != m.inertia(j, i))
        c.fail("/inertia", "expected a symmetric matrix (the inertia M must equal its transpose; entries (" +
                               std::to_string(i) + "," + std::to_string(j) + ") and (" + std::to_string(j) + "," +
                               std::to_string(i) + ") differ)");
  long p = first_nonpositive_pivot(m.inertia);
  if (p >= 0)
    c.fail("/inertia", "expected a positive definite matrix (pivot " + std::to_string(p) +
                           " of M = L D L^T is <= 0; use RMat::identity(n) when no metric is intended)");
  if (m.inertia_factor) {
    c.matrix("/inertia_factor", *m.inertia_factor, n, n, "an inertia factor K", "n = wrench_dim, like M");
    if (!(m.inertia_factor->transposed() * *m.inertia_factor == m.inertia))
      c.fail("/inertia_factor", "expected K with K^T K equal to the inertia M exactly (or leave it empty: "
                                "rational_inertia_factor derives one when it exists)");
  }
}

void check_known_wrenches(const Checker& c, const Model& m, std::size_t n) {
  for (std::size_t i = 0; i < m.known_wrenches.size(); ++i)
    c.vector("/known_wrenches/" + std::to_string(i) + "/wrench", m.known_wrenches[i].wrench, n, "a wrench",
             "length wrench_dim");
}

void check_matrix_mode(const Checker& c, const Model& m) {
  const std::size_t rows = m.matrix_W0.rows;
  if (rows == 0 || rows > 64)
    c.fail("/matrix_W0", "expected a matrix with 1 to 64 rows (one per wrench component), got " +
                             std::to_string(rows));
  c.matrix("/matrix_W0", m.matrix_W0, rows, 0, "W0", "one column per generator of the internal-force cone");
  if (m.wrench_dim != static_cast<int>(rows))
    c.fail("/wrench_dim", "expected " + std::to_string(rows) + " (the row count of matrix_W0), got " +
                              std::to_string(m.wrench_dim));
  if (m.matrix_W) c.matrix("/matrix_W", *m.matrix_W, rows, 0, "W", "as many rows as W0; leave it empty for internal force only");
  const char* geometry = "a matrix-mode model takes no geometry (set matrix_mode = false to give contacts)";
  if (m.dimension != 0) c.fail("/dimension", std::string("expected 0: ") + geometry);
  if (!m.contacts.empty()) c.fail("/contacts", std::string("expected no contacts: ") + geometry);
  if (!m.center_of_mass.empty()) c.fail("/center_of_mass", std::string("expected an empty vector: ") + geometry);
  if (!m.reference_point.empty()) c.fail("/reference_point", std::string("expected an empty vector: ") + geometry);
  if (!m.gravity_direction.empty()) c.fail("/gravity_direction", std::string("expected an empty vector: ") + geometry);
  if (m.weight != 0) c.fail("/weight", std::string("expected 0 (give gravity as a known wrench): ") + geometry);
  check_known_wrenches(c, m, rows);
  check_inertia(c, m, rows);
  if (m.torque_scale != 1)
    c.fail("/torque_scale", "expected 1: matrix_W's columns are the wrenches as given (torque_scale scales contact moments)");
}

void check_contact(const Checker& c, const Model& m, std::size_t index) {
  const Contact& ct = m.contacts[index];
  const std::string at = "/contacts/" + std::to_string(index);
  const std::size_t d = static_cast<std::size_t>(m.dimension);
  c.vector(at + "/position", ct.position, d, "a position", "length d = dimension");
  c.vector(at + "/normal", ct.normal, d, "a normal", "length d = dimension");
  if (is_zero(ct.normal)) c.fail(at + "/normal", "expected a nonzero normal vector (pointing into the object)");
  if (!ct.explicit_edges && ct.mu < 0)
    c.fail(at + "/mu", "expected a friction coefficient mu >= 0, got " + to_string(ct.mu) +
                           " (or set explicit_edges for user-given edge vectors)");
  if (ct.edge_vectors.empty())
    c.fail(at + "/edge_vectors", "expected at least one edge vector (friction_pyramid(normal, mu, edges, fit) builds them)");
  for (std::size_t e = 0; e < ct.edge_vectors.size(); ++e) {
    const std::string ep = at + "/edge_vectors/" + std::to_string(e);
    c.vector(ep, ct.edge_vectors[e], d, "an edge vector", "a force: length d = dimension");
    if (dot(ct.edge_vectors[e], ct.normal) <= 0)
      c.fail(ep, "expected an edge vector with a positive component along the normal (a contact can only push)");
  }
  if (ct.kind != ContactKind::force_controlled) {
    if (ct.jacobian.rows != 0 || ct.jacobian.cols != 0 || !ct.jacobian.data.empty())
      c.fail(at + "/jacobian", "expected no jacobian: only force_controlled contacts take a jacobian and torque");
    if (!ct.torque.empty())
      c.fail(at + "/torque", "expected no torque: only force_controlled contacts take a jacobian and torque");
    return;
  }
  c.matrix(at + "/jacobian", ct.jacobian, d, 0, "a jacobian J", "d x joints; RMat::identity(d) for a commanded force");
  c.vector(at + "/torque", ct.torque, ct.jacobian.cols, "a torque", "one per joint: the jacobian's column count");
}

void check_geometry(const Checker& c, const Model& m) {
  if (m.dimension != 2 && m.dimension != 3)
    c.fail("/dimension", "expected 2 (planar) or 3 (spatial), got " + std::to_string(m.dimension) +
                             " (or set matrix_mode and give matrix_W0)");
  const std::size_t d = static_cast<std::size_t>(m.dimension);
  const std::size_t n = m.dimension == 2 ? 3 : 6;
  if (m.wrench_dim != static_cast<int>(n))
    c.fail("/wrench_dim", "expected " + std::to_string(n) + " (the wrench dimension of a " +
                              (d == 2 ? "planar" : "spatial") + " task), got " + std::to_string(m.wrench_dim));
  if (m.matrix_W0.rows != 0 || m.matrix_W0.cols != 0 || !m.matrix_W0.data.empty())
    c.fail("/matrix_W0", "expected an empty matrix: only matrix-mode models (matrix_mode = true) take W0");
  if (m.matrix_W) c.fail("/matrix_W", "expected no W: only matrix-mode models (matrix_mode = true) take W");
  c.vector("/center_of_mass", m.center_of_mass, d, "a centre of mass", "length d = dimension");
  c.vector("/reference_point", m.reference_point, d, "a reference point", "length d; moments are about it");
  c.vector("/gravity_direction", m.gravity_direction, d, "a gravity direction", "length d = dimension");
  if (is_zero(m.gravity_direction)) c.fail("/gravity_direction", "expected a nonzero direction");
  if (m.weight < 0) c.fail("/weight", "expected a weight >= 0 (its direction is gravity_direction)");
  check_known_wrenches(c, m, n);
  // The weight is descriptive: the model's gravity is known_wrenches[0], as
  // parse_case puts it.  A weight without that wrench would silently drop it.
  if (m.weight != 0) {
    auto len = exact_sqrt(dot(m.gravity_direction, m.gravity_direction));
    if (!len)
      c.fail("/gravity_direction",
             "expected a direction of rational length (e.g. a unit or axis vector), so that the weight vector is exact");
    RVec gravity = contact_wrench(m, m.center_of_mass, (m.weight / *len) * m.gravity_direction);
    if (m.known_wrenches.empty() || m.known_wrenches[0].wrench != gravity)
      c.fail("/known_wrenches/0/wrench",
             "expected the gravity wrench contact_wrench(model, center_of_mass, weight * gravity_direction / "
             "|gravity_direction|) first, since weight is " + to_string(m.weight) +
                 " (the model does not add it itself; or set weight = 0)");
  }
  check_inertia(c, m, n);
  if (m.torque_scale <= 0)
    c.fail("/torque_scale", "expected a torque scale > 0, got " + to_string(m.torque_scale) +
                                " (the factor of the moments in the grasp wrenches; 1 leaves them unscaled)");
  std::set<std::string> names;
  for (std::size_t i = 0; i < m.contacts.size(); ++i) {
    check_contact(c, m, i);
    if (!names.insert(m.contacts[i].name).second)
      c.fail("/contacts/" + std::to_string(i) + "/name",
             "contact names must be unique; \"" + m.contacts[i].name + "\" repeats");
  }
}

}  // namespace

void validate(const Model& model) {
  Checker c(model);
  if (model.matrix_mode) check_matrix_mode(c, model);
  else check_geometry(c, model);
}

}  // namespace wrenchcert
