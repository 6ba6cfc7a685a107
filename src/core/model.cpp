#include "wrenchcert/model.h"

#include "core/small_int.h"

#include <stdexcept>

namespace wrenchcert {

const char* to_string(ContactKind k) {
  switch (k) {
    case ContactKind::environment: return "environment";
    case ContactKind::position_controlled: return "position_controlled";
    case ContactKind::force_controlled: return "force_controlled";
  }
  return "?";
}

const char* to_string(PyramidFit f) { return f == PyramidFit::inscribed ? "inscribed" : "circumscribed"; }

namespace {

// a - b and a * b on machine words when the parts fit (the same canonical
// values as GMP's; most positions and pyramid edges are short rationals).
Rational minus(const Rational& a, const Rational& b) {
  Rational r;
  if (!internal::add_small_rational(r, a, b, -1)) r = a - b;
  return r;
}
Rational times(const Rational& a, const Rational& b) {
  Rational r;
  if (!internal::mul_small_rational(r, a, b)) r = a * b;
  return r;
}

}  // namespace

RVec contact_wrench(const Model& m, const RVec& position, const RVec& force) {
  const RVec& o = m.reference_point;
  if (m.dimension == 2) {
    const Rational rx = minus(position[0], o[0]), ry = minus(position[1], o[1]);
    return {force[0], force[1], minus(times(rx, force[1]), times(ry, force[0]))};
  }
  if (m.dimension == 3) {
    const RVec r = position - o;
    return {force[0],
            force[1],
            force[2],
            minus(times(r[1], force[2]), times(r[2], force[1])),
            minus(times(r[2], force[0]), times(r[0], force[2])),
            minus(times(r[0], force[1]), times(r[1], force[0]))};
  }
  throw std::logic_error("contact_wrench: model has no geometry (matrix mode)");
}

WrenchData wrench_data(const Model& m) {
  WrenchData d;
  d.n = m.wrench_dim;
  d.q_known = RVec(static_cast<std::size_t>(d.n));
  for (const auto& kw : m.known_wrenches) d.q_known = d.q_known + kw.wrench;
  if (m.matrix_mode) {
    for (std::size_t j = 0; j < m.matrix_W0.cols; ++j) d.w0.push_back({-1, static_cast<int>(j), m.matrix_W0.column(j)});
    d.has_stability = m.matrix_W.has_value();
    if (m.matrix_W)
      for (std::size_t j = 0; j < m.matrix_W->cols; ++j) d.free.push_back({-1, static_cast<int>(j), m.matrix_W->column(j)});
    return d;
  }
  for (std::size_t i = 0; i < m.contacts.size(); ++i) {
    const Contact& c = m.contacts[i];
    if (c.kind != ContactKind::force_controlled) {
      for (std::size_t e = 0; e < c.edge_vectors.size(); ++e) {
        WrenchColumn col{static_cast<int>(i), static_cast<int>(e), contact_wrench(m, c.position, c.edge_vectors[e])};
        d.free.push_back(col);
        d.w0.push_back(std::move(col));
      }
      continue;
    }
    ForceControlledPart part;
    part.contact = static_cast<int>(i);
    std::size_t s = c.edge_vectors.size();
    RMat C = RMat::from_columns(c.edge_vectors, static_cast<std::size_t>(m.dimension));
    part.A = c.jacobian.transposed() * C;
    part.tau = c.torque;
    part.GC = RMat(static_cast<std::size_t>(d.n), s);
    for (std::size_t e = 0; e < s; ++e) {
      RVec w = contact_wrench(m, c.position, c.edge_vectors[e]);
      for (std::size_t r = 0; r < w.size(); ++r) part.GC(r, e) = w[r];
    }
    d.force_controlled.push_back(std::move(part));
  }
  return d;
}

std::optional<RMat> rational_inertia_factor(const Model& model) {
  if (model.inertia_factor) return model.inertia_factor;
  const RMat& M = model.inertia;
  const std::size_t n = M.rows;
  // M = L D L^T (L unit lower triangular); K = sqrt(D) L^T.
  const Ldlt f = ldlt_positive_pivots(M);
  if (f.positive_pivots != n) return std::nullopt;  // not reached for SPD M
  const RMat& L = f.L;
  const RVec& D = f.D;
  RMat K(n, n);
  for (std::size_t i = 0; i < n; ++i) {
    auto r = exact_sqrt(D[i]);
    if (!r) return std::nullopt;
    for (std::size_t j = 0; j < n; ++j) K(i, j) = *r * L(j, i);
  }
  return K;
}

}  // namespace wrenchcert
