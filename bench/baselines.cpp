#include "baselines.h"

#include "wrenchcert/polyhedron.h"

extern "C" {
#include <glpk.h>
#include <libqhull_r/qhull_ra.h>
}

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace wrenchcert_bench {

using wrenchcert::RVec;
using wrenchcert::operator+;
using wrenchcert::operator*;

VRep v_representation(const wrenchcert::WrenchData& data) {
  VRep v;
  v.n = data.n;
  v.points.push_back(data.q_known);
  for (const auto& c : data.free)
    if (!wrenchcert::is_zero(c.wrench)) v.rays.push_back(c.wrench);
  for (const auto& part : data.force_controlled) {
    auto kp = wrenchcert::nonnegative_solutions(part.A, part.tau);
    if (!kp) {  // P empty: no family does this
      v.points.clear();
      return v;
    }
    std::vector<RVec> images;
    for (const auto& k : kp->vertices) {
      RVec w = part.GC * k;
      if (std::find(images.begin(), images.end(), w) == images.end()) images.push_back(std::move(w));
    }
    std::vector<RVec> next;
    for (const auto& p : v.points)
      for (const auto& im : images) {
        RVec w = p + im;
        if (std::find(next.begin(), next.end(), w) == next.end()) next.push_back(std::move(w));
      }
    v.points = std::move(next);
    for (const auto& r : kp->rays) {
      RVec w = part.GC * r;
      if (!wrenchcert::is_zero(w)) v.rays.push_back(std::move(w));
    }
  }
  return v;
}

DVRep to_double(const VRep& v) {
  DVRep d;
  d.n = v.n;
  for (const auto& p : v.points)
    for (const auto& x : p) d.points.push_back(wrenchcert::to_double(x));
  for (const auto& r : v.rays)
    for (const auto& x : r) d.rays.push_back(wrenchcert::to_double(x));
  return d;
}

HullCount qhull_facets(const DVRep& v) {
  HullCount out;
  const int n = v.n;
  const std::size_t P = v.num_points(), R = v.num_rays(), un = static_cast<std::size_t>(n);
  // Slicing functional c = (y, alpha).
  std::vector<double> y(un, 0.0);
  for (std::size_t r = 0; r < R; ++r) {
    double len = 0;
    for (std::size_t j = 0; j < un; ++j) len += v.rays[r * un + j] * v.rays[r * un + j];
    len = std::sqrt(len);
    for (std::size_t j = 0; j < un; ++j) y[j] += v.rays[r * un + j] / len;
  }
  auto ydot = [&](const double* w) {
    double s = 0;
    for (std::size_t j = 0; j < un; ++j) s += y[j] * w[j];
    return s;
  };
  bool positive = true;
  for (std::size_t r = 0; r < R; ++r) positive = positive && ydot(&v.rays[r * un]) > 0;
  if (!positive && R > 0) {
    // The unit-ray sum can miss for skewed cones: then the float LP
    // max t s.t. y.r >= t, -1 <= y <= 1 (what a planner would do) places the slice.
    glp_term_out(GLP_OFF);
    glp_prob* lp = glp_create_prob();
    glp_set_obj_dir(lp, GLP_MAX);
    glp_add_cols(lp, n + 1);
    for (int j = 1; j <= n; ++j) glp_set_col_bnds(lp, j, GLP_DB, -1.0, 1.0);
    glp_set_col_bnds(lp, n + 1, GLP_FR, 0.0, 0.0);
    glp_set_obj_coef(lp, n + 1, 1.0);
    glp_add_rows(lp, static_cast<int>(R));
    std::vector<int> ia{0}, ja{0};
    std::vector<double> ar{0.0};
    for (std::size_t r = 0; r < R; ++r) {
      glp_set_row_bnds(lp, static_cast<int>(r) + 1, GLP_LO, 0.0, 0.0);
      for (int j = 0; j < n; ++j) {
        ia.push_back(static_cast<int>(r) + 1);
        ja.push_back(j + 1);
        ar.push_back(v.rays[r * un + static_cast<std::size_t>(j)]);
      }
      ia.push_back(static_cast<int>(r) + 1);
      ja.push_back(n + 1);
      ar.push_back(-1.0);
    }
    glp_load_matrix(lp, static_cast<int>(ar.size()) - 1, ia.data(), ja.data(), ar.data());
    glp_smcp parm;
    glp_init_smcp(&parm);
    parm.msg_lev = GLP_MSG_OFF;
    if (glp_simplex(lp, &parm) == 0 && glp_get_status(lp) == GLP_OPT)
      for (int j = 0; j < n; ++j) y[static_cast<std::size_t>(j)] = glp_get_col_prim(lp, j + 1);
    glp_delete_prob(lp);
  }
  double alpha = 1;
  for (std::size_t p = 0; p < P; ++p) alpha = std::max(alpha, 1 + std::fabs(ydot(&v.points[p * un])));
  std::vector<double> coords;
  coords.reserve((P + R) * un);
  for (std::size_t p = 0; p < P; ++p) {
    const double* w = &v.points[p * un];
    const double s = ydot(w) + alpha;
    for (std::size_t j = 0; j < un; ++j) coords.push_back(w[j] / s);
  }
  for (std::size_t r = 0; r < R; ++r) {
    const double* w = &v.rays[r * un];
    const double s = ydot(w);
    if (!(s > 0)) {
      out.note = "slicing functional not positive on a ray (cone not pointed?)";
      return out;
    }
    for (std::size_t j = 0; j < un; ++j) coords.push_back(w[j] / s);
  }

  qhT qh_qh;
  qhT* qh = &qh_qh;
  qh_zero(qh, stderr);
  char flags[] = "qhull Qx";
  int exitcode = qh_new_qhull(qh, n, static_cast<int>(P + R), coords.data(), False, flags, nullptr, stderr);
  if (exitcode == 0) {
    int all = 0, finite = 0;
    facetT* facet;
    vertexT *vertex, **vertexp;
    FORALLfacets {
      ++all;
      bool has_point = false;
      FOREACHvertex_(facet->vertices) {
        if (qh_pointid(qh, vertex->point) < static_cast<int>(P)) has_point = true;
      }
      if (has_point) ++finite;
    }
    out.ok = true;
    out.facets = finite;
    out.raw_facets = all;
  } else {
    out.note = "qhull exit code " + std::to_string(exitcode);
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return out;
}

std::string qhull_version() { return qh_version; }

}  // namespace wrenchcert_bench
