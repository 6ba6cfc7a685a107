// The lexicographically smallest minimiser of |u|_1 over a polyhedron
// (internal): the point z1 reports when P is outside the origin.  Its value
// |u*|_1 is unique; the minimiser often is not (the l1 ball has flat faces),
// so "the" point needs a rule that every exact solver reproduces.  The rule
// is the lexicographic order: u*_1 as small as possible among the minimisers,
// then u*_2, and so on (docs/theory.md, "z1 outside P").
#pragma once

#include "wrenchcert/linalg.h"

#include <optional>
#include <vector>

namespace wrenchcert::internal {

struct LexicographicL1Minimum {
  RVec u;          ///< the lexicographically smallest minimiser (length n)
  Rational value;  ///< |u|_1, the program's optimum
  /// A dual the route verified, when it has one: |s|_inf <= 1 and s.x >=
  /// value for every feasible x (so value is the minimum), s.u = value.
  std::optional<RVec> s;
};

/// min |u|_1 subject to le u <= b_le and eq u = b_eq (every row of length
/// n >= 1), its lexicographically smallest minimiser.  Floats propose and
/// exact arithmetic decides, in three tries:
///  1. float_guided_unique_l1_minimum (hull/float_guidance.h): a proof that
///     the minimiser is unique, hence the lexicographic one;
///  2. stage by stage, each a float-guided LP verified exactly (primal,
///     dual, equal values): stage 0 finds the value v, stage k minimises u_k
///     over {feasible, |u|_1 <= v, u_j = u*_j for j < k}; it stops early at
///     a stage whose optimum is provably unique (every variable at zero has a
///     strictly positive reduced cost and the others' columns are
///     independent), since every later stage returns that point;
///  3. the same stages through CGAL's exact solver (exact_lp.h), all n + 1.
/// Precondition: the program is feasible (InternalError otherwise).
LexicographicL1Minimum lexicographic_l1_minimum(const std::vector<RVec>& le, const RVec& b_le,
                                                const std::vector<RVec>& eq, const RVec& b_eq, std::size_t n);

/// Tries 2 and 3 alone, for tests: the float-guided stages (nullopt when a
/// stage does not verify) and the exact stages.
std::optional<LexicographicL1Minimum> float_guided_lexicographic_l1_minimum(const std::vector<RVec>& le,
                                                                            const RVec& b_le,
                                                                            const std::vector<RVec>& eq,
                                                                            const RVec& b_eq, std::size_t n);
LexicographicL1Minimum exact_lexicographic_l1_minimum(const std::vector<RVec>& le, const RVec& b_le,
                                                      const std::vector<RVec>& eq, const RVec& b_eq, std::size_t n);

}  // namespace wrenchcert::internal
