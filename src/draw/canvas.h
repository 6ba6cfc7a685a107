// The drawing surface shared by the pictures (src/draw/): a Cairo surface
// that renders into memory, plus axis helpers.  Files are written by the
// caller through the I/O layer (src/core/io.h), never here.
#pragma once

#include "wrenchcert/draw.h"

#include <cairo.h>

#include <array>
#include <string>
#include <vector>

namespace wrenchcert::internal {

/// An SVG or PNG picture of w x h (points or pixels), painted white, with a
/// sans-serif font selected.  finish() returns the encoded bytes.
class Canvas {
 public:
  Canvas(PictureFormat format, int w, int h);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  /// Ends drawing and returns the file's bytes; InternalError if Cairo fails.
  std::string finish();

  /// Text at (x, y), `align` of its advance to the left of x, `valign` of
  /// its height below y.
  void text(double x, double y, const std::string& s, double size = 13, double align = 0, double valign = 0);
  void rgb(const std::array<double, 3>& c, double alpha = 1) { cairo_set_source_rgba(cr, c[0], c[1], c[2], alpha); }

  cairo_t* cr = nullptr;

 private:
  PictureFormat format_;
  cairo_surface_t* surface_ = nullptr;
  std::string bytes_;  // what the SVG stream or the PNG encoder wrote
};

/// "Nice" tick positions covering [lo, hi].
std::vector<double> ticks(double lo, double hi, int target = 6);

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

/// A tick label (%g).
std::string fmt(double v);

}  // namespace wrenchcert::internal
