#include "hull/glpk.h"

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

}  // namespace wrenchcert::internal
