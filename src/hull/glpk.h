// A small wrapper around GLPK (internal): the per-thread setup every GLPK
// call needs and an owning handle for a problem object.  GLPK only ever
// proposes here (docs/theory.md#hull): every answer it gives is verified in
// exact arithmetic by its caller or reported as a floating-point result.
#pragma once

#include <glpk.h>

#include <memory>

namespace wrenchcert::internal {

/// Call before any GLPK use on the current thread.  Silences GLPK's terminal
/// output and arms a thread_local guard that frees the thread's GLPK
/// environment when the thread ends (GLPK never frees it by itself, so
/// sweep workers would leak it); never earlier, so a caller's own GLPK
/// objects on the same thread stay valid until then.
void glpk_thread_setup();

using GlpkProblem = std::unique_ptr<glp_prob, void (*)(glp_prob*)>;

/// A fresh problem object (glpk_thread_setup is called first).
GlpkProblem make_glpk_problem();

/// Simplex settings for a proposing LP: silent, and an iteration limit (a
/// deterministic one, unlike a time limit) so that a stalling or cycling
/// simplex on a degenerate problem ends as "not found this way" and the
/// exact route decides instead.
glp_smcp guidance_simplex_parameters(const GlpkProblem& lp);

/// The binary exponent of GLPK's safe range [2^-k, 2^k] (below).
inline constexpr int kGlpkSafeExponent = 480;

/// Whether every number of the loaded problem (matrix entries, row and
/// column bounds, objective) is zero or within [2^-480, 2^480] (about
/// 1e-144 .. 1e144) in magnitude, so that any product of two of them is a
/// normal double.  GLPK's scaling and simplex can hit an internal assertion
/// on numbers far outside double's comfortable range, and GLPK then aborts
/// the process; callers skip GLPK (and go to their exact route) when this is
/// false.
bool glpk_input_in_range(glp_prob* lp);

/// glp_simplex(lp, &parm) when glpk_input_in_range(lp), else GLP_EDATA
/// without calling GLPK (glp_simplex itself never returns GLP_EDATA).  Every
/// proposing LP goes through here, so callers treat the refusal like any
/// other failed solve: "not found this way".
int simplex_if_in_range(glp_prob* lp, const glp_smcp& parm);

/// glp_scale_prob(lp, GLP_SF_AUTO), but only when glpk_input_in_range(lp):
/// outside that range GLPK's scale factors can overflow or vanish, and GLPK
/// then aborts the process ("glp_set_sjj: invalid scale factor") instead of
/// returning an error.  Returns whether it scaled.
bool scale_if_safe(const GlpkProblem& lp);

}  // namespace wrenchcert::internal
