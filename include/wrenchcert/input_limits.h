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
};

}  // namespace wrenchcert
