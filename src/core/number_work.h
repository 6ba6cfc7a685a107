// The long-number work bound (InputLimits::max_number_work, --max-number-work):
// an estimate, made while the case is read and before any pyramid or wrench
// is built, of the exact work that long numbers will cost.
// docs/robustness.md ("Long numbers without a hull") explains the model and
// how its default was measured.
#pragma once

#include "wrenchcert/rational.h"

#include <cstddef>

namespace wrenchcert::internal {

/// Bits of a rational's numerator and denominator together.
std::size_t number_bits(const Rational& q);

/// Bits of all the entries of v.
std::size_t vector_bits(const RVec& v);

/// The work estimate of `generators` columns of W whose exact entries are
/// built from numbers of `bits` bits in total, in a wrench space of
/// dimension `n`: each costs about n^2 products of L-limb integers
/// (L = bits / 64 + 1), and one such product counts L^1.5 units, the unit of
/// the exact hull's own budget (hull/hull_limits.h).
double generator_work(std::size_t generators, std::size_t bits, std::size_t n);

/// The sum of generator_work over the case, checked as it grows.
class NumberWorkMeter {
 public:
  explicit NumberWorkMeter(std::size_t budget) : budget_(budget) {}
  /// Adds `units`; false once the total exceeds the budget.
  bool charge(double units);
  double total() const { return total_; }
  std::size_t budget() const { return budget_; }

 private:
  std::size_t budget_;
  double total_ = 0;
};

}  // namespace wrenchcert::internal
