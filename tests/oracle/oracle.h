// Independent exact reference implementation ("oracle") for the wrenchcert
// test suite.
//
// It deliberately shares NO code with wrenchcert: it uses only GMP's gmpxx
// (mpq_class), cddlib (exact GMP build, for cdd_hrep only) and the C++
// standard library.  All linear algebra is plain Gaussian elimination over
// the rationals written here.  Everything is exact: no floating point value
// decides anything anywhere in this file or in oracle.cpp.
//
// The brute-force functions are meant to be simple and obviously correct,
// not fast: they enumerate subsets.  Intended sizes: ~20 generators in R^3,
// ~12 in R^6.  cdd_hrep handles ~100 generators in R^6.
//
// Conventions (the definitions of docs/theory.md §2 and the canonical form of
// §6 steps 10-11, restated here so that the oracle reads no wrenchcert code)
//  * P = conv(points) + cone(rays) in R^n, points non-empty.
//  * A facet is a halfspace a.x <= b.  Canonical form: a is a primitive
//    integer vector (integers with gcd 1), b scaled by the same positive
//    factor (b may be a non-integer rational).
//  * Lower-dimensional P (dim d < n): facets are the RELATIVE facets (faces
//    of dimension d-1).  A relative facet's normal is unique only modulo the
//    orthogonal complement L^perp of the affine hull's direction space L.
//    We make it unique by projecting it orthogonally onto L (a -> a - proj
//    onto L^perp, b adjusted by the equations so the halfspace is unchanged
//    on aff(P)), then scaling to primitive integer.  So every facet normal
//    lies in L.  (Given a in L, the pair (a,b) is unique up to a positive
//    factor, which the primitive scaling fixes.)
//  * Equations a.x = b describe aff(P) when d < n.  Canonical form: the
//    reduced row echelon form of the augmented matrix [A | b] (unique for a
//    given affine subspace), each row then scaled by a positive factor so
//    its a-part is a primitive integer vector (leading entry stays > 0).
//  * Facets are sorted lexicographically (a first, then b); equations are in
//    RREF order.  Two canonical HReps of the same P compare equal with ==.
//  * P = R^n: no facets, no equations, dim = n.
//  * A single point: no facets, n equations, dim = 0.
#pragma once

#include <gmpxx.h>

#include <optional>
#include <string>
#include <vector>

namespace oracle {

using Q = mpq_class;
using Vec = std::vector<Q>;
using Mat = std::vector<Vec>;  // row-major: Mat[i] is row i

struct Halfspace {
  Vec a;  // a.x <= b (facet) or a.x = b (equation)
  Q b;
};
bool operator==(const Halfspace& x, const Halfspace& y);
bool operator<(const Halfspace& x, const Halfspace& y);  // lexicographic (a, then b)

struct HRep {
  int dim = 0;         // dimension of P (-1 if empty)
  bool empty = false;  // never true for brute_force_hrep / cdd_hrep (points non-empty)
  std::vector<Halfspace> facets;
  std::vector<Halfspace> equations;  // affine hull, if lower-dimensional
};
bool operator==(const HRep& x, const HRep& y);  // compares canonical forms field by field
std::string to_string(const HRep& h);           // human-readable, for test failure messages

// P = conv(points) + cone(rays) in R^n (points non-empty). Exact, canonical.
// Brute force: candidate hyperplanes through every d-subset of the
// homogenised generators (p,1),(r,0); keep those valid for all generators
// whose tight set contains a point and has homogenised rank d (= the face
// has dimension d-1, i.e. is a relative facet).
HRep brute_force_hrep(const std::vector<Vec>& points, const std::vector<Vec>& rays, int n);

// Same output computed by cddlib (exact GMP arithmetic): V-representation ->
// dd_DDMatrix2Poly -> dd_CopyInequalities -> dd_MatrixCanonicalize (removes
// redundancy, detects implicit equations) -> canonicalize().
HRep cdd_hrep(const std::vector<Vec>& points, const std::vector<Vec>& rays, int n);

// Brings any exact H-representation of a non-empty or empty P to the
// canonical form above: equations -> RREF + primitive rows; facet normals
// projected onto the direction space, primitive scaled, trivial rows
// (0.x <= b with b >= 0) dropped, duplicates removed, sorted.  An
// inconsistent system (0 = 1, or 0.x <= b < 0) gives empty = true.  It
// does NOT remove redundant (non-facet) inequalities.
HRep canonicalize(const HRep& raw, int n);

// Generators of an H-represented P via cddlib (H -> V, exact), each checked
// exactly against h.  Lines come back as two opposite rays.
struct VRep {
  std::vector<Vec> points, rays;
};
VRep cdd_vrep(const HRep& h, int n);

// Is x in P (exact)?
bool contains(const HRep& h, const Vec& x);

// ---------------------------------------------------------------- measures
// z = sign * sqrt(squared); infinite (sign +1) for P = R^n.  sign is 0 when
// the origin lies on the (relative) boundary of P, including when P is
// lower-dimensional and contains the origin.
struct Measure {
  int sign = 0;
  Q squared = 0;
  bool infinite = false;
};
bool operator==(const Measure& x, const Measure& y);
std::string to_string(const Measure& m);

// Signed ||.||*-distance (spec section 2), M an n x n SPD rational matrix.
//  interior origin (full-dim P, all b > 0): +min over facets b^2/(a^T M a)
//  origin on the boundary / lower-dim P containing it: 0
//  origin outside: -min_{Q in P} Q^T M^{-1} Q, by brute force over faces:
//    every set S of facets with linearly independent normals (independent
//    also of the equations), |S| <= dim P, defines an affine set A_S; the
//    minimiser of Q^T M^{-1} Q on A_S is x = M C^T (C M C^T)^{-1} c with
//    value c^T (C M C^T)^{-1} c (C x = c the stacked rows); keep those x
//    that lie in P.  The true minimiser is in the relative interior of some
//    face F, where it is also the minimiser over aff(F) = some A_S.
//  Throws std::invalid_argument for an empty P.
//  Cost: sum_{k<=d} C(#facets, k) small solves.  z_measure_facets always
//  does this; z_measure does it when that count is <= 200000 (always in R^3
//  for the intended sizes) and otherwise gets the generators with cdd_vrep
//  and uses z_measure_gen (e.g. a 46-facet cone in R^6: ~10^7 subsets).
Measure z_measure(const HRep& h, const Mat& M);
Measure z_measure_facets(const HRep& h, const Mat& M);

// Same value, computed differently for the outside case: by Caratheodory,
// the minimiser lies in the relative interior of conv/cone of an
// (homogenised) linearly independent subset T of the generators (>= 1 point,
// |T| <= d+1); minimise over aff(T) (normal equations), keep minimisers with
// all coefficients >= 0.  Interior/boundary cases use h (pass the HRep of the
// same P, e.g. from cdd_hrep).  Throws std::logic_error if h and the
// generators disagree about whether the origin is in P.
Measure z_measure_gen(const HRep& h, const std::vector<Vec>& points,
                      const std::vector<Vec>& rays, const Mat& M);

// Spec section 2 z1 for diagonal M = diag(Mdiag), l_i = sqrt(M_ii) e_i.
//  interior origin: z1^2 = min over facets b^2 / max_i (a_i^2 M_ii)
//  origin on boundary (or lower-dim P containing it): 0
//  origin outside: z1 = -min_{Q in P} sum_i |Q_i| / sqrt(M_ii); squared is
//    its square.  This is rational only if every M_ii is the square of a
//    rational (e.g. M = I); otherwise throws std::domain_error.  Brute
//    force: the minimum is attained at a vertex of P intersect some closed
//    orthant (that set is pointed), i.e. at the unique point of the
//    equations plus linearly independent constraints chosen among facets and
//    coordinate planes x_i = 0 (n in total); enumerate them all, keep those
//    in P.  (No orthant loop needed: every such vertex is such a point.)
//  Throws std::invalid_argument for an empty P.
//  z1_measure_facets always enumerates; z1_measure switches to cdd_vrep +
//  z1_measure_gen when there are more than 200000 candidate subsets.
Measure z1_measure(const HRep& h, const Vec& Mdiag);
Measure z1_measure_facets(const HRep& h, const Vec& Mdiag);

// Same value, outside case computed from generators: the minimiser can be
// taken as the unique point of aff(T) intersect {x_i = 0, i in Z} for an
// independent generator subset T (>= 1 point) and |Z| = |T| - 1 coordinates,
// with non-negative coefficients.  Interior/boundary cases use h.
Measure z1_measure_gen(const HRep& h, const std::vector<Vec>& points,
                       const std::vector<Vec>& rays, const Vec& Mdiag);

// n-volume of conv(points) (points of length n >= 1; 0 when they do not
// affinely span R^n), by the cone decomposition over cddlib's facets: with
// c the points' centroid (interior) and, per facet a.x <= b, k a coordinate
// with a_k != 0,
//   vol = sum_F (b - a.c) / (n |a_k|) * vol_{n-1}(the facet's points with
//         coordinate k dropped),
// recursively (dropping x_k maps aff F affinely onto R^(n-1); the (n-1)-volume
// scales by |a_k|/|a| and the height is (b - a.c)/|a|); in R^1: max - min.
// Cost grows with the number of faces: intended for ~20 points in R^6.
Q polytope_volume(const std::vector<Vec>& points, int n);

// ------------------------------------------------------- internal force
// Spec section 3: is 0 a convex combination of the columns (each a vector in
// R^n)?  Caratheodory: iff it is a convex combination of an affinely
// independent subset of at most n+1 columns; for such a subset the
// barycentric system is square-or-tall with full column rank, so its
// solution (if any) is unique; check it is >= 0.
bool origin_in_convex_hull(const std::vector<Vec>& columns, int n);
// The certificate: k >= 0, sum k = 1, sum k_j columns_j = 0 (size =
// columns.size()), or nullopt.
std::optional<Vec> origin_convex_combination(const std::vector<Vec>& columns, int n);

// ------------------------------------------------------- linear algebra
// Exposed so that tests can use them too; all exact.
namespace la {
// In-place reduced row echelon form; returns pivot column indices.
std::vector<int> rref(Mat& A, int cols);
int rank(Mat A, int cols);
// Basis of {x : A x = 0} (A has `cols` columns).
std::vector<Vec> nullspace(Mat A, int cols);
// Unique solution of A x = b (A: rows x cols), nullopt if inconsistent or
// not unique.
std::optional<Vec> solve_unique(const Mat& A, const Vec& b, int cols);
// Inverse of a square non-singular matrix (throws if singular).
Mat inverse(const Mat& A);
Q dot(const Vec& x, const Vec& y);
Vec matvec(const Mat& A, const Vec& x);
// Positive factor s making s*a a primitive integer vector (a != 0).
Q primitive_factor(const Vec& a);
}  // namespace la

}  // namespace oracle
