// The certificate's float-guided LPs with a sparse exact basis solve
// (internal; used by src/analysis/certificate.cpp and internal_force.cpp;
// docs/notes.md, "Certificate and small-case overhead").
//
// guided_minimum / guided_optimum / guided_nonnegative_solution give exactly
// what float_guided_minimum / float_guided_optimum /
// float_guided_nonnegative_solution (hull/float_guidance.h) give on the same
// arguments: they hand GLPK the same program with the same parameters (so
// GLPK chooses the same basis) and verify the same conditions.  Only the
// exact solves of the basis systems differ: sparse_solve below, which
// returns solve()'s result (core/linalg.h) whenever it returns at all.
#pragma once

#include "hull/float_guidance.h"
#include "wrenchcert/linalg.h"

#include <optional>
#include <vector>

namespace wrenchcert::internal {

/// solve(a, b), computed by eliminating singleton rows (a variable fixed by
/// one equation) and singleton columns (a variable in one equation only)
/// before a dense exact solve of what remains.  When the remaining core has
/// full column rank, so has a, and its solution is the unique one, which is
/// what solve() returns; otherwise (or when the system is inconsistent) the
/// answer is solve(a, b) itself.
std::optional<RVec> sparse_solve(const RMat& a, const RVec& b);

std::optional<VerifiedOptimum> guided_minimum(const std::vector<RVec>& rows, const RVec& b, const RVec& c,
                                              const std::vector<bool>& nonneg);
std::optional<VerifiedOptimum> guided_optimum(const std::vector<RVec>& rows, const RVec& b, const RVec& c,
                                              const std::vector<bool>& free);
std::optional<RVec> guided_nonnegative_solution(const std::vector<RVec>& rows, const RVec& b, std::size_t variables);

}  // namespace wrenchcert::internal
