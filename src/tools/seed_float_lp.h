// The planner's fast path (internal to the tools layer): the seed's two LPs in double precision with GLPK
// (docs/crosscheck.md).  Nothing here decides a reported verdict; these
// results exist to be compared with the exact ones (crosscheck.h).
//
// Solver settings (documented contract of this path): glp_simplex, primal
// simplex, presolve off, no scaling, GLPK's default tolerances
// (tol_bnd = 1e-7, tol_dj = 1e-7, tol_piv = 1e-10), terminal output off.
#pragma once

#include "wrenchcert/crosscheck.h"
#include "wrenchcert/model.h"

#include <optional>
#include <string>
#include <vector>

namespace wrenchcert::internal {

/// WrenchData with every number rounded to the nearest double (the exact
/// wrenches are computed first, then converted: this isolates the LP's own
/// floating-point behaviour from the modelling arithmetic).
struct FloatWrenchData {
  struct Part {
    int contact = -1;
    std::size_t joints = 0, edges = 0;
    std::vector<double> A;    ///< joints x edges, row-major (= J^T C)
    std::vector<double> tau;  ///< joints
    std::vector<double> GC;   ///< n x edges, row-major
  };
  int n = 0;
  std::vector<double> q_known;                 ///< n
  std::vector<std::vector<double>> free;       ///< columns of W for free contacts (each n)
  std::vector<Part> force_controlled;
  std::vector<std::vector<double>> w0;         ///< columns of W0 (each n)
  bool has_stability = true;
  /// K (n x n, row-major) with K^T K = M, l_i = K e_i: the model's rational
  /// factor (model.h rational_inertia_factor) converted when it exists,
  /// else the double Cholesky factor of M (upper triangular; diag(sqrt M_ii)
  /// for diagonal M) -- the same K the exact side uses, rounded.
  std::vector<double> K;
  /// False when some number overflows double (|x| > 1.8e308): no LP is run.
  bool finite = true;
};

/// Convert (model gives M and its factor).  Precondition: data = wrench_data(model).
FloatWrenchData to_float(const Model& model, const WrenchData& data);

/// The z1 LP exactly as the slides write it: maximise z' over z' (free) and
/// k'_1..k'_2n >= 0 subject to, for i = 1..n,
///   z' l_i = Q_known + W k'_i,   -z' l_i = Q_known + W k'_{n+i},
/// and tau_j = A_j k'_{b,j} for every block b and force-controlled part j
/// (each block k'_b covers the free columns and every part's columns).
/// Infeasible <=> the origin is outside P (or P is empty); unbounded <=>
/// P = R^n.  Precondition: data.has_stability.
FloatLpResult float_z1(const FloatWrenchData& data, const FloatLpOptions& options = {});

/// The internal-force LP: maximise 1^T k s.t. W0 k = 0, k >= 0.
/// Optimal (value 0) reads "never"; unbounded reads "may".
FloatLpResult float_internal_force(const FloatWrenchData& data, const FloatLpOptions& options = {});

/// Fragility indicators for the internal-force verdict (FloatInternalMargins,
/// crosscheck.h), in double.
FloatInternalMargins float_internal_margins(const FloatWrenchData& data, const FloatLpOptions& options = {});

/// The generator margin as hpp-centroidal-dynamics computes it (its
/// robustness LP, EQUILIBRIUM_ALGORITHM_LP in src/centroidal_dynamics.cpp),
/// in double with GLPK: maximise t over t and k_1..k_m (all free) subject to
/// sum_j k_j w0_j = -q and k_j - t >= 0, with w0_j = `columns` and q the
/// exact side's q (GeneratorMargin::q), both rounded to double.  Optimal:
/// the margin; unbounded: "inf"; infeasible: -q is not in the columns' span.
/// hpp also boxes its variables (b in [-1e5, 1e10]), which turns "unbounded"
/// into 1e10 and cuts margins below -1e5; that box is not reproduced.
/// Data a double cannot hold give status failed ("not representable").
FloatLpResult float_generator_margin(const std::vector<WrenchColumn>& columns, const RVec& q,
                                     const FloatLpOptions& options = {});

}  // namespace wrenchcert::internal
