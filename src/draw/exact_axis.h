// Axis helpers of the pictures: exact axes for the sweep maps (no Cairo
// here, so tests can include it).
#pragma once

#include "wrenchcert/rational.h"

#include <string>
#include <vector>

namespace wrenchcert::internal {

/// A tick label (%g).
std::string fmt(double v);

struct AxisTick {
  Rational value;     ///< exact position
  std::string label;
};

/// One parameter axis of a sweep picture, exact (docs/sweep.md#axis-labels).
/// Ticks are exact multiples of a round step m·10^p (m in 1, 2, 2.5, 5).  A
/// range that is narrow relative to its magnitude, (to − from)·10^4 <
/// max(|from|, |to|), or whose values a double cannot hold, is "zoomed": its
/// title reads "d = base + k·10^p" and the ticks are labelled by the exact k.
struct ExactAxis {
  Rational from, to;
  bool zoomed = false;
  Rational base;              ///< zoomed: the value at k = 0, a multiple of the step
  long unit_exponent = 0;     ///< zoomed: k = (v − base) / 10^unit_exponent
  std::vector<AxisTick> ticks;
  std::string title;          ///< the name, or "name = base + k·10^p"
  /// (v − from)/(to − from), exact until the final conversion.
  double fraction(const Rational& v) const { return to_double((v - from) / (to - from)); }
};
ExactAxis exact_axis(const std::string& name, const Rational& from, const Rational& to, int target = 6);

/// The exact decimal text of q, whose denominator must divide a power of 10.
std::string exact_decimal_text(const Rational& q);

}  // namespace wrenchcert::internal
