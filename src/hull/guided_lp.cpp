// See guided_lp.h.
#include "hull/guided_lp.h"


namespace wrenchcert::internal {

std::optional<RVec> sparse_solve(const RMat& a, const RVec& b) {
  const std::size_t R = a.rows, C = a.cols;
  if (b.size() != R) return solve(a, b);
  // Nonzeros by row and by column (indices), and the live right-hand sides.
  std::vector<std::vector<std::size_t>> row_nz(R), col_nz(C);
  for (std::size_t i = 0; i < R; ++i)
    for (std::size_t j = 0; j < C; ++j)
      if (sgn(a(i, j)) != 0) {
        row_nz[i].push_back(j);
        col_nz[j].push_back(i);
      }
  std::vector<char> row_live(R, 1), col_live(C, 1), known(C, 0);
  RVec x(C), rhs = b;
  std::vector<std::pair<std::size_t, std::size_t>> deferred;  // singleton columns: (row, column), solved last
  auto live_in_row = [&](std::size_t i, std::size_t& only) {
    std::size_t count = 0;
    for (std::size_t j : row_nz[i])
      if (col_live[j]) ++count, only = j;
    return count;
  };
  auto live_in_col = [&](std::size_t j, std::size_t& only) {
    std::size_t count = 0;
    for (std::size_t i : col_nz[j])
      if (row_live[i]) ++count, only = i;
    return count;
  };
  Rational t;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < R; ++i) {  // singleton rows: x_j = rhs_i / a_ij
      if (!row_live[i]) continue;
      std::size_t j = 0;
      if (live_in_row(i, j) != 1) continue;
      x[j] = rhs[i] / a(i, j);
      known[j] = 1;
      col_live[j] = 0;
      row_live[i] = 0;
      for (std::size_t r : col_nz[j])
        if (row_live[r]) {
          mpq_mul(t.get_mpq_t(), a(r, j).get_mpq_t(), x[j].get_mpq_t());
          rhs[r] -= t;
        }
      changed = true;
    }
    for (std::size_t j = 0; j < C; ++j) {  // singleton columns: row i is x_j's alone
      if (!col_live[j]) continue;
      std::size_t i = 0;
      if (live_in_col(j, i) != 1) continue;
      deferred.emplace_back(i, j);
      col_live[j] = 0;
      row_live[i] = 0;
      changed = true;
    }
  }
  // The core: the live rows and columns, solved densely.
  std::vector<std::size_t> cr, cc;
  for (std::size_t i = 0; i < R; ++i)
    if (row_live[i]) cr.push_back(i);
  for (std::size_t j = 0; j < C; ++j)
    if (col_live[j]) cc.push_back(j);
  if (!cc.empty() || !cr.empty()) {
    RMat aug(cr.size(), cc.size() + 1);
    for (std::size_t r = 0; r < cr.size(); ++r) {
      for (std::size_t k = 0; k < cc.size(); ++k) aug(r, k) = a(cr[r], cc[k]);
      aug(r, cc.size()) = rhs[cr[r]];
    }
    const std::vector<std::size_t> pivots = rref(aug);
    // Not of full column rank, or inconsistent: solve() decides.
    if (pivots.size() != cc.size() || (!pivots.empty() && pivots.back() == cc.size())) return solve(a, b);
    for (std::size_t r = 0; r < pivots.size(); ++r) x[cc[r]] = aug(r, cc.size());
  }
  // Singleton columns, last eliminated first: every other variable of their
  // row is known by then.
  for (auto it = deferred.rbegin(); it != deferred.rend(); ++it) {
    const auto [i, j] = *it;
    Rational s = b[i];
    for (std::size_t k : row_nz[i])
      if (k != j) {
        mpq_mul(t.get_mpq_t(), a(i, k).get_mpq_t(), x[k].get_mpq_t());
        s -= t;
      }
    x[j] = s / a(i, j);
  }
  return x;
}

}  // namespace wrenchcert::internal
