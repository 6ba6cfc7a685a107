// Bounds on the input, refused up front (docs/robustness.md#input-limits).
#pragma once

#include <cstddef>

namespace wrenchcert {

/// Defaults are generous for real tasks and keep one analysis within seconds.
struct InputLimits {
  std::size_t max_file_bytes = 16u << 20;     ///< 16 MiB
  std::size_t max_number_digits = 1000;       ///< digits of one number (and |exponent|)
  std::size_t max_contacts = 256;
  int max_edges = 64;                         ///< pyramid edges per contact
  std::size_t max_generators = 1024;          ///< columns of W in total
  std::size_t max_joints = 16;
  /// Facets of P (of the sliced cone's exact hull); the hull stops as soon
  /// as it has more.  Facet counts, unlike generator counts, are known only
  /// while the hull is built: a few contacts with 64-edge pyramids already
  /// give thousands (docs/robustness.md#input-limits).
  std::size_t max_facets = 20000;
  /// The long-number work of a contact case, estimated while it is read
  /// (about n^2 L^1.5 units per pyramid edge whose numbers have L 64-bit
  /// limbs in all; matrix cases are bounded by their hull's budget instead);
  /// reading stops once the estimate is over.  Short numbers never come near
  /// it; many contacts with numbers of hundreds of digits do
  /// (docs/robustness.md, "Long numbers without a hull").
  std::size_t max_number_work = 100'000'000;
};

}  // namespace wrenchcert
