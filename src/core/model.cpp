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

// a - b on machine words when the parts fit (the same canonical
// values as GMP's; most positions and pyramid edges are short rationals).
Rational minus(const Rational& a, const Rational& b) {
  Rational r;
  if (!internal::add_small_rational(r, a, b, -1)) r = a - b;
  return r;
}
}  // namespace

RVec contact_wrench(const Model& m, const RVec& position, const RVec& force) {
  const RVec& o = m.reference_point;
  if (m.dimension != 2 && m.dimension != 3)
    throw std::logic_error("contact_wrench: model has no geometry (matrix mode)");
  const std::size_t d = static_cast<std::size_t>(m.dimension);
  // The lever arm r = position - o (no copy when o is the origin, the usual case).
  RVec arm;
  const bool at_origin = is_zero(o);
  if (!at_origin) {
    arm.resize(d);
    for (std::size_t i = 0; i < d; ++i) arm[i] = minus(position[i], o[i]);
  }
  const RVec& r = at_origin ? position : arm;
  // The entries are written in place: a braced list would copy each one.
  RVec w(d == 2 ? 3 : 6);
  for (std::size_t i = 0; i < d; ++i) w[i] = force[i];
  Rational s, t;
  auto moment = [&](Rational& out, std::size_t a, std::size_t b) {  // r_a f_b - r_b f_a
    if (!internal::mul_small_rational(s, r[a], force[b])) s = r[a] * force[b];
    if (!internal::mul_small_rational(t, r[b], force[a])) t = r[b] * force[a];
    if (!internal::add_small_rational(out, s, t, -1)) out = s - t;
  };
  if (d == 2) {
    moment(w[2], 0, 1);
  } else {
    moment(w[3], 1, 2);
    moment(w[4], 2, 0);
    moment(w[5], 0, 1);
  }
  return w;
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
  // A diagonal M (the common case) is its own LDL^T with L = I: K = diag(sqrt M_ii).
  if (is_diagonal(M)) {
    RMat K(n, n);
    for (std::size_t i = 0; i < n; ++i) {
      if (sgn(M(i, i)) <= 0) return std::nullopt;  // not reached for SPD M
      auto r = exact_sqrt(M(i, i));
      if (!r) return std::nullopt;
      K(i, i) = std::move(*r);
    }
    return K;
  }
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
