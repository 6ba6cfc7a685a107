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

}  // namespace wrenchcert::internal
