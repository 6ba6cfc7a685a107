// One step of Gram-Schmidt with pivoting, in double (internal): float
// guidance only, never a decision.
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

namespace wrenchcert::internal {

/// Picks the residual of largest squared norm (it must exceed min_norm2),
/// returns its index and writes its unit vector to *unit, and removes that
/// direction from every residual (the picked one becomes ~0).  nullopt if
/// no residual is longer than min_norm2 (residuals unchanged).
inline std::optional<std::size_t> gram_schmidt_pivot(std::vector<std::vector<double>>& residuals, double min_norm2,
                                                     std::vector<double>* unit) {
  std::size_t best = residuals.size();
  double best_norm = min_norm2;
  for (std::size_t i = 0; i < residuals.size(); ++i) {
    double s = 0;
    for (double x : residuals[i]) s += x * x;
    if (s > best_norm) best_norm = s, best = i;
  }
  if (best == residuals.size()) return std::nullopt;
  std::vector<double> e = residuals[best];
  const double len = std::sqrt(best_norm);
  for (double& x : e) x /= len;
  for (auto& r : residuals) {
    double d = 0;
    for (std::size_t k = 0; k < e.size(); ++k) d += r[k] * e[k];
    for (std::size_t k = 0; k < e.size(); ++k) r[k] -= d * e[k];
  }
  if (unit) *unit = std::move(e);
  return best;
}

}  // namespace wrenchcert::internal
