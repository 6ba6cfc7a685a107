#include "core/number_work.h"

#include <cmath>

namespace wrenchcert::internal {

std::size_t number_bits(const Rational& q) {
  return mpz_sizeinbase(q.get_num_mpz_t(), 2) + mpz_sizeinbase(q.get_den_mpz_t(), 2);
}

std::size_t vector_bits(const RVec& v) {
  std::size_t b = 0;
  for (const auto& x : v) b += number_bits(x);
  return b;
}

double generator_work(std::size_t generators, std::size_t bits, std::size_t n) {
  const double limbs = static_cast<double>(bits / 64 + 1);
  return static_cast<double>(generators) * static_cast<double>(n * n) * limbs * std::sqrt(limbs);
}

bool NumberWorkMeter::charge(double units) {
  total_ += units;
  return total_ <= static_cast<double>(budget_);
}

}  // namespace wrenchcert::internal
