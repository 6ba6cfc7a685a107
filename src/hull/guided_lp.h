// The sparse exact solve of the float-guided LPs' basis systems (internal;
// hull/float_guidance.cpp; docs/notes.md, "Certificate and small-case
// overhead").  It returns solve()'s result (core/linalg.h) whenever it
// returns at all, so the LPs' answers are unchanged; GLPK's bases are sparse
// (slack and singleton columns), and the dense elimination then runs on a
// small core only.
#pragma once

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

}  // namespace wrenchcert::internal
