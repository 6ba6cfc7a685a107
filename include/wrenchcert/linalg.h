// Small exact linear algebra over the rationals (row-major dense matrices).
//
// Sizes here are tiny (at most a few hundred entries), so plain fraction
// arithmetic with full pivot search for a nonzero is enough; no pivot choice
// depends on magnitudes, so every result is exact and deterministic.
#pragma once

#include "wrenchcert/rational.h"

#include <cstddef>
#include <string>
#include <vector>

namespace wrenchcert {

/// Dense rows x cols rational matrix, row-major.
struct RMat {
  std::size_t rows = 0, cols = 0;
  std::vector<Rational> data;

  RMat() = default;
  RMat(std::size_t r, std::size_t c) : rows(r), cols(c), data(r * c) {}
  Rational& operator()(std::size_t r, std::size_t c) { return data[r * cols + c]; }
  const Rational& operator()(std::size_t r, std::size_t c) const { return data[r * cols + c]; }

  static RMat identity(std::size_t n);
  /// Matrix whose columns are the given vectors (all of length `rows`).
  static RMat from_columns(const std::vector<RVec>& columns, std::size_t rows);
  RVec column(std::size_t c) const;
  RVec row(std::size_t r) const;
  RMat transposed() const;
  bool operator==(const RMat& o) const { return rows == o.rows && cols == o.cols && data == o.data; }
};

RMat operator*(const RMat& a, const RMat& b);
RVec operator*(const RMat& a, const RVec& x);
/// a^T x without forming a^T (a: rows x cols, x: rows entries).
RVec transpose_times(const RMat& a, const RVec& x);
RVec operator+(const RVec& a, const RVec& b);
RVec operator-(const RVec& a, const RVec& b);
RVec operator*(const Rational& s, const RVec& a);
Rational dot(const RVec& a, const RVec& b);
bool is_zero(const RVec& a);

/// Reduced row echelon form in place; returns the pivot column of each
/// nonzero row (so its size is the rank).
std::vector<std::size_t> rref(RMat& a);
std::size_t rank(RMat a);
/// Basis of the null space {x : a x = 0} (one vector per free column).
std::vector<RVec> null_space(RMat a);
/// A solution of a x = b, or empty optional if the system is inconsistent.
std::optional<RVec> solve(const RMat& a, const RVec& b);
/// True when every off-diagonal entry is zero (any shape).
bool is_diagonal(const RMat& a);
/// Inverse of a square nonsingular matrix (entrywise when diagonal); throws
/// std::domain_error if singular.
RMat inverse(const RMat& a);
/// Exact determinant (fraction-free elimination would be faster; sizes are tiny).
Rational determinant(RMat a);

/// M = L D L^T without pivoting (L unit lower triangular), for symmetric M,
/// computed until the first pivot D_j <= 0: `positive_pivots` is that j
/// (= n when every pivot is > 0, i.e. M is positive definite).  L and D are
/// filled up to there.
struct Ldlt {
  RMat L;
  RVec D;
  std::size_t positive_pivots = 0;
};
Ldlt ldlt_positive_pivots(const RMat& M);

/// Leading principal minors all > 0 (Sylvester), for symmetric a.
bool is_positive_definite(const RMat& a);
bool is_symmetric(const RMat& a);

/// The null space of the integer matrix with the given rows (each of length
/// `cols`, integer entries), when it is one-dimensional: its primitive
/// integer generator (sign: first nonzero entry positive).  nullopt when the
/// null space has another dimension.  Fraction-free (Bareiss) elimination in
/// GMP integers: no gcd in the elimination, exact divisions only.
std::optional<RVec> integer_kernel_vector(const std::vector<RVec>& rows, std::size_t cols);
/// The same on GMP integer rows (taken by value: they are eliminated in place).
std::optional<std::vector<Integer>> integer_kernel(std::vector<std::vector<Integer>> rows, std::size_t cols);

/// Sum over the nonzero vectors of round(scale v / |v|_1), componentwise to the
/// nearest integer (halves up): a small-integer candidate for a y with
/// y.v > 0 for every v, which it is whenever the vectors lie well inside a
/// half-space.  Not checked here: callers verify it exactly.  Integer entries
/// keep every later dot product with it cheap (an unrounded sum carries the
/// lcm of all the 1-norms as denominator).
RVec rounded_unit_sum(const std::vector<RVec>& vectors, long scale = 1024);

/// rounded_unit_sum, then corrected perceptron-style on the rounded vectors
/// r_j = round(scale v_j / |v_j|_1): while some r_j has y.r_j <= 0 (the first
/// such j), y += r_j, at most `max_corrections` times.  When the vectors lie
/// in an open half-space but not well inside, the plain sum can miss while a
/// few corrections find a separator.  Still only a candidate, deterministic
/// and defined by exact arithmetic (machine integers; without corrections
/// when some r_j needs the GMP formula); callers verify y.v > 0 exactly.
RVec rounded_separator_candidate(const std::vector<RVec>& vectors, int max_corrections, long scale = 1024);

/// The corrections the callers allow for `count` vectors: 16 per vector, and
/// at most 20 000 dot products in all (a correction scans the vectors once),
/// so that vectors nothing separates (force closure) cost little.
int separator_correction_budget(std::size_t count);

/// Scale v by a positive rational so that its entries are coprime integers
/// (the canonical representative of the ray through v).  v = 0 stays 0.
RVec primitive_integer(const RVec& v);

/// The components of the unit vector d / sqrt(d^T M d) in the metric M, as
/// decimals rounded to `significant` significant digits.  Each is rounded
/// from its sign and its exact square d_i^2 / (d^T M d) (sqrt_to_decimal):
/// no floating point.  Empty d gives an empty list; throws
/// std::domain_error if d^T M d <= 0 for a nonempty d.
std::vector<std::string> unit_decimals(const RVec& d, const RMat& metric, int significant = 17);

}  // namespace wrenchcert
