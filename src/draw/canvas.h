// The drawing surface shared by the pictures (src/draw/): a Cairo surface
// that renders into memory, plus axis helpers.  Files are written by the
// caller through the I/O layer (src/core/io.h), never here.
#pragma once

#include "draw/exact_axis.h"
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

}  // namespace wrenchcert::internal
