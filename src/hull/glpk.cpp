#include "hull/glpk.h"

#include <cmath>
#include <vector>

namespace wrenchcert::internal {

void glpk_thread_setup() {
  struct EnvRelease {
    ~EnvRelease() { glp_free_env(); }
  };
  thread_local EnvRelease release;
  (void)release;
  glp_term_out(GLP_OFF);
}

GlpkProblem make_glpk_problem() {
  glpk_thread_setup();
  return GlpkProblem(glp_create_prob(), glp_delete_prob);
}

glp_smcp guidance_simplex_parameters(const GlpkProblem& lp) {
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  // A nondegenerate simplex needs a few passes over the basis; far more
  // means it is stalling.
  parm.it_lim = 20 * (glp_get_num_rows(lp.get()) + glp_get_num_cols(lp.get())) + 1000;
  return parm;
}

namespace {
// [2^-480, 2^480] (about 1e-144.5 .. 1e144.5): the product of any two such
// numbers, which GLPK's geometric-mean scaling forms, is a normal double with
// a margin of 2^62 on either side.
bool in_range(double v) {
  static const double lo = std::ldexp(1.0, -kGlpkSafeExponent), hi = std::ldexp(1.0, kGlpkSafeExponent);
  const double a = std::fabs(v);
  return a == 0 || (a >= lo && a <= hi);
}
}  // namespace

bool glpk_input_in_range(glp_prob* lp) {
  const int rows = glp_get_num_rows(lp), cols = glp_get_num_cols(lp);
  if (!in_range(glp_get_obj_coef(lp, 0))) return false;
  // Infinite bounds read back as -DBL_MAX / DBL_MAX: only the finite ones count.
  auto bounds_in_range = [](int type, double lb, double ub) {
    const bool has_lb = type == GLP_LO || type == GLP_DB || type == GLP_FX;
    const bool has_ub = type == GLP_UP || type == GLP_DB || type == GLP_FX;
    return (!has_lb || in_range(lb)) && (!has_ub || in_range(ub));
  };
  for (int i = 1; i <= rows; ++i)
    if (!bounds_in_range(glp_get_row_type(lp, i), glp_get_row_lb(lp, i), glp_get_row_ub(lp, i))) return false;
  std::vector<int> ind(static_cast<std::size_t>(rows) + 1);
  std::vector<double> val(static_cast<std::size_t>(rows) + 1);
  for (int j = 1; j <= cols; ++j) {
    if (!in_range(glp_get_obj_coef(lp, j)) ||
        !bounds_in_range(glp_get_col_type(lp, j), glp_get_col_lb(lp, j), glp_get_col_ub(lp, j)))
      return false;
    const int len = glp_get_mat_col(lp, j, ind.data(), val.data());
    for (int k = 1; k <= len; ++k)
      if (!in_range(val[static_cast<std::size_t>(k)])) return false;
  }
  return true;
}

int simplex_if_in_range(glp_prob* lp, const glp_smcp& parm) {
  if (!glpk_input_in_range(lp)) return GLP_EDATA;
  return glp_simplex(lp, &parm);
}

bool scale_if_safe(const GlpkProblem& lp) {
  if (!glpk_input_in_range(lp.get())) return false;
  glp_scale_prob(lp.get(), GLP_SF_AUTO);
  return true;
}

}  // namespace wrenchcert::internal
