#include "tools/seed_float_lp.h"

#include "hull/glpk.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string>

namespace wrenchcert::internal {


namespace {

std::vector<double> to_doubles(const RVec& v, bool& finite) {
  std::vector<double> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    // Outside double's normal range the LP would see other data (inf, or a
    // nonzero turned 0): reported as not representable instead.
    auto d = to_normal_double(v[i]);
    out[i] = d ? *d : 0.0;
    if (!d) finite = false;
  }
  return out;
}

std::vector<double> to_doubles(const RMat& m, bool& finite) { return to_doubles(m.data, finite); }

// Upper-triangular R with R^T R = M (Cholesky), in double.
std::vector<double> cholesky_upper(const std::vector<double>& M, std::size_t n) {
  std::vector<double> R(n * n, 0.0);
  for (std::size_t j = 0; j < n; ++j) {
    double s = M[j * n + j];
    for (std::size_t k = 0; k < j; ++k) s -= R[k * n + j] * R[k * n + j];
    R[j * n + j] = std::sqrt(s > 0 ? s : 0.0);
    for (std::size_t i = j + 1; i < n; ++i) {
      double t = M[j * n + i];
      for (std::size_t k = 0; k < j; ++k) t -= R[k * n + j] * R[k * n + i];
      R[j * n + i] = R[j * n + j] > 0 ? t / R[j * n + j] : 0.0;
    }
  }
  return R;
}

// A sparse LP in GLPK's terms, built row by row; solved once.
struct LpBuilder {
  struct Row { int type; double lb, ub; };
  struct Col { int type; double lb; double obj; };
  std::vector<Row> rows;
  std::vector<Col> cols;
  std::vector<int> ia{0}, ja{0};  // GLPK arrays are 1-based
  std::vector<double> ar{0.0};

  int add_col(bool free_var, double obj) {
    cols.push_back({free_var ? GLP_FR : GLP_LO, 0.0, obj});
    return static_cast<int>(cols.size());
  }
  int add_row_fixed(double rhs) {
    rows.push_back({GLP_FX, rhs, rhs});
    return static_cast<int>(rows.size());
  }
  int add_row_lower(double lb) {
    rows.push_back({GLP_LO, lb, 0.0});
    return static_cast<int>(rows.size());
  }
  int add_row_upper(double ub) {
    rows.push_back({GLP_UP, 0.0, ub});
    return static_cast<int>(rows.size());
  }
  void set(int row, int col, double v) {
    if (v == 0.0) return;  // GLPK stores no explicit zeros
    ia.push_back(row);
    ja.push_back(col);
    ar.push_back(v);
  }
  void bound_col(int col, double lb, double ub) {
    cols[static_cast<std::size_t>(col - 1)].type = GLP_DB;
    cols[static_cast<std::size_t>(col - 1)].lb = lb;
    ub_[col] = ub;
  }

  FloatLpResult solve(const FloatLpOptions& options) const {
    FloatLpResult r;
    r.rows = static_cast<int>(rows.size());
    r.columns = static_cast<int>(cols.size());
    internal::GlpkProblem lp = internal::make_glpk_problem();
    glp_set_obj_dir(lp.get(), GLP_MAX);
    if (!rows.empty()) glp_add_rows(lp.get(), r.rows);
    if (!cols.empty()) glp_add_cols(lp.get(), r.columns);
    for (int i = 0; i < r.rows; ++i) {
      const Row& row = rows[static_cast<std::size_t>(i)];
      glp_set_row_bnds(lp.get(), i + 1, row.type, row.lb, row.ub);
    }
    for (int j = 0; j < r.columns; ++j) {
      const Col& c = cols[static_cast<std::size_t>(j)];
      auto it = ub_.find(j + 1);
      glp_set_col_bnds(lp.get(), j + 1, c.type, c.lb, it == ub_.end() ? 0.0 : it->second);
      glp_set_obj_coef(lp.get(), j + 1, c.obj);
    }
    int ne = static_cast<int>(ar.size()) - 1;
    if (ne > 0) glp_load_matrix(lp.get(), ne, ia.data(), ja.data(), ar.data());
    if (options.scale) scale_if_safe(lp);
    glp_smcp parm;
    glp_init_smcp(&parm);  // defaults: primal simplex, tol_bnd 1e-7, tol_dj 1e-7, tol_piv 1e-10
    parm.msg_lev = GLP_MSG_OFF;
    parm.presolve = options.presolve ? GLP_ON : GLP_OFF;
    r.glpk_return = simplex_if_in_range(lp.get(), parm);
    if (r.glpk_return == GLP_EDATA) {  // GLPK could abort on it: reported as its failure
      r.status = FloatStatus::failed;
      r.note = "numbers beyond GLPK's safe range (|x| outside [2^-" + std::to_string(kGlpkSafeExponent) + ", 2^" +
               std::to_string(kGlpkSafeExponent) + "]): not solved";
      return r;
    }
    r.glpk_status = glp_get_status(lp.get());
    if (r.glpk_return != 0) {
      r.status = FloatStatus::failed;
      r.note = "glp_simplex returned " + std::to_string(r.glpk_return);
      // With presolve on, infeasibility/unboundedness is reported as a return code.
      if (r.glpk_return == GLP_ENOPFS) r.status = FloatStatus::infeasible;
      if (r.glpk_return == GLP_ENODFS) r.status = FloatStatus::unbounded;
      return r;
    }
    switch (r.glpk_status) {
      case GLP_OPT:
        r.status = FloatStatus::optimal;
        r.value = glp_get_obj_val(lp.get());
        break;
      case GLP_NOFEAS: r.status = FloatStatus::infeasible; break;
      case GLP_UNBND: r.status = FloatStatus::unbounded; break;
      default:
        r.status = FloatStatus::failed;
        r.note = "glp_get_status = " + std::to_string(r.glpk_status);
    }
    return r;
  }

 private:
  std::map<int, double> ub_;
};

FloatLpResult not_finite() {
  FloatLpResult r;
  r.status = FloatStatus::failed;
  r.note = "not representable in double: a coefficient overflows, underflows or is subnormal";
  return r;
}

std::vector<std::vector<double>> unit_columns(const std::vector<std::vector<double>>& cols) {
  std::vector<std::vector<double>> out;
  for (const auto& c : cols) {
    double m = 0;
    for (double x : c) m = std::max(m, std::fabs(x));
    if (m == 0) continue;
    std::vector<double> u(c.size());
    for (std::size_t i = 0; i < c.size(); ++i) u[i] = c[i] / m;
    out.push_back(std::move(u));
  }
  return out;
}

}  // namespace

FloatWrenchData to_float(const Model& model, const WrenchData& data) {
  FloatWrenchData f;
  f.n = data.n;
  f.has_stability = data.has_stability;
  f.q_known = to_doubles(data.q_known, f.finite);
  for (const auto& c : data.free) f.free.push_back(to_doubles(c.wrench, f.finite));
  for (const auto& c : data.w0) f.w0.push_back(to_doubles(c.wrench, f.finite));
  for (const auto& p : data.force_controlled) {
    FloatWrenchData::Part q;
    q.contact = p.contact;
    q.joints = p.A.rows;
    q.edges = p.A.cols;
    q.A = to_doubles(p.A, f.finite);
    q.tau = to_doubles(p.tau, f.finite);
    q.GC = to_doubles(p.GC, f.finite);
    f.force_controlled.push_back(std::move(q));
  }
  const std::size_t n = static_cast<std::size_t>(f.n);
  if (model.inertia.rows == n && n > 0) {
    if (auto K = rational_inertia_factor(model)) {
      f.K = to_doubles(*K, f.finite);
    } else {
      f.K = cholesky_upper(to_doubles(model.inertia, f.finite), n);
    }
  } else {
    f.K.assign(n * n, 0.0);
    for (std::size_t i = 0; i < n; ++i) f.K[i * n + i] = 1.0;
  }
  return f;
}

FloatLpResult float_z1(const FloatWrenchData& d, const FloatLpOptions& options) {
  if (!d.finite) return not_finite();
  const int n = d.n;
  LpBuilder lp;
  const int zc = lp.add_col(true, 1.0);  // z', free (the constraint set is symmetric in z')
  for (int b = 0; b < 2 * n; ++b) {
    const int axis = b % n;
    const double sigma = b < n ? 1.0 : -1.0;
    // Columns of block b: the free ones, then each force-controlled part's.
    std::vector<int> free_cols;
    for (std::size_t c = 0; c < d.free.size(); ++c) free_cols.push_back(lp.add_col(false, 0.0));
    std::vector<std::vector<int>> part_cols;
    for (const auto& p : d.force_controlled) {
      std::vector<int> pc;
      for (std::size_t e = 0; e < p.edges; ++e) pc.push_back(lp.add_col(false, 0.0));
      part_cols.push_back(std::move(pc));
    }
    // sigma z' l_axis - W k'_b = Q_known  (n rows), l_axis = K e_axis.
    for (int r = 0; r < n; ++r) {
      const int row = lp.add_row_fixed(d.q_known[static_cast<std::size_t>(r)]);
      lp.set(row, zc, sigma * d.K[static_cast<std::size_t>(r * n + axis)]);
      for (std::size_t c = 0; c < d.free.size(); ++c) lp.set(row, free_cols[c], -d.free[c][static_cast<std::size_t>(r)]);
      for (std::size_t j = 0; j < d.force_controlled.size(); ++j) {
        const auto& p = d.force_controlled[j];
        for (std::size_t e = 0; e < p.edges; ++e)
          lp.set(row, part_cols[j][e], -p.GC[static_cast<std::size_t>(r) * p.edges + e]);
      }
    }
    // tau_j = A_j k'_{b,j}.
    for (std::size_t j = 0; j < d.force_controlled.size(); ++j) {
      const auto& p = d.force_controlled[j];
      for (std::size_t t = 0; t < p.joints; ++t) {
        const int row = lp.add_row_fixed(p.tau[t]);
        for (std::size_t e = 0; e < p.edges; ++e) lp.set(row, part_cols[j][e], p.A[t * p.edges + e]);
      }
    }
  }
  return lp.solve(options);
}

FloatLpResult float_internal_force(const FloatWrenchData& d, const FloatLpOptions& options) {
  if (!d.finite) return not_finite();
  LpBuilder lp;
  std::vector<int> cols;
  for (std::size_t c = 0; c < d.w0.size(); ++c) cols.push_back(lp.add_col(false, 1.0));
  for (int r = 0; r < d.n; ++r) {
    const int row = lp.add_row_fixed(0.0);
    for (std::size_t c = 0; c < d.w0.size(); ++c) lp.set(row, cols[c], d.w0[c][static_cast<std::size_t>(r)]);
  }
  return lp.solve(options);
}

FloatInternalMargins float_internal_margins(const FloatWrenchData& d, const FloatLpOptions& options) {
  FloatInternalMargins m;
  if (!d.finite) {
    m.gordan = m.depth = not_finite();
    return m;
  }
  const auto cols = unit_columns(d.w0);
  const int n = d.n;
  {  // Gordan margin: max t, y . w_j - t >= 0, -1 <= y <= 1.
    LpBuilder lp;
    const int t = lp.add_col(true, 1.0);
    std::vector<int> y;
    for (int i = 0; i < n; ++i) {
      y.push_back(lp.add_col(false, 0.0));
      lp.bound_col(y.back(), -1.0, 1.0);
    }
    for (const auto& w : cols) {
      const int row = lp.add_row_lower(0.0);
      lp.set(row, t, -1.0);
      for (int i = 0; i < n; ++i) lp.set(row, y[static_cast<std::size_t>(i)], w[static_cast<std::size_t>(i)]);
    }
    if (cols.empty()) lp.bound_col(t, -1.0, 1.0);  // no column: "never" trivially
    m.gordan = lp.solve(options);
  }
  {  // Depth within span{w_j}: coordinates in an orthonormal basis of the span
     // (column-pivoted QR, relative rank threshold 1e-9), then
     // max r, sigma r e_i = sum_j lambda_{b j} c_j, sum_j lambda_{b j} = 1.
    std::vector<std::vector<double>> cc;
    int dim = 0;
    if (!cols.empty()) {
      Eigen::MatrixXd Wm(n, static_cast<int>(cols.size()));
      for (std::size_t j = 0; j < cols.size(); ++j)
        for (int i = 0; i < n; ++i) Wm(i, static_cast<int>(j)) = cols[j][static_cast<std::size_t>(i)];
      Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Wm);
      qr.setThreshold(1e-9);
      dim = static_cast<int>(qr.rank());
      Eigen::MatrixXd Q = qr.householderQ();
      Eigen::MatrixXd C = Q.leftCols(dim).transpose() * Wm;
      for (std::size_t j = 0; j < cols.size(); ++j) {
        std::vector<double> c(static_cast<std::size_t>(dim));
        for (int i = 0; i < dim; ++i) c[static_cast<std::size_t>(i)] = C(i, static_cast<int>(j));
        cc.push_back(std::move(c));
      }
    }
    m.span_dimension = dim;
    const int n = dim;
    const auto& cols = cc;
    LpBuilder lp;
    const int rc = lp.add_col(true, 1.0);
    for (int b = 0; b < 2 * n; ++b) {
      const int axis = b % n;
      const double sigma = b < n ? 1.0 : -1.0;
      std::vector<int> lam;
      for (std::size_t j = 0; j < cols.size(); ++j) lam.push_back(lp.add_col(false, 0.0));
      for (int r = 0; r < n; ++r) {
        const int row = lp.add_row_fixed(0.0);
        if (r == axis) lp.set(row, rc, sigma);
        for (std::size_t j = 0; j < cols.size(); ++j) lp.set(row, lam[j], -cols[j][static_cast<std::size_t>(r)]);
      }
      const int sum = lp.add_row_fixed(1.0);
      for (std::size_t j = 0; j < cols.size(); ++j) lp.set(sum, lam[j], 1.0);
    }
    m.depth = lp.solve(options);
  }
  return m;
}

FloatLpResult float_generator_margin(const std::vector<WrenchColumn>& columns, const RVec& q,
                                     const FloatLpOptions& options) {
  bool finite = true;
  const std::vector<double> qd = to_doubles(q, finite);
  std::vector<std::vector<double>> cols;
  for (const auto& c : columns) cols.push_back(to_doubles(c.wrench, finite));
  if (!finite) return not_finite();
  LpBuilder lp;
  const int t = lp.add_col(true, 1.0);
  std::vector<int> k;
  for (std::size_t j = 0; j < cols.size(); ++j) k.push_back(lp.add_col(true, 0.0));
  for (std::size_t r = 0; r < qd.size(); ++r) {  // W0 k = -q
    const int row = lp.add_row_fixed(-qd[r]);
    for (std::size_t j = 0; j < cols.size(); ++j) lp.set(row, k[j], cols[j][r]);
  }
  for (std::size_t j = 0; j < cols.size(); ++j) {  // k_j - t >= 0
    const int row = lp.add_row_lower(0.0);
    lp.set(row, k[j], 1.0);
    lp.set(row, t, -1.0);
  }
  return lp.solve(options);
}

}  // namespace wrenchcert::internal
